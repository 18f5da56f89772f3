// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading the input patch file for a bzg subcommand: on an unreadable file, one line
// "bzg COMMAND: FILE:LINE: message" on err and nothing else.
#pragma once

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

}  // namespace bzg
