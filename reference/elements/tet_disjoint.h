// SPDX-License-Identifier: AGPL-3.0-or-later
// Interior-disjointness of two straight tetrahedra (the linear versions of elements, Sec.
// 4.6), exact: by the separating axis theorem for convex polytopes, the interiors of two
// non-degenerate tetrahedra are disjoint iff some axis among the 4 + 4 facet normals and the
// 6 x 6 cross products of an edge of each has projections that overlap in at most a point
// (0 lies outside the interior of the Minkowski difference A - B exactly when a facet plane
// of A - B weakly separates, and those planes have these normals). Touching in a vertex, an
// edge or a facet is allowed; the stricter test of Sec. 4.6 for the whole layer (overlap
// unless the intersection is exactly a shared vertex, edge or facet) builds on it.
#pragma once

#include <array>

#include "reference/core/bezier_tet.h"

namespace bzg {

using StraightTet = std::array<Vec3, 4>;

// The corners (p_000, p_n00, p_0n0, p_00n).
StraightTet linear_version(const BezierTet& h);

// The ranges of a's and b's corners projected onto m (dot products, exact): the one formula
// behind the weak (here) and strict (tet_contact.h) separation tests.
struct Projections {
  Scalar a_min, a_max, b_min, b_max;
};
Projections project(const StraightTet& a, const StraightTet& b, const Vec3& m);

// Precondition: both tetrahedra have positive volume.
bool interiors_disjoint(const StraightTet& a, const StraightTet& b);

}  // namespace bzg
