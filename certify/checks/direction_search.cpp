// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/direction_search.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bzg::certify::direction {

V3 sub(const V3& a, const V3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 add(const V3& a, const V3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 scale(const V3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 unit(const V3& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 && std::isfinite(l) ? scale(a, 1 / l) : V3{0, 0, 0};
}
bool finite_nonzero(const V3& v) {
  return std::isfinite(dot(v, v)) && dot(v, v) > 0;
}

namespace {

V3 mean_direction(std::span<const V3> vs) {
  V3 s{0, 0, 0};
  for (const V3& v : vs) s = add(s, unit(v));
  return unit(s);
}

}  // namespace

std::optional<V3> positive_direction(std::span<const V3> xs, bool thin_cones) {
  // The unit vectors in place for the filter's sizes (no allocation on its hot path).
  constexpr std::size_t kInPlace = 128;
  std::array<V3, kInPlace> here;
  std::vector<V3> heap(xs.size() > kInPlace ? xs.size() : 0);
  const std::span<V3> us(xs.size() > kInPlace ? heap.data() : here.data(), xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) us[i] = unit(xs[i]);
  const auto worst = [&](const V3& m) {
    double w = INFINITY;
    for (const V3& u : us) w = std::min(w, dot(m, u));
    return w;
  };
  V3 m = mean_direction(xs);
  for (int iteration = 0; iteration < 64; ++iteration) {
    if (worst(m) > 0) return m;
    std::size_t k = 0;
    for (std::size_t i = 0; i < us.size(); ++i)
      if (dot(m, us[i]) < dot(m, us[k])) k = i;
    m = unit(add(m, scale(us[k], 0.5)));
  }
  if (!thin_cones) return std::nullopt;
  V3 sum{0, 0, 0};
  for (std::size_t i = 0; i < us.size(); ++i)
    for (std::size_t j = i + 1; j < us.size(); ++j) {
      const V3 r = unit(cross(us[i], us[j]));
      if (!finite_nonzero(r)) continue;
      for (const V3& ray : {r, scale(r, -1)}) {
        bool ok = true;
        // A rounding slack for picking candidate rays in doubles, not a decision: whatever
        // direction comes out, every caller tests it exactly or with a bounded filter.
        for (const V3& u : us) ok = ok && dot(ray, u) >= -1e-12;
        if (ok) sum = add(sum, ray);
      }
    }
  sum = unit(sum);
  if (finite_nonzero(sum) && worst(sum) > 0) return sum;
  return std::nullopt;
}

}  // namespace bzg::certify::direction
