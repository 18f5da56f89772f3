// SPDX-License-Identifier: AGPL-3.0-or-later
// BoundedDouble: a double with a running forward-error bound, for the certifier's
// floating-point filter. Written down and tested (proofs_notes/appendix_a_regularity.md):
//
// Every value carries (value, magnitude, depth). For a quantity q that is a sum of products of
// exact inputs, `magnitude` is the same computation on absolute values (so it bounds sum |terms|)
// and `depth` bounds the number of roundings on any path from an input to q. The standard
// result (Higham, Accuracy and Stability, Lemma 3.1 and 3.3) gives
//     |value - q| <= gamma(depth) * |terms|,  gamma(d) = d u / (1 - d u),  u = 2^-53,
// as long as nothing overflows or underflows. The filter keeps inputs in a range where neither
// can happen and decides a sign only when |value| > 1.25 * depth * u * magnitude (sign_if_certain).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace bzg::certify {

struct BoundedDouble {
  double value = 0;
  double magnitude = 0;
  int depth = 0;

  BoundedDouble() = default;
  // An exactly representable input (a small integer): no rounding yet.
  BoundedDouble(long exact)  // NOLINT: implicit, like the integers it stands for
      : value(static_cast<double>(exact)), magnitude(std::fabs(static_cast<double>(exact))) {}
  // A rounded input: GMP's get_d truncates, an error below 1 ulp, i.e. two
  // roundings' worth.
  static BoundedDouble rounded(double v) { return BoundedDouble(v, std::fabs(v), 2); }
  // An input that is exactly this double (a node coordinate read as a double).
  static BoundedDouble exact(double v) { return BoundedDouble(v, std::fabs(v), 0); }
  // An input known only to lie in [-bound, bound], 0 <= bound <= 2^-59 (below the filter's
  // range, filter_input): value 0 and magnitude M = max(2^53 bound, 2^-60), so that
  // |q - 0| <= bound <= u M <= gamma(depth) M for depth >= 1, with M in the range and the
  // value 0, where nothing can underflow (proofs_notes/appendix_a_regularity.md).
  static BoundedDouble near_zero(double bound, int depth) {
    return BoundedDouble(0, std::max(std::ldexp(bound, 53), 0x1p-60), std::max(depth, 1));
  }

  BoundedDouble& operator+=(const BoundedDouble& o) {
    value += o.value;
    magnitude += o.magnitude;
    depth = std::max(depth, o.depth) + 1;
    return *this;
  }
  BoundedDouble& operator-=(const BoundedDouble& o) {
    value -= o.value;
    magnitude += o.magnitude;
    depth = std::max(depth, o.depth) + 1;
    return *this;
  }
  BoundedDouble& operator*=(const BoundedDouble& o) {
    value *= o.value;
    magnitude *= o.magnitude;
    depth = depth + o.depth + 1;
    return *this;
  }
  void add_product(const BoundedDouble& a, const BoundedDouble& b) {
    BoundedDouble p = a;
    p *= b;
    *this += p;
  }
  // *this -= a * b: the same operations as the expression, so the same doubles.
  void sub_product(const BoundedDouble& a, const BoundedDouble& b) {
    BoundedDouble p = a;
    p *= b;
    *this -= p;
  }
  friend BoundedDouble operator*(BoundedDouble a, const BoundedDouble& b) { return a *= b; }
  friend BoundedDouble operator-(BoundedDouble a, const BoundedDouble& b) { return a -= b; }
  friend BoundedDouble operator+(BoundedDouble a, const BoundedDouble& b) { return a += b; }

  // +1 or -1 when the exact quantity certainly has that sign; nothing when the bound cannot
  // tell (including an exact zero). The 1.25 covers gamma(d) / (1 - gamma(d)) <= 1.0205 d u for
  // d u <= 1/100 and the roundings of the threshold itself.
  std::optional<int> sign_if_certain() const {
    const auto t = threshold();
    if (!t) return std::nullopt;
    if (value > *t) return 1;
    if (value < -*t) return -1;
    return std::nullopt;
  }

  // An interval [lo, hi] that contains the exact quantity: value -+ the threshold above (which
  // bounds |value - q| by the same argument), each end moved one more ulp outward for the
  // rounding of the subtraction or addition. (-inf, inf) when the bound does not apply.
  std::array<double, 2> enclosure() const {
    const auto t = threshold();
    if (!t) return {-INFINITY, INFINITY};
    return {std::nextafter(value - *t, -INFINITY), std::nextafter(value + *t, INFINITY)};
  }

 private:
  BoundedDouble(double v, double m, int d) : value(v), magnitude(m), depth(d) {}
  // 1.25 depth u magnitude >= gamma(depth) magnitude >= |value - q|, where it applies.
  std::optional<double> threshold() const {
    constexpr double u = 0x1p-53;
    if (!std::isfinite(value) || !std::isfinite(magnitude) || depth * u > 0.01) return std::nullopt;
    return 1.25 * depth * u * magnitude;
  }
};

// Filter inputs stay where neither overflow nor underflow can occur in the Jacobian
// computation (degree <= 7, so at most 10^6 terms of triple products with weights < 2^60):
// every coordinate 0 or of magnitude in [2^-60, 2^60].
inline bool in_filter_range(double x) {
  const double a = std::fabs(x);
  return a == 0 || (a >= 0x1p-60 && a <= 0x1p60);
}

// Below the filter's range but not zero: such a value enters as BoundedDouble::near_zero.
inline bool below_filter_range(double x) {
  const double a = std::fabs(x);
  return a != 0 && a < 0x1p-60;
}

// A double that is exactly the input (a node coordinate): itself in the filter's range, as
// near_zero(|x|) below it (Gmsh writes points on a symmetry plane as 1e-32 and the like, and
// each such node kept every facet and element at it off the filters); nothing above it.
inline std::optional<BoundedDouble> exact_input(double x) {
  if (in_filter_range(x)) return BoundedDouble::exact(x);
  if (below_filter_range(x)) return BoundedDouble::near_zero(std::fabs(x), 1);
  return std::nullopt;
}

// A double x within one ulp of the input q (a difference of two doubles rounded once, or a
// truncated rational): rounded(x) in the filter's range; below it near_zero(2|x|), since
// |q| < |x| + ulp(x) <= 2|x| there; nothing above it.
inline std::optional<BoundedDouble> rounded_input(double x) {
  if (in_filter_range(x)) return BoundedDouble::rounded(x);
  if (below_filter_range(x)) return BoundedDouble::near_zero(2 * std::fabs(x), 2);
  return std::nullopt;
}

// A filter input from an exact rational (a .bzg coordinate): its double, truncated towards
// zero (get_d, below 1 ulp), through rounded_input. A nonzero value whose double is 0 is below
// the smallest subnormal, 2^-1074: near_zero of that.
template <class Rational>
std::optional<BoundedDouble> bounded_input(const Rational& q) {
  const double x = q.get_d();
  if (x == 0) return sgn(q) == 0 ? BoundedDouble(0) : BoundedDouble::near_zero(0x1p-1074, 2);
  return rounded_input(x);
}

}  // namespace bzg::certify
