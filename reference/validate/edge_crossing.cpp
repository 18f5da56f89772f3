// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/edge_crossing.h"

#include <array>
#include <cmath>

namespace bzg {

namespace {

struct Interval {
  Scalar lo, hi;
};

// The blossom of c at (t_1, ..., t_n): de Casteljau with a different parameter per level.
Vec3 blossom(std::vector<Vec3> c, const std::vector<Scalar>& t) {
  for (std::size_t level = 0; level < t.size(); ++level)
    for (std::size_t i = 0; i + level + 1 < c.size(); ++i)
      c[i] = (1 - t[level]) * c[i] + t[level] * c[i + 1];
  return c.front();
}

std::vector<Vec3> derivative(const std::vector<Vec3>& c) {
  const Scalar n(static_cast<long>(c.size()) - 1);
  std::vector<Vec3> d;
  for (std::size_t k = 0; k + 1 < c.size(); ++k) d.push_back(n * (c[k + 1] - c[k]));
  return d;
}

Vec3 evaluate_curve(const std::vector<Vec3>& c, const Scalar& t) {
  return blossom(c, std::vector<Scalar>(c.size() - 1, t));
}

std::array<double, 3> evaluate_d(const std::vector<Vec3>& c, double t) {
  std::vector<std::array<double, 3>> p;
  for (const Vec3& x : c) p.push_back({x.x.get_d(), x.y.get_d(), x.z.get_d()});
  for (std::size_t level = 1; level < p.size(); ++level)
    for (std::size_t i = 0; i + level < p.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) p[i][k] = (1 - t) * p[i][k] + t * p[i + 1][k];
  return p.front();
}

// A normal of the plane holding every point of c1 and c2, if there is one (and the points do
// not all lie on a line).
std::optional<Vec3> common_plane(const std::vector<Vec3>& c1, const std::vector<Vec3>& c2) {
  std::vector<Vec3> all = c1;
  all.insert(all.end(), c2.begin(), c2.end());
  Vec3 normal;
  for (std::size_t i = 1; i < all.size() && normal == Vec3{}; ++i)
    for (std::size_t j = i + 1; j < all.size() && normal == Vec3{}; ++j)
      normal = cross(all[i] - all[0], all[j] - all[0]);
  if (normal == Vec3{}) return std::nullopt;
  for (const Vec3& p : all)
    if (dot(normal, p - all[0]) != 0) return std::nullopt;
  return normal;
}

// The two coordinates kept by projecting along the normal's largest component: injective on
// the plane.
std::array<int, 2> kept_axes(const Vec3& n) {
  const Scalar ax = abs(n.x), ay = abs(n.y), az = abs(n.z);
  if (ax >= ay && ax >= az) return {1, 2};
  if (ay >= az) return {0, 2};
  return {0, 1};
}

const Scalar& coordinate(const Vec3& p, int k) {
  return k == 0 ? p.x : (k == 1 ? p.y : p.z);
}

Interval hull(const std::vector<Vec3>& c, int k) {
  Interval out{coordinate(c.front(), k), coordinate(c.front(), k)};
  for (const Vec3& p : c) {
    if (coordinate(p, k) < out.lo) out.lo = coordinate(p, k);
    if (coordinate(p, k) > out.hi) out.hi = coordinate(p, k);
  }
  return out;
}

Interval times(const Scalar& c, const Interval& i) {
  return c >= 0 ? Interval{c * i.lo, c * i.hi} : Interval{c * i.hi, c * i.lo};
}

}  // namespace

std::vector<Vec3> sub_curve(const std::vector<Vec3>& c, const Scalar& lo, const Scalar& hi) {
  const std::size_t n = c.size() - 1;
  std::vector<Vec3> out;
  for (std::size_t k = 0; k <= n; ++k) {
    std::vector<Scalar> t(n - k, lo);
    t.insert(t.end(), k, hi);
    out.push_back(blossom(c, t));
  }
  return out;
}

std::optional<EdgeCrossing> prove_edge_crossing(const std::vector<Vec3>& c1,
                                                const std::vector<Vec3>& c2, double start1,
                                                double start2) {
  const auto normal = common_plane(c1, c2);
  if (!normal) return std::nullopt;
  const auto [k0, k1] = kept_axes(*normal);
  const std::vector<Vec3> d1 = derivative(c1), d2 = derivative(c2);
  // Newton in doubles, in the kept coordinates.
  double w[2] = {start1, start2};
  for (int it = 0; it < 40; ++it) {
    const auto p = evaluate_d(c1, w[0]), q = evaluate_d(c2, w[1]);
    const auto dp = evaluate_d(d1, w[0]), dq = evaluate_d(d2, w[1]);
    const double g0 = p[k0] - q[k0], g1 = p[k1] - q[k1];
    const double a = dp[k0], b = -dq[k0], c = dp[k1], d = -dq[k1], det = a * d - b * c;
    if (!std::isfinite(det) || det == 0) return std::nullopt;
    w[0] -= (d * g0 - b * g1) / det;
    w[1] -= (a * g1 - c * g0) / det;
    if (!(std::abs(w[0] - 0.5) < 1 && std::abs(w[1] - 0.5) < 1)) return std::nullopt;
  }
  // The exact test on X = w~ + [-r, r]^2, strictly inside (0, 1)^2.
  const Scalar r = Scalar(1) / (1 << 24);
  const Scalar w1(w[0]), w2(w[1]);
  if (!(w1 - r > 0 && w1 + r < 1 && w2 - r > 0 && w2 + r < 1)) return std::nullopt;
  const Vec3 g = evaluate_curve(c1, w1) - evaluate_curve(c2, w2);
  const std::vector<Vec3> e1 = sub_curve(d1, w1 - r, w1 + r), e2 = sub_curve(d2, w2 - r, w2 + r);
  const int axes[2] = {k0, k1};
  std::array<std::array<Interval, 2>, 2> jx;  // jx[row][col]: (c1', -c2') per kept coordinate
  for (std::size_t i = 0; i < 2; ++i) {
    jx[i][0] = hull(e1, axes[i]);
    const Interval h = hull(e2, axes[i]);
    jx[i][1] = Interval{-h.hi, -h.lo};
  }
  // C: the inverse of the midpoint Jacobian, in doubles, then exact.
  const auto mid = [&](std::size_t i, std::size_t j) {
    return Scalar((jx[i][j].lo + jx[i][j].hi) / 2).get_d();
  };
  const double det = mid(0, 0) * mid(1, 1) - mid(0, 1) * mid(1, 0);
  if (!std::isfinite(det) || det == 0) return std::nullopt;
  const Scalar cinv[2][2] = {{Scalar(mid(1, 1) / det), Scalar(-mid(0, 1) / det)},
                             {Scalar(-mid(1, 0) / det), Scalar(mid(0, 0) / det)}};
  const Scalar gv[2] = {coordinate(g, k0), coordinate(g, k1)};
  for (std::size_t i = 0; i < 2; ++i) {
    const Scalar cg = cinv[i][0] * gv[0] + cinv[i][1] * gv[1];
    Scalar spread = 0;  // r * sum_j |I - C J_X|_ij
    for (std::size_t j = 0; j < 2; ++j) {
      Interval m{Scalar(i == j ? 1 : 0), Scalar(i == j ? 1 : 0)};
      for (std::size_t k = 0; k < 2; ++k) {
        const Interval cj = times(cinv[i][k], jx[k][j]);
        m = Interval{m.lo - cj.hi, m.hi - cj.lo};
      }
      spread += r * std::max(abs(m.lo), abs(m.hi));
    }
    if (!(abs(cg) + spread < r)) return std::nullopt;  // K(X) not inside X
  }
  return EdgeCrossing{evaluate_curve(c1, w1), w1, w2, r};
}

}  // namespace bzg
