// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg mesh INPUT -o PREFIX [--skip-validation] [--max-depth D] [--threads K] [--quiet]`: Algorithm
// 1 (Sec. 3.3) starts by checking the input conditions of Sec. 3.2, since on an invalid input
// (crossing patches, a collapsed edge) subdivision never resolves the overlap and the
// algorithm would run until a limit. Invalid input: the problems on stdout (as `bzg
// validate` prints them), one line on stderr, exit 1, nothing written; inconclusive: exit 3.
// --skip-validation is for experts who know their input satisfies Sec. 3.2.
//
// The volume mesher itself (edge elements, straight elements, TetGen, output) is not in this
// version: after the validation gate the command says so and exits 2, writing nothing.
#pragma once

#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct MeshOptions {
  std::string input;
  std::string prefix;
  bool skip_validation = false;
  int max_depth = 6;  // validation subdivision levels
  unsigned threads = 1;
  bool quiet = false;
};

ExitCode run_mesh(const MeshOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
