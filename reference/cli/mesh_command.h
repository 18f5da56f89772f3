// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg mesh INPUT -o PREFIX [--mu M] [--interior-only] [--bbox-margin R] [--tetgen-switches S] [--max-triangles N]
// [--time-limit S] [--no-certify] [--skip-validation] [--max-depth D] [--threads K] [--quiet]`:
// Algorithm 1 end to end (Sec. 3.3; reference/straight/volume_mesh.h) on a bounding box around
// the input, or with --interior-only inside a closed input (Fig. 1), behind the validation gate
// (Sec. 3.2). The exact mesh is certified by the
// independent certifier (as a library) unless --no-certify, and so is the regularity of the
// double-rounded copy in PREFIX.msh (Sec. 7.1), which is reported, not hidden.
// Writes PREFIX.bzg, PREFIX.msh and PREFIX.report.json (mesh_output.h), only when the mesh is
// complete and (unless --no-certify) fully certified. Exit 0 then; 1 invalid input, a failed
// stage check or no certificate; 2 usage or unreadable input; 3 a limit reached or validation
// inconclusive. Nothing named PREFIX.* is left behind otherwise.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct MeshOptions {
  std::string input;
  std::string prefix;
  std::string mu = "1";
  double bbox_margin = 0.1;
  bool interior_only = false;
  std::string tetgen_switches = "pYMQ";
  std::optional<std::size_t> max_triangles;
  std::optional<double> time_limit;
  bool certify = true;
  bool skip_validation = false;
  int max_depth = 6;  // validation subdivision levels
  unsigned threads = 1;
  bool quiet = false;
};

ExitCode run_mesh(const MeshOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
