// SPDX-License-Identifier: AGPL-3.0-or-later
// Sectors around an edge (Sec. 4.3): the k surfaces incident at a curved edge divide the space
// around it into k sectors; each sector holds one side of two surfaces, and the two face
// elements on those sides are "adjacent" (Algorithm 3 fills the gap between them). Exact.
//
// Cyclic order: at a point x of the edge with tangent t (the edge's canonical direction),
// each surface leaves the edge in a transverse direction d (its inward derivative minus the
// part along t). The surfaces are sorted by the angle of d counter-clockwise around t (right
// hand rule), compared exactly with half-planes and cross products, with no angle computed.
// Valid input (Sec. 3.2, No Degeneracy and No Intersection) has distinct directions at every
// edge point and the same order at all of them; the order is read at the first parameter of
// kSectorParameters where all directions are distinct. Ties at every one of them mean that
// two surfaces leave the edge in the same direction (a zero angle there): no order.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reference/core/bezier_triangle.h"
#include "reference/elements/face_element.h"

namespace bzg {

// One surface incident at the edge: a patch (or an auxiliary triangle, Algorithm 4) whose
// local edge `local_edge` lies on the edge, reversed if it runs the canonical direction
// backwards.
struct EdgeSurface {
  BezierTriangle net;
  int local_edge = 0;
  bool reversed = false;
};

// The two sides of surfaces facing into one sector: `first` is the side of surface
// order[i] facing counter-clockwise, `second` the side of order[i + 1] facing clockwise.
struct Sector {
  std::size_t first = 0, second = 0;  // indices into the surfaces given
  Side first_side = Side::Positive, second_side = Side::Positive;
};

struct EdgeFan {
  std::vector<std::size_t> order;  // surfaces by angle around the tangent
  std::vector<Sector> sectors;     // sector i between order[i] and order[(i + 1) % k]
  Scalar parameter;                // the edge parameter (canonical direction) the order was read at
};

// The parameters along the edge (canonical direction) tried in turn.
const std::vector<Scalar>& sector_parameters();

// The sectors around an edge with control points `edge` (canonical direction). For k = 1 (a
// boundary edge) there is one sector, from the surface's one side round to its other.
// Nothing if the directions tie at every tried parameter; `why` then says which surfaces.
std::optional<EdgeFan> edge_fan(const std::vector<Vec3>& edge, const std::vector<EdgeSurface>& surfaces,
                                std::string* why = nullptr);

// Exposed for tests: a surface's transverse direction at the point of its local edge at
// parameter w in its own direction (unit_edge_point): perpendicular to t, pointing into the
// surface. Zero only where the surface is not regular.
Vec3 transverse_direction(const BezierTriangle& net, int local_edge, const Scalar& w, const Vec3& tangent);

}  // namespace bzg
