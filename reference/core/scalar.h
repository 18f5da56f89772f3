// SPDX-License-Identifier: AGPL-3.0-or-later
// The exact number type of reference/: GMP rationals (DEVELOPERS.md, "Exact").
#pragma once

#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace bzg {

// Every coordinate, parameter and coefficient in reference/ is an exact rational.
using Scalar = mpq_class;

// num / den in canonical form. Use this, never Scalar(num, den): GMP does not canonicalize
// that constructor, and arithmetic and == on non-canonical rationals are wrong.
inline Scalar rational(long num, long den) {
  Scalar q{mpz_class(num), mpz_class(den)};
  q.canonicalize();
  return q;
}

// q rounded to the nearest double (ties to even), for output: mpq_class::get_d truncates
// towards zero. Precondition: |q| within the double range.
inline double nearest_double(const Scalar& q) {
  const double t = q.get_d();  // truncated: q lies between t and the next double away from 0
  if (Scalar(t) == q) return t;
  const double away = std::nextafter(t, q > 0 ? HUGE_VAL : -HUGE_VAL);
  const Scalar dt = abs(q - Scalar(t)), da = abs(Scalar(away) - q);
  if (dt != da) return dt < da ? t : away;
  std::int64_t bits = 0;  // a tie: the one with an even last bit of the significand
  std::memcpy(&bits, &t, sizeof bits);
  return bits % 2 == 0 ? t : away;
}

}  // namespace bzg
