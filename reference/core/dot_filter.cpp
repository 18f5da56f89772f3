// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/dot_filter.h"

#include <cfloat>
#include <cmath>

namespace bzg {

namespace {

constexpr double kU = 0x1p-53;         // unit roundoff of double
constexpr double kSmallest = 0x1p-900;  // fl(A) below this: not decided (underflow margin)

bool filterable(const Scalar& x, double d) {
  if (!std::isfinite(d)) return false;
  if (d == 0) return sgn(x) == 0;
  return std::abs(d) >= DBL_MIN;
}

}  // namespace

std::optional<std::array<double, 3>> filter_doubles(const Vec3& v) {
  const std::array<double, 3> d{v.x.get_d(), v.y.get_d(), v.z.get_d()};
  if (!filterable(v.x, d[0]) || !filterable(v.y, d[1]) || !filterable(v.z, d[2])) return std::nullopt;
  return d;
}

int filtered_dot_sign(const std::array<double, 3>& m, const std::array<double, 3>& v) {
  const double s = m[0] * v[0] + m[1] * v[1] + m[2] * v[2];
  const double a = std::abs(m[0] * v[0]) + std::abs(m[1] * v[1]) + std::abs(m[2] * v[2]);
  if (!std::isfinite(s) || !std::isfinite(a) || a < kSmallest) return 0;
  const double bound = 8 * kU * a;
  if (s > bound) return 1;
  if (s < -bound) return -1;
  return 0;
}

bool dot_positive(const Vec3& m, const std::optional<std::array<double, 3>>& md, const Vec3& v) {
  if (md)
    if (const auto vd = filter_doubles(v))
      if (const int sign = filtered_dot_sign(*md, *vd); sign != 0) return sign > 0;
  return dot(m, v) > 0;
}

}  // namespace bzg
