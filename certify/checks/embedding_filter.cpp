// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/embedding_filter.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <span>

#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/simplex.h"
#include "certify/checks/direction_search.h"
#include "certify/checks/fixed_vector.h"

namespace bzg::certify {

namespace {

using direction::V3;
using Net = std::vector<BoundedPoint>;
using Points = std::span<const BoundedPoint>;

// The temporaries' sizes, in place (fixed_vector.h): a facet's net, away_from_edge's n rows of
// n + 1, and what one signs_verified call collects (two such differences and an edge's).
constexpr std::size_t kMaxNet = simplex2_count(kMaxCertifyDegree);
constexpr std::size_t kMaxAway = kMaxCertifyDegree * (kMaxCertifyDegree + 1);
constexpr std::size_t kMaxDirections = 2 * kMaxAway + kMaxCertifyDegree;
using NetHere = FixedVector<BoundedPoint, kMaxNet>;

std::size_t corner_index(int n, int c) {
  return c == 0   ? simplex2_index(n, 0, 0)
         : c == 1 ? simplex2_index(n, n, 0)
                  : simplex2_index(n, 0, n);
}

V3 approx(const BoundedPoint& p) {
  return {p[0].value, p[1].value, p[2].value};
}

BoundedPoint minus(const BoundedPoint& a, const BoundedPoint& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// A proposed direction as exact filter inputs: components below the filter's range flushed to
// zero (a different direction, verified as it is), nothing when none is left.
std::optional<BoundedPoint> as_input(const V3& c) {
  BoundedPoint m;
  bool nonzero = false;
  for (std::size_t k = 0; k < 3; ++k) {
    double x = std::isfinite(c[k]) ? c[k] : 0;
    if (!in_filter_range(x)) x = 0;
    nonzero = nonzero || x != 0;
    m[k] = BoundedDouble::exact(x);
  }
  if (!nonzero) return std::nullopt;
  return m;
}

BoundedDouble dot(const BoundedPoint& m, const BoundedPoint& p) {
  BoundedDouble s = m[0] * p[0];
  s.add_product(m[1], p[1]);
  s.add_product(m[2], p[2]);
  return s;
}

// Every m.x certainly has the sign `sign`.
bool all_signed(const BoundedPoint& m, Points xs, int sign) {
  for (const BoundedPoint& x : xs)
    if (dot(m, x).sign_if_certain() != sign) return false;
  return true;
}

// positive_direction on the approximate values of xs (each multiplied by its sign), verified by
// the filter on the bounded values.
bool signs_verified(std::initializer_list<std::pair<Points, int>> groups) {
  FixedVector<V3, kMaxDirections> xs;
  for (const auto& [net, sign] : groups)
    for (const BoundedPoint& x : net) xs.push_back(direction::scale(approx(x), sign));
  const auto c = direction::positive_direction(xs);
  if (!c) return false;
  const auto m = as_input(*c);
  if (!m) return false;
  for (const auto& [net, sign] : groups)
    if (!all_signed(*m, net, sign)) return false;
  return true;
}

// The filter's version of boundary_embedding.cpp's separated(): the same candidate planes; a
// plane separates when the enclosures of m.p over one net all lie below those over the other.
bool separated(const Net& a, const Net& b, int n) {
  const auto corner_edges = [&](const Net& p) {
    const V3 c0 = approx(p[corner_index(n, 0)]), c1 = approx(p[corner_index(n, 1)]),
             c2 = approx(p[corner_index(n, 2)]);
    return std::array<V3, 3>{direction::sub(c1, c0), direction::sub(c2, c1),
                             direction::sub(c0, c2)};
  };
  const auto ea = corner_edges(a), eb = corner_edges(b);
  V3 ca{0, 0, 0}, cb{0, 0, 0};
  for (const BoundedPoint& p : a) ca = direction::add(ca, approx(p));
  for (const BoundedPoint& p : b) cb = direction::add(cb, approx(p));
  FixedVector<V3, 6 + 3 * 3> candidates;
  for (const V3& c : {V3{1, 0, 0}, V3{0, 1, 0}, V3{0, 0, 1}, direction::cross(ea[0], ea[1]),
                      direction::cross(eb[0], eb[1]),
                      direction::sub(direction::scale(cb, 1.0 / static_cast<double>(b.size())),
                                     direction::scale(ca, 1.0 / static_cast<double>(a.size())))})
    candidates.push_back(c);
  for (const V3& x : ea)
    for (const V3& y : eb) candidates.push_back(direction::cross(x, y));
  for (const V3& c : candidates) {
    const auto m = as_input(direction::unit(c));
    if (!m) continue;
    double alo = INFINITY, ahi = -INFINITY, blo = INFINITY, bhi = -INFINITY;
    for (const BoundedPoint& p : a) {
      const auto e = dot(*m, p).enclosure();
      alo = std::min(alo, e[0]);
      ahi = std::max(ahi, e[1]);
    }
    for (const BoundedPoint& p : b) {
      const auto e = dot(*m, p).enclosure();
      blo = std::min(blo, e[0]);
      bhi = std::max(bhi, e[1]);
    }
    if (ahi < blo || bhi < alo) return true;
  }
  return false;
}

// boundary_embedding.cpp's touch_only_at_corner: a plane through the shared corner with a's
// other control points strictly on one side and b's strictly on the other.
bool touch_only_at_corner(const Net& a, int ka, const Net& b, int kb, int n) {
  const auto spokes = [n](const Net& p, int corner) {
    const std::size_t c = corner_index(n, corner);
    NetHere out;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (k != c) out.push_back(minus(p[k], p[c]));
    return out;
  };
  const NetHere sa = spokes(a, ka), sb = spokes(b, kb);
  return signs_verified({{sa, 1}, {sb, -1}});
}

// The net with corners (old perm[0], old perm[1], old perm[2]), as boundary_embedding.cpp's
// permuted().
NetHere permuted(const Net& net, int n, const std::array<int, 3>& perm) {
  NetHere out(net.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      const std::array<int, 3> y{n - i - j, i, j};
      std::array<int, 3> x{};
      for (std::size_t m = 0; m < 3; ++m) x[static_cast<std::size_t>(perm[m])] = y[m];
      out[simplex2_index(n, i, j)] = net[simplex2_index(n, x[1], x[2])];
    }
  return out;
}

// boundary_embedding.cpp's away_from_edge, each coefficient times a positive integer (no
// division, so no rounding of weights): row j, of degree n - j, is elevated to degree n with
// the weights k and (m + 1 - k) and no division by m + 1, which multiplies it by
// f_j = n! / (n - j)!; the coefficients of DA become f_j (F_j - F_0), the same signs.
FixedVector<BoundedPoint, kMaxAway> away_from_edge(const NetHere& q, int n) {
  using Row = FixedVector<BoundedPoint, kMaxCertifyDegree + 1>;
  FixedVector<BoundedPoint, kMaxAway> out;
  for (int j = 1; j <= n; ++j) {
    Row row;
    for (int i = 0; i + j <= n; ++i) row.push_back(q[simplex2_index(n, i, j)]);
    long factor = 1;
    for (int m = n - j; m < n; ++m) {
      Row d(row.size() + 1);
      for (int k = 0; k <= m + 1; ++k)
        for (std::size_t x = 0; x < 3; ++x) {
          BoundedDouble v(0);
          if (k > 0) v.add_product(BoundedDouble(k), row[static_cast<std::size_t>(k - 1)][x]);
          if (k <= m) v.add_product(BoundedDouble(m + 1 - k), row[static_cast<std::size_t>(k)][x]);
          d[static_cast<std::size_t>(k)][x] = v;
        }
      row = d;
      factor *= m + 1;
    }
    for (int k = 0; k <= n; ++k) {
      BoundedPoint diff;
      for (std::size_t x = 0; x < 3; ++x)
        diff[x] = row[static_cast<std::size_t>(k)][x] -
                  BoundedDouble(factor) * q[simplex2_index(n, k, 0)][x];
      out.push_back(diff);
    }
  }
  return out;
}

// boundary_embedding.cpp's meet_only_on_edge for the shared edge (a0 -> a1) = (b0 -> b1); the
// edge nets are equal by the contact, so the edge's differences G come from a.
bool meet_only_on_edge(const Net& a, int a0, int a1, const Net& b, int b0, int b1, int n) {
  const NetHere qa = permuted(a, n, {a0, a1, 3 - a0 - a1});
  const NetHere qb = permuted(b, n, {b0, b1, 3 - b0 - b1});
  const auto da = away_from_edge(qa, n), db = away_from_edge(qb, n);
  FixedVector<BoundedPoint, kMaxCertifyDegree> g;
  for (int i = 0; i < n; ++i)
    g.push_back(minus(qa[simplex2_index(n, i + 1, 0)], qa[simplex2_index(n, i, 0)]));
  return signs_verified({{da, 1}, {db, -1}, {g, 1}}) &&
         signs_verified({{da, 1}, {db, -1}, {g, -1}});
}

}  // namespace

bool separate_by_filter(const Net& a, const Net& b, int n, const FacetContact& contact) {
  // The contact of the whole facets, as boundary_embedding.cpp's piece_contact at depth 0:
  // corner pairs, one per corner of a.
  FixedVector<std::array<int, 2>, 3> points;
  for (const auto& v : contact.vertices)
    if (std::none_of(points.begin(), points.end(), [&](const auto& p) { return p[0] == v[0]; }))
      points.push_back(v);
  if (contact.edge && points.size() == 2) {
    const auto [a1, a2, b1, b2] = *contact.edge;
    return meet_only_on_edge(a, a1, a2, b, b1, b2, n);
  }
  if (points.size() == 1) return touch_only_at_corner(a, points[0][0], b, points[0][1], n);
  if (points.empty()) return separated(a, b, n);
  return false;
}

std::optional<bool> flat_by_filter(const Net& net, int n) {
  const BoundedPoint& c0 = net[corner_index(n, 0)];
  const BoundedPoint& c1 = net[corner_index(n, 1)];
  const BoundedPoint& c2 = net[corner_index(n, 2)];
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        BoundedDouble d = BoundedDouble(n) * net[simplex2_index(n, i, j)][k];
        d -= BoundedDouble(n - i - j) * c0[k];
        d -= BoundedDouble(i) * c1[k];
        d -= BoundedDouble(j) * c2[k];
        if (d.sign_if_certain()) return false;
      }
  return std::nullopt;
}

std::array<std::array<double, 3>, 2> enclosing_box(std::span<const BoundedPoint> net) {
  std::array<std::array<double, 3>, 2> box{
      {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}}};
  for (const BoundedPoint& p : net)
    for (std::size_t k = 0; k < 3; ++k) {
      const auto e = p[k].enclosure();
      box[0][k] = std::min(box[0][k], e[0]);
      box[1][k] = std::max(box[1][k], e[1]);
    }
  return box;
}

}  // namespace bzg::certify
