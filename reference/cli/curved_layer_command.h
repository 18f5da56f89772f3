// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg curved-layer INPUT -o PREFIX`: the curved layer of the input as it stands, without
// subdivision: face elements (Sec. 4.2, both sides) of every strongly guardable patch and the
// edge elements (Sec. 4.3, Algorithms 3 and 4) of every edge they make coverable, written to
// PREFIX.msh (Gmsh 4.1, Lagrange nodes computed exactly from the control points, then
// rounded, in Gmsh's node order) with one physical group per kind: "Face +n", "Face -n",
// "InnerEdge", "BoundaryEdge", "BoundaryEdge auxiliary" (the names `bzg render` colours by).
// Reports the patches that are not strongly guardable (Def. 5) and the edges left uncovered,
// with the reason.
#pragma once

#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct CurvedLayerOptions {
  std::string input;
  std::string prefix;
  std::string mu = "1";  // exact rational, e.g. 1/10
};

ExitCode run_curved_layer(const CurvedLayerOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
