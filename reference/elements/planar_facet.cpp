// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/planar_facet.h"

namespace bzg {

bool is_planar(const BezierTriangle& t) {
  const auto c = t.corners();
  const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
  for (const Vec3& p : t.points())
    if (dot(n, p - c[0]) != 0) return false;
  return n != Vec3{};
}

bool has_straight_edges(const BezierTriangle& t) {
  for (int e = 0; e < 3; ++e) {
    const std::vector<Vec3> pts = edge_control_points(t, e);
    const Vec3 d = pts.back() - pts.front();
    for (const Vec3& p : pts)
      if (cross(d, p - pts.front()) != Vec3{}) return false;
  }
  return true;
}

}  // namespace bzg
