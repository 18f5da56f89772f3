// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/separation.h"

#include <algorithm>
#include <tuple>

#include "reference/guard/guardability.h"
#include "reference/guard/half_space.h"

namespace bzg {

namespace {

struct Extent {
  Scalar lo, hi;
};

Extent extent(const BezierTriangle& t, const Vec3& m) {
  Extent e{dot(m, t.points().front()), dot(m, t.points().front())};
  for (const Vec3& p : t.points()) {
    const Scalar d = dot(m, p);
    if (d < e.lo) e.lo = d;
    if (d > e.hi) e.hi = d;
  }
  return e;
}

bool separated_along(const BezierTriangle& a, const BezierTriangle& b, const Vec3& m) {
  if (m == Vec3{}) return false;
  const Extent ea = extent(a, m), eb = extent(b, m);
  return ea.hi < eb.lo || eb.hi < ea.lo;
}

Vec3 centroid(const BezierTriangle& t) {
  Vec3 c;
  for (const Vec3& p : t.points()) c += p;
  return rational(1, static_cast<long>(t.points().size())) * c;
}

std::vector<Vec3> differences(const std::vector<Vec3>& e) {
  std::vector<Vec3> d;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) d.push_back(e[k + 1] - e[k]);
  return d;
}

}  // namespace

bool hulls_separated(const BezierTriangle& a, const BezierTriangle& b) {
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
    if (separated_along(a, b, axis)) return true;
  const Vec3 na = base_normal(a), nb = base_normal(b), n = na + nb;
  const Vec3 d = centroid(b) - centroid(a);
  // Pieces of one smooth surface near each other are best separated across, within the
  // tangent plane: d minus its normal part.
  const Vec3 across = n == Vec3{} ? d : d - (dot(d, n) / dot(n, n)) * n;
  if (separated_along(a, b, across) || separated_along(a, b, d) || separated_along(a, b, na) ||
      separated_along(a, b, nb) || separated_along(a, b, cross(na, nb)))
    return true;
  // The separating-axis test of two (nearly flat) triangles: in-plane normals of their edges.
  for (const BezierTriangle* t : {&a, &b}) {
    const auto c = t->corners();
    const Vec3 nt = base_normal(*t);
    for (std::size_t e = 0; e < 3; ++e)
      if (separated_along(a, b, cross(nt, c[(e + 1) % 3] - c[e]))) return true;
  }
  return false;
}

std::optional<BezierTriangle> with_edge_first(const BezierTriangle& t,
                                              const std::vector<Vec3>& edge) {
  for (const BezierTriangle& s : {t, reverse(t)})
    for (int r = 0; r < 3; ++r) {
      BezierTriangle candidate = rotated(s, r);
      if (edge_control_points(candidate, 0) == edge) return candidate;
    }
  return std::nullopt;
}

bool shared_edge_certificate(const BezierTriangle& a, int ea, const BezierTriangle& b) {
  const BezierTriangle a0 = rotated(a, ea);  // edge ea becomes edge 0, same direction
  const std::vector<Vec3> edge = edge_control_points(a0, 0);
  const auto b0 = with_edge_first(b, edge);
  if (!b0) return false;
  const std::vector<Vec3> d = differences(edge);
  if (!find_half_space_normal(d)) return false;
  std::vector<Vec3> products;
  for (const Vec3& dk : d) {
    for (const Vec3& ai : red_vectors(a0).points()) products.push_back(cross(ai, dk));
    for (const Vec3& bj : red_vectors(*b0).points()) products.push_back(-cross(bj, dk));
  }
  return find_half_space_normal(products).has_value();
}

bool shared_corner_certificate(const BezierTriangle& a, int ca, const BezierTriangle& b, int cb,
                               NormalSearch search) {
  const BezierTriangle a0 = rotated(a, ca), b0 = rotated(b, cb);  // the corner becomes p_00
  std::vector<Vec3> vs = blue_vectors(a0).points();
  for (const Vec3& r : red_vectors(a0).points()) vs.push_back(r);
  for (const Vec3& x : blue_vectors(b0).points()) vs.push_back(-x);
  for (const Vec3& x : red_vectors(b0).points()) vs.push_back(-x);
  if (find_half_space_normal(vs, base_normal(a0) + base_normal(b0))) return true;
  if (search == NormalSearch::Quick) return false;
  // Two corners whose tangent wedges nearly share a direction (a lens: two edges leaving the
  // corner almost together) leave the perceptron a thin margin; the exact test decides.
  std::sort(vs.begin(), vs.end(), [](const Vec3& p, const Vec3& q) {
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  });
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  return open_half_space_normal(vs).has_value();
}

}  // namespace bzg
