// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/support_witness.h"

#include "reference/core/dot_filter.h"

#include <array>
#include <cmath>

namespace bzg {

namespace {

using D3 = std::array<double, 3>;

double dot_d(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// v rounded and scaled to |v|_1 = 1 (only a direction matters), minus its part along n.
D3 rounded_direction(const Vec3& v, const D3& n, double nn) {
  D3 d{v.x.get_d(), v.y.get_d(), v.z.get_d()};
  if (nn > 0) {
    const double t = dot_d(d, n) / nn;
    for (int i = 0; i < 3; ++i) d[i] -= t * n[i];
  }
  const double l1 = std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]);
  if (l1 > 0 && std::isfinite(l1))
    for (double& c : d) c /= l1;
  return d;
}

// The perceptron in doubles; a candidate direction, not a decision.
D3 candidate(const std::vector<D3>& ds) {
  constexpr int kRounds = 64;
  D3 m{0, 0, 0};
  for (const D3& d : ds)
    for (int i = 0; i < 3; ++i) m[i] += d[i];
  for (int round = 0; round < kRounds; ++round) {
    bool changed = false;
    for (const D3& d : ds) {
      if (dot_d(m, d) > 0) continue;
      for (int i = 0; i < 3; ++i) m[i] += d[i];
      changed = true;
    }
    if (!changed) break;
  }
  return m;
}

}  // namespace

std::optional<Vec3> quick_support_witness(const std::vector<Vec3>& vs, const Vec3& plane_normal) {
  const D3 n{plane_normal.x.get_d(), plane_normal.y.get_d(), plane_normal.z.get_d()};
  const double nn = dot_d(n, n);
  std::vector<D3> ds;
  for (const Vec3& v : vs) ds.push_back(rounded_direction(v, n, std::isfinite(nn) ? nn : 0));
  const D3 c = candidate(ds);
  for (double x : c)
    if (!std::isfinite(x)) return std::nullopt;
  Vec3 m{Scalar(c[0]), Scalar(c[1]), Scalar(c[2])};  // exact values of the doubles
  if (!(plane_normal == Vec3{})) m -= (dot(m, plane_normal) / dot(plane_normal, plane_normal)) * plane_normal;
  const auto md = filter_doubles(m);
  for (const Vec3& v : vs)
    if (!dot_positive(m, md, v)) return std::nullopt;
  return m;
}

}  // namespace bzg
