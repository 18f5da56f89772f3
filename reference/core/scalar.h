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

// A dyadic lower bound on sqrt(q), within a factor 1 - 2^-20 of it, for q > 0: floor of
// sqrt(floor(q 4^m)) over 2^m with m chosen so that the integer root has about 21 bits. Used
// where an angle must be carried over exactly without trigonometry (Sec. 4.7): a bound from
// below keeps every inequality it feeds on the safe side.
inline Scalar sqrt_lower(const Scalar& q) {
  const long e = static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));  // log2 q, within 1
  const long m = (42 - e) / 2;
  mpz_class num = q.get_num(), den = q.get_den();
  if (m >= 0) {
    num <<= static_cast<mp_bitcnt_t>(2 * m);
  } else {
    den <<= static_cast<mp_bitcnt_t>(-2 * m);
  }
  const mpz_class root = sqrt(mpz_class(num / den));
  Scalar r{root};
  if (m >= 0) {
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(m));
  } else {
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-m));
  }
  return r;
}

}  // namespace bzg
