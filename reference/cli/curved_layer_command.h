// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg curved-layer INPUT -o PREFIX`: a debugging and teaching subcommand. Writes the face
// elements (Sec. 4.2, both sides) of every strongly guardable patch to PREFIX.msh (Gmsh 4.1,
// Lagrange nodes computed exactly from the control points, then rounded, in Gmsh's node
// order) and reports the patches that are not strongly guardable (Def. 5).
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
