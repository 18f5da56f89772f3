// SPDX-License-Identifier: AGPL-3.0-or-later
// "No Degeneracy" (Sec. 3.2): where two patches meet, their normals are never opposite,
// N_P(x) != -lambda N_Q(x) for lambda > 0 (the patches would form a zero angle).
#pragma once

#include <optional>
#include <utility>

#include "reference/core/bezier_triangle.h"
#include "reference/validate/normal_net.h"

namespace bzg {

struct EdgeDegeneracy {
  Validity verdict = Validity::Valid;
  std::optional<Scalar>
      at;  // Invalid: the parameter t along P's edge where the normals are opposite
};

// Along P's local edge ep, which Q has as its local edge eq (same control points, either
// direction): both normals restricted to the edge are univariate Bernstein polynomials; on
// each sub-interval, a direction with positive dot product with all coefficients of both
// proves they are never opposite there; else bisect (max_depth levels).
EdgeDegeneracy check_edge_degeneracy(const BezierTriangle& p, int ep, const BezierTriangle& q,
                                     int eq, int max_depth);

// At a shared corner: the normals there, exactly.
bool opposite_normals_at_corner(const BezierTriangle& p, int cp, const BezierTriangle& q, int cq);

// At a shared corner: a local edge of P and one of Q that leave it in the same direction, if
// any (exact). Not a degeneracy of Sec. 3.2 (the normals need not be opposite), but a
// tangential contact that the shared-corner certificate cannot separate: a diagnosis for
// Inconclusive reports.
std::optional<std::pair<int, int>> common_tangent_at_corner(const BezierTriangle& p, int cp,
                                                            const BezierTriangle& q, int cq);

}  // namespace bzg
