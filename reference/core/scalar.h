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

// q rounded to the nearest double (ties to even), the slow reference: mpq_class::get_d
// truncates towards zero, and two exact differences decide between the truncation and its
// neighbour. Kept for the comparison test of nearest_double. Precondition: |q| within the
// double range.
inline double nearest_double_reference(const Scalar& q) {
  const double t = q.get_d();  // truncated: q lies between t and the next double away from 0
  if (Scalar(t) == q) return t;
  const double away = std::nextafter(t, q > 0 ? HUGE_VAL : -HUGE_VAL);
  const Scalar dt = abs(q - Scalar(t)), da = abs(Scalar(away) - q);
  if (dt != da) return dt < da ? t : away;
  std::int64_t bits = 0;  // a tie: the one with an even last bit of the significand
  std::memcpy(&bits, &t, sizeof bits);
  return bits % 2 == 0 ? t : away;
}

// num / den rounded to the nearest double (ties to even), den > 0, the fraction need not be
// in lowest terms (no gcd: output of large nets rounds millions of these). One integer
// division gives |q| 2^s = quo + rem / den with quo of 54 or 55 bits; quo's bits below the
// 53 kept, with rem != 0 as a sticky bit, decide the rounding, as in IEEE division. The
// result kept * 2^(drop - s) is then exact in double for |q| in [2^-1000, 2^1000]; outside
// that range (subnormal or near overflow, where ldexp would round twice) the reference path
// decides. Precondition: |q| within the double range.
inline double nearest_double(mpz_srcptr num, mpz_srcptr den) {
  const int sign = mpz_sgn(num);
  if (sign == 0) return 0.0;
  constexpr long kRange = 1000;
  const long e = static_cast<long>(mpz_sizeinbase(num, 2)) -
                 static_cast<long>(mpz_sizeinbase(den, 2));  // |q| in [2^(e-1), 2^(e+1))
  if (e < -kRange || e > kRange) {
    Scalar q{mpz_class(num), mpz_class(den)};
    q.canonicalize();
    return nearest_double_reference(q);
  }
  const long s = 54 - e;  // |q| 2^s in [2^53, 2^55)
  mpz_class a, b, quo, rem;
  mpz_abs(a.get_mpz_t(), num);
  if (s >= 0) {
    mpz_mul_2exp(a.get_mpz_t(), a.get_mpz_t(), static_cast<mp_bitcnt_t>(s));
    mpz_tdiv_qr(quo.get_mpz_t(), rem.get_mpz_t(), a.get_mpz_t(), den);
  } else {
    mpz_mul_2exp(b.get_mpz_t(), den, static_cast<mp_bitcnt_t>(-s));
    mpz_tdiv_qr(quo.get_mpz_t(), rem.get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  }
  const unsigned drop = static_cast<unsigned>(mpz_sizeinbase(quo.get_mpz_t(), 2)) - 53;  // 1 or 2
  static_assert(sizeof(unsigned long) * 8 >= 64, "quo (55 bits) must fit an unsigned long");
  const unsigned long q = mpz_get_ui(quo.get_mpz_t());
  unsigned long kept = q >> drop;
  const unsigned long dropped = q & ((1UL << drop) - 1), half = 1UL << (drop - 1);
  if (dropped > half || (dropped == half && (mpz_sgn(rem.get_mpz_t()) != 0 || (kept & 1UL) != 0)))
    ++kept;  // at most 2^53, still exact
  const double r = std::ldexp(static_cast<double>(kept), static_cast<int>(drop) - static_cast<int>(s));
  return sign < 0 ? -r : r;
}

// q rounded to the nearest double (ties to even), for output. Precondition: |q| within the
// double range.
inline double nearest_double(const Scalar& q) { return nearest_double(q.get_num_mpz_t(), q.get_den_mpz_t()); }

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
