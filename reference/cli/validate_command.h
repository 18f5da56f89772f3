// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg validate INPUT [--json] [--max-depth D] [--threads K] [--quiet]`: the input conditions of
// Sec. 3.2, one line per problem naming the patches (index, record, line, group), the check and the
// location. Exit 0 valid, 1 invalid, 3 inconclusive, 2 unreadable.
#pragma once

#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"
#include "certify/io/patch_file.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/validate.h"

namespace bzg {

struct ValidateOptions {
  std::string input;
  bool json = false;
  int max_depth = 6;
  unsigned threads = 1;
  bool quiet = false;  // no progress on stderr
};

ExitCode run_validate(const ValidateOptions& options, std::ostream& out, std::ostream& err);

// The text report: one line per problem, then the summary line. Shared with `bzg mesh`.
void write_validation_text(const PatchFile& file, const InputPatches& in, const Validation& v,
                           std::ostream& out);

// The exit code of a verdict: 0 valid, 1 invalid, 3 inconclusive.
ExitCode exit_code(Validity v);

// Validation of the input's patches (lenses allowed), with progress on err unless quiet.
Validation validate_input(const InputPatches& in, int max_depth, unsigned threads, bool quiet,
                          const std::string& command, std::ostream& err);

}  // namespace bzg
