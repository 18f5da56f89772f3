// SPDX-License-Identifier: AGPL-3.0-or-later
// The validation gate in front of Algorithm 1 (Sec. 3.3 assumes the input conditions of Sec.
// 3.2): on an invalid input subdivision never resolves a crossing or a collapsed edge, so the
// loop would run until a limit. Invalid input: the problems on `out` (as `bzg validate` prints
// them), one line on `err`, exit 1; inconclusive: exit 3. Nothing is written either way.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "certify/io/exit_code.h"
#include "certify/io/patch_file.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

struct GateOptions {
  std::string command;  // "mesh", "curved-layer": names the messages
  int max_depth = 6;    // validation subdivision levels
  unsigned threads = 1;
  bool quiet = false;
};

// Nothing when the input is valid; otherwise the exit code, with the messages written.
std::optional<ExitCode> validation_gate(const PatchFile& file, const InputPatches& in, const GateOptions& options,
                                        std::ostream& out, std::ostream& err);

// The input Algorithm 1's loop is not known to finish on (tangent_corners.h: patches tangent
// at a shared corner within reach of a boundary edge's auxiliary triangle): one line on `err`
// naming the patches and the corner, exit 1. Runs with --skip-validation too: the loop would
// only run to a limit.
std::optional<ExitCode> termination_gate(const PatchFile& file, const InputPatches& in,
                                         const std::vector<BezierTriangle>& nets, const PatchMesh& mesh,
                                         const std::string& command, std::ostream& err);

}  // namespace bzg
