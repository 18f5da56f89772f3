// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/edge_sectors.h"

#include <algorithm>
#include <sstream>

#include "reference/guard/guardability.h"

namespace bzg {

namespace {

// The derivative of the Bezier curve with these control points at t (de Casteljau on the
// differences).
Vec3 curve_derivative(const std::vector<Vec3>& b, const Scalar& t) {
  std::vector<Vec3> d;
  for (std::size_t i = 0; i + 1 < b.size(); ++i) d.push_back(b[i + 1] - b[i]);
  while (d.size() > 1) {
    for (std::size_t i = 0; i + 1 < d.size(); ++i) d[i] = (1 - t) * d[i] + t * d[i + 1];
    d.pop_back();
  }
  return static_cast<long>(b.size() - 1) * d.front();
}

// Exact angular position around the tangent in the frame (e1, e2): the half (0 for angles in
// [0, pi), 1 for [pi, 2 pi)) and the coordinates.
struct Angle {
  int half;
  Scalar x, y;
};

Angle angle_of(const Vec3& d, const Vec3& e1, const Vec3& e2) {
  Angle a{0, dot(d, e1), dot(d, e2)};
  a.half = (a.y > 0 || (a.y == 0 && a.x > 0)) ? 0 : 1;
  return a;
}

// a before b counter-clockwise from e1; equal directions compare equal.
bool before(const Angle& a, const Angle& b) {
  if (a.half != b.half) return a.half < b.half;
  return a.x * b.y - a.y * b.x > 0;
}

bool same_direction(const Angle& a, const Angle& b) {
  return a.half == b.half && a.x * b.y - a.y * b.x == 0;
}

}  // namespace

const std::vector<Scalar>& sector_parameters() {
  static const std::vector<Scalar> ts{rational(1, 2), rational(1, 3), rational(2, 3),
                                      rational(1, 5), rational(4, 5), rational(1, 7)};
  return ts;
}

Vec3 transverse_direction(const BezierTriangle& net, int local_edge, const Scalar& w, const Vec3& tangent) {
  const ParamPoint p = unit_edge_point(local_edge, w);
  const Vec3 du = evaluate(partial_u(net), p), dv = evaluate(partial_v(net), p);
  // Into the surface: v grows from edge 0, u + v falls from edge 1, u grows from edge 2.
  const Vec3 inward = local_edge == 0 ? dv : local_edge == 1 ? -du : du;
  return inward - (dot(inward, tangent) / dot(tangent, tangent)) * tangent;
}

std::optional<EdgeFan> edge_fan(const std::vector<Vec3>& edge, const std::vector<EdgeSurface>& surfaces,
                                std::string* why) {
  const std::size_t k = surfaces.size();
  std::ostringstream reason;
  for (const Scalar& t : sector_parameters()) {
    const Vec3 tangent = curve_derivative(edge, t);
    if (tangent == Vec3{}) continue;
    std::vector<Vec3> d, normal;
    for (const EdgeSurface& s : surfaces) {
      const Scalar w = s.reversed ? 1 - t : t;
      d.push_back(transverse_direction(s.net, s.local_edge, w, tangent));
      const ParamPoint p = unit_edge_point(s.local_edge, w);
      normal.push_back(cross(evaluate(partial_u(s.net), p), evaluate(partial_v(s.net), p)));
    }
    if (std::find(d.begin(), d.end(), Vec3{}) != d.end()) continue;
    const Vec3 e1 = d.front(), e2 = cross(tangent, d.front());
    std::vector<Angle> angle;
    for (const Vec3& di : d) angle.push_back(angle_of(di, e1, e2));
    EdgeFan fan{{}, {}, t};
    for (std::size_t i = 0; i < k; ++i) fan.order.push_back(i);
    std::sort(fan.order.begin(), fan.order.end(),
              [&](std::size_t a, std::size_t b) { return before(angle[a], angle[b]); });
    bool tie = false;
    for (std::size_t i = 0; i + 1 < k; ++i)
      if (same_direction(angle[fan.order[i]], angle[fan.order[i + 1]])) {
        tie = true;
        reason.str("");
        reason << "surfaces " << fan.order[i] << " and " << fan.order[i + 1]
               << " leave the edge in the same direction at every tried point (a zero angle)";
      }
    if (tie) continue;
    // Side of surface s facing counter-clockwise: the one its normal points to, if the normal
    // has a positive part along t x d (d turned a quarter counter-clockwise).
    const auto ccw_side = [&](std::size_t s) {
      return dot(normal[s], cross(tangent, d[s])) > 0 ? Side::Positive : Side::Negative;
    };
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t a = fan.order[i], b = fan.order[(i + 1) % k];
      fan.sectors.push_back(Sector{a, b, ccw_side(a), opposite(ccw_side(b))});
    }
    return fan;
  }
  if (why) *why = reason.str().empty() ? "the edge has no regular point to order its surfaces at" : reason.str();
  return std::nullopt;
}

}  // namespace bzg
