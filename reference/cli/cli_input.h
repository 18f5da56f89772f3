// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading the input patch file for a bzg subcommand: on an unreadable file, one line
// "bzg COMMAND: FILE:LINE: message" on err and nothing else.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "certify/io/input_error.h"
#include "certify/io/patch_file.h"

namespace bzg {

inline std::optional<PatchFile> read_input(const std::string& path, const std::string& command,
                                           std::ostream& err) {
  try {
    return read_patch_file(path);
  } catch (const InputError& e) {
    err << "bzg " << command << ": " << e.what() << '\n';
    return std::nullopt;
  }
}

// Whether files named PREFIX.* can be created: PREFIX's directory exists and is writable. Checked
// before the work (a mesh can take minutes) so that a mistyped -o fails at once, with one line
// "bzg COMMAND: cannot write PREFIX.*: ..." on err.
inline bool output_prefix_writable(const std::string& prefix, const std::string& command, std::ostream& err) {
  const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
  const std::string shown = dir.empty() ? std::string(".") : dir.string();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir.empty() ? std::filesystem::path(".") : dir, ec)) {
    err << "bzg " << command << ": cannot write " << prefix << ".*: " << shown << " is not a directory\n";
    return false;
  }
  if (::access(shown.c_str(), W_OK) != 0) {
    err << "bzg " << command << ": cannot write " << prefix << ".*: " << shown << " is not writable\n";
    return false;
  }
  return true;
}

}  // namespace bzg
