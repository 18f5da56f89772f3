// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg curved-layer INPUT -o PREFIX [--mu M] [--max-triangles N] [--time-limit S] [--quiet]
// [--no-subdivision] [--skip-validation] [--max-depth D] [--threads K]`: Algorithm 1's loop
// (Sec. 3.3, reference/elements/layer_loop.h) after the validation gate (Sec. 3.2), writing the
// whole curved layer to PREFIX.bzg (exact, with patch provenance) and PREFIX.msh (Gmsh 4.1),
// and printing the paper's Table 1 columns for the layer. Exit 0 when the layer is complete,
// 1 invalid input, 2 usage or unreadable input, 3 a limit reached (which one, and how far the
// loop got; nothing written). --no-subdivision builds what stands on the input as it is (face
// elements of strongly guardable patches, edge elements where they can be built), writes it,
// lists what is missing and which pairs overlap, and exits 1 unless that layer is complete.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct CurvedLayerOptions {
  std::string input;
  std::string prefix;
  std::string mu = "1";  // exact rational, e.g. 1/10
  std::optional<std::size_t> max_triangles;
  std::optional<double> time_limit;  // seconds
  bool quiet = false;
  bool no_subdivision = false;
  bool skip_validation = false;
  int max_depth = 6;  // validation subdivision levels
  unsigned threads = 1;
};

ExitCode run_curved_layer(const CurvedLayerOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
