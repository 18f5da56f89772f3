// SPDX-License-Identifier: AGPL-3.0-or-later
// "tetrahedralize the remaining space" (Algorithm 1, last lines; Sec. 4.4): the polyhedral
// domain between the curved layer's free boundary and a bounding box, meshed by TetGen
// (Debian libtet1.5-dev) and mapped back exactly, then checked exactly:
//   - TetGen's input points are the exact corners rounded to double; output points with an
//     index below their number are mapped back to those rationals, the others (Steiner points,
//     interior only under -Y) are exact doubles, i.e. rationals;
//   - every tetrahedron has positive volume with the exact coordinates (TetGen's predicates ran
//     on the rounded input and cannot promise it);
//   - the straight part's boundary is exactly the free facets plus a triangulation of the box:
//     every free facet is a facet of exactly one tetrahedron, on its outer side, and every
//     other unshared facet lies on a box face, the box faces' areas covered exactly.
// What fails is reported with the facets involved; nothing is repaired.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reference/elements/tet_disjoint.h"
#include "reference/patches/input_patches.h"
#include "reference/straight/free_boundary.h"

namespace bzg {

struct StraightDomain {
  std::vector<StraightTet> tets;   // exact corners, positively oriented
  std::size_t steiner_points = 0;  // points TetGen added
  std::vector<std::string> problems;  // empty when every check holds
  bool ok() const { return problems.empty(); }
};

// The box b enlarged by fraction times its diagonal on every side (the margin is the double
// value of that length, read exactly: any positive margin is a valid box).
BoundingBox enlarged_box(const BoundingBox& b, double fraction);

// TetGen on the free facets and the box, if any (without one, TetGen keeps what the facets
// enclose: the inside of a closed input's inner layer). Precondition: the box strictly contains
// every free facet; hole_points lie strictly inside layer elements, at least one per connected
// part of the layer. `switches` are TetGen's ("pYMQ" by default: a PLC, no Steiner points on its
// facets, coplanar facets kept apart, quiet). Failures of TetGen itself are in `problems`; the
// exact checks are check_straight_domain's.
StraightDomain tetrahedralize_domain(const FreeBoundary& free, const std::optional<BoundingBox>& box,
                                     const std::vector<Vec3>& hole_points, const std::string& switches = "pYMQ");

// The exact checks above: positive volumes, and the straight part's boundary is exactly the
// facets `free` plus, with a box, a triangulation of the box.
std::vector<std::string> check_straight_domain(const std::vector<StraightTet>& tets, const FacetSet& free,
                                               const std::optional<BoundingBox>& box);

}  // namespace bzg
