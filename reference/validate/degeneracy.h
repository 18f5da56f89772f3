// SPDX-License-Identifier: AGPL-3.0-or-later
// "No Degeneracy" (Sec. 3.2): where two patches meet, they never form a zero angle. The paper
// writes N_P(x) != -lambda N_Q(x), lambda > 0, for consistently oriented patches. Input
// orientation is free here (face elements are made on both sides; non-manifold edges cannot be
// oriented consistently), so the test follows the orientation each patch actually has: along a
// shared edge run the same way by both, the zero angle is N_P = +lambda N_Q.
#pragma once

#include <array>
#include <optional>
#include <utility>

#include "reference/core/bezier_triangle.h"
#include "reference/validate/normal_net.h"

namespace bzg {

struct EdgeDegeneracy {
  Validity verdict = Validity::Valid;
  std::optional<Scalar> at;     // Invalid: the parameter t along P's edge of the zero angle
  bool same_direction = false;  // P and Q run the edge the same way (so N_P = +lambda N_Q is
                                // the zero angle), not opposite ways (N_P = -lambda N_Q)
};

// Along P's local edge ep, which Q has as its local edge eq (same control points, either
// direction): both normals restricted to the edge are univariate Bernstein polynomials. Run
// opposite ways (consistent orientation), the zero angle is N_P = -lambda N_Q; run the same
// way (one patch reversed), N_P = +lambda N_Q, so Q's normals are negated first. On each
// sub-interval, a direction with positive dot product with all coefficients of both proves
// there is no zero angle there; else bisect (max_depth levels).
EdgeDegeneracy check_edge_degeneracy(const BezierTriangle& p, int ep, const BezierTriangle& q,
                                     int eq, int max_depth);

// N at corner c, up to a positive factor (n^2): exact, from the two edge tangents there.
Vec3 corner_normal(const BezierTriangle& t, int c);

// The directions in which the two local edges through corner c leave it, with the local
// edge: edge c runs from the corner, edge c + 2 (mod 3) runs into it.
std::array<std::pair<int, Vec3>, 2> corner_tangents(const BezierTriangle& t, int c);

// x (in the plane of a and b) lies in the closed cone {alpha a + beta b : alpha, beta >= 0},
// a x b != 0 (exact).
bool in_sector(const Vec3& x, const Vec3& a, const Vec3& b);

// At a corner shared without an edge there is no edge to relate the two orientations, so the
// test is orientation-free: a zero angle iff the tangent planes coincide (corner normals
// parallel, either sign) and the two tangent sectors at the corner (the cones of the two edge
// tangents leaving it, each less than pi for a regular patch) share a direction. Disjoint
// sectors in one plane (two flat triangles touching at a corner, a fan) form a positive angle.
// Precondition: both patches regular at the corner (corner_normal != 0).
bool zero_angle_at_corner(const BezierTriangle& p, int cp, const BezierTriangle& q, int cq);

// At a shared corner: a local edge of P and one of Q that leave it in the same direction, if
// any (exact). Not a degeneracy of Sec. 3.2 (the normals need not be opposite), but a
// tangential contact that the shared-corner certificate cannot separate: a diagnosis for
// Inconclusive reports.
std::optional<std::pair<int, int>> common_tangent_at_corner(const BezierTriangle& p, int cp,
                                                            const BezierTriangle& q, int cq);

}  // namespace bzg
