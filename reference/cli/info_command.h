// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg info INPUT [--json]`: what the input holds and how its patches connect (Sec. 3.2).
#pragma once

#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct InfoOptions {
  std::string input;
  bool json = false;
  bool allow_lenses = false;  // keep distinct edges between the same corners (patch_mesh.h)
};

// Writes the report to out and one-line errors to err.
ExitCode run_info(const InfoOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
