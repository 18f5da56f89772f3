// SPDX-License-Identifier: AGPL-3.0-or-later
// A proof that two curved pieces cross (Sec. 3.2, "No Intersection"): on a line sigma(tau) in
// a's parameter domain, F(tau, s, t) = a(sigma(tau)) - b(s, t) has a zero in a small box X,
// shown by the Krawczyk test K(X) inside X in exact rational interval arithmetic (the
// approximate zero and the preconditioner come from double-precision Newton; only the test
// decides). A zero with all parameters strictly inside both pieces is an intersection point
// of the two input patches away from their boundaries.
#pragma once

#include <optional>

#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"

namespace bzg {

struct CrossingWitness {
  Vec3 near;           // a(sigma(tau~)), within the proven box's image
  ParamPoint a_point;  // sigma(tau~) in a's parameter domain
  ParamPoint b_point;  // (s~, t~) in b's
  Scalar radius;       // the box half-width in every parameter
};

// a and b are pieces of two patches over the parameter triangles a_domain, b_domain of those
// patches; the proven zero must lie strictly inside the patches' domains (it may lie on the
// pieces' own edges: the pieces' nets are the patches' polynomials).
std::optional<CrossingWitness> prove_crossing(const BezierTriangle& a,
                                              const ParamTriangle& a_domain,
                                              const BezierTriangle& b,
                                              const ParamTriangle& b_domain);

}  // namespace bzg
