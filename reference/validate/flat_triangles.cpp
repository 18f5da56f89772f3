// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/flat_triangles.h"

#include <vector>

namespace bzg {

namespace {

using Tri = std::array<Vec3, 3>;

// Sutherland-Hodgman: the part of the convex polygon `poly`, in t's plane, inside t.
std::vector<Vec3> clip(std::vector<Vec3> poly, const Tri& t) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const Vec3& a = t[e];
    const Vec3 edge = t[(e + 1) % 3] - a;
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec3& p = poly[i];
      const Vec3& q = poly[(i + 1) % poly.size()];
      const Scalar sp = det(edge, p - a, n), sq = det(edge, q - a, n);
      if (sp >= 0) out.push_back(p);
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    poly = std::move(out);
  }
  return poly;
}

// b's part in the plane of a.
std::vector<Vec3> in_plane_of(const Tri& a, const Tri& b) {
  const Vec3 n = cross(a[1] - a[0], a[2] - a[0]);
  std::array<Scalar, 3> d;
  for (std::size_t i = 0; i < 3; ++i) d[i] = dot(n, b[i] - a[0]);
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) return {b.begin(), b.end()};
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    if (d[i] == 0) out.push_back(b[i]);
    if ((d[i] > 0 && d[j] < 0) || (d[i] < 0 && d[j] > 0))
      out.push_back(b[i] + (d[i] / (d[i] - d[j])) * (b[j] - b[i]));
  }
  return out;
}

}  // namespace

bool is_flat(const BezierTriangle& t) {
  const int n = t.degree();
  const auto c = t.corners();
  bool flat = true;
  for_each_triangle_index(n, [&](int i, int j) {
    flat = flat && t.at(i, j) == rational(n - i - j, n) * c[0] + rational(i, n) * c[1] +
                                     rational(j, n) * c[2];
  });
  return flat;
}

std::optional<Vec3> common_point(const Tri& a, const Tri& b) {
  if (cross(a[1] - a[0], a[2] - a[0]) == Vec3{} || cross(b[1] - b[0], b[2] - b[0]) == Vec3{})
    return std::nullopt;
  for (const auto& [s, t] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const auto points = clip(in_plane_of(*s, *t), *s);
    if (!points.empty()) return points.front();
  }
  return std::nullopt;
}

}  // namespace bzg
