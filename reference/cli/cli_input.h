// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading the input patch file for a bzg subcommand: on an unreadable file, one line
// "bzg COMMAND: FILE:LINE: message" on err and nothing else.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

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

// Whether the files `outputs` (PREFIX.*) can be created: PREFIX names files (not empty, not a
// directory), its directory exists and is writable, and no output path is a directory (the
// old result would be deleted or the rename would fail after the work). Checked before the work (a mesh
// can take minutes), with one line "bzg COMMAND: cannot write PREFIX.*: ..." on err.
inline bool output_prefix_writable(const std::string& prefix, const std::vector<std::string>& outputs,
                                   const std::string& command, std::ostream& err) {
  const std::filesystem::path path(prefix);
  const std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  const auto refuse = [&](const std::string& why) {
    err << "bzg " << command << ": cannot write " << prefix << ".*: " << why << "\n";
    return false;
  };
  if (!path.has_filename()) return refuse("the prefix names a directory, not files");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return refuse(dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0) return refuse(dir.string() + " is not writable");
  for (const std::string& out : outputs)
    if (std::filesystem::is_directory(out, ec)) return refuse(out + " is a directory");
  return true;
}

}  // namespace bzg
