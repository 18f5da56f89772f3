// SPDX-License-Identifier: AGPL-3.0-or-later
// Integer: an arbitrary-precision integer over GMP's mpz_t, with value semantics. The exact
// path of the certifier works in integers only: coordinates are scaled to a common
// denominator, and every later step multiplies by positive integers, which keeps signs.
//
// GMP rather than FLINT's fmpz: the scaled coordinates of a double-precision mesh already have
// 50 to 110 bits, past fmpz's inline small values, so fmpz's speed-up is its cache of mpz
// structs; and loading libflint (with libntl and libmpfr, which Debian builds with BIND_NOW)
// cost every bzg-certify process about 2.5 ms of its 6 ms start (README, benchmark). Since
// GMP 6.2 a default-constructed mpz allocates nothing, so a zero or a moved-from Integer costs
// no allocation.
#pragma once

#include <gmpxx.h>

#include <string>

namespace bzg::certify {

class Integer {
 public:
  Integer() { mpz_init(v_); }
  Integer(long x) { mpz_init_set_si(v_, x); }  // NOLINT: implicit from small integers
  explicit Integer(const mpz_class& x) { mpz_init_set(v_, x.get_mpz_t()); }
  Integer(const Integer& o) { mpz_init_set(v_, o.v_); }
  Integer(Integer&& o) noexcept {
    mpz_init(v_);
    mpz_swap(v_, o.v_);
  }
  Integer& operator=(const Integer& o) {
    mpz_set(v_, o.v_);
    return *this;
  }
  Integer& operator=(Integer&& o) noexcept {
    mpz_swap(v_, o.v_);
    return *this;
  }
  ~Integer() { mpz_clear(v_); }

  Integer& operator+=(const Integer& o) {
    mpz_add(v_, v_, o.v_);
    return *this;
  }
  Integer& operator-=(const Integer& o) {
    mpz_sub(v_, v_, o.v_);
    return *this;
  }
  Integer& operator*=(const Integer& o) {
    mpz_mul(v_, v_, o.v_);
    return *this;
  }
  Integer& operator*=(long x) {
    mpz_mul_si(v_, v_, x);
    return *this;
  }
  // this += a * b and this -= a * b, without a temporary (each would be an allocation).
  void add_product(const Integer& a, const Integer& b) { mpz_addmul(v_, a.v_, b.v_); }
  void sub_product(const Integer& a, const Integer& b) { mpz_submul(v_, a.v_, b.v_); }

  friend Integer operator+(Integer a, const Integer& b) { return a += b; }
  friend Integer operator-(Integer a, const Integer& b) { return a -= b; }
  friend Integer operator*(Integer a, const Integer& b) { return a *= b; }
  friend bool operator==(const Integer& a, const Integer& b) { return mpz_cmp(a.v_, b.v_) == 0; }

  int sign() const { return mpz_sgn(v_); }
  // d and e with |d| in [0.5, 1) and the value d 2^e truncated to a double's precision (0 and
  // e = 0 for zero): mpz_get_d_2exp, which cannot overflow however many bits the value has.
  double mantissa(long& exponent) const { return mpz_get_d_2exp(&exponent, v_); }
  mpz_class to_mpz() const { return mpz_class(v_); }
  std::string str() const { return to_mpz().get_str(); }

 private:
  mpz_t v_;
};

}  // namespace bzg::certify
