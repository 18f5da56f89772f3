// SPDX-License-Identifier: AGPL-3.0-or-later
// Integer: an arbitrary-precision integer over FLINT's fmpz, with value semantics. The exact
// path of the certifier works in integers only: coordinates are scaled to a common
// denominator, and every later step multiplies by positive integers, which keeps signs.
#pragma once

#include <flint/fmpz.h>
#include <gmpxx.h>

#include <string>

namespace bzg::certify {

class Integer {
 public:
  Integer() { fmpz_init(v_); }
  Integer(long x) { fmpz_init_set_si(v_, x); }  // NOLINT: implicit from small integers
  explicit Integer(const mpz_class& x) {
    fmpz_init(v_);
    fmpz_set_mpz(v_, x.get_mpz_t());
  }
  Integer(const Integer& o) { fmpz_init_set(v_, o.v_); }
  Integer(Integer&& o) noexcept {
    fmpz_init(v_);
    fmpz_swap(v_, o.v_);
  }
  Integer& operator=(const Integer& o) {
    fmpz_set(v_, o.v_);
    return *this;
  }
  Integer& operator=(Integer&& o) noexcept {
    fmpz_swap(v_, o.v_);
    return *this;
  }
  ~Integer() { fmpz_clear(v_); }

  Integer& operator+=(const Integer& o) {
    fmpz_add(v_, v_, o.v_);
    return *this;
  }
  Integer& operator-=(const Integer& o) {
    fmpz_sub(v_, v_, o.v_);
    return *this;
  }
  Integer& operator*=(const Integer& o) {
    fmpz_mul(v_, v_, o.v_);
    return *this;
  }
  // this += a * b, without a temporary.
  void add_product(const Integer& a, const Integer& b) { fmpz_addmul(v_, a.v_, b.v_); }

  friend Integer operator+(Integer a, const Integer& b) { return a += b; }
  friend Integer operator-(Integer a, const Integer& b) { return a -= b; }
  friend Integer operator*(Integer a, const Integer& b) { return a *= b; }
  friend bool operator==(const Integer& a, const Integer& b) { return fmpz_equal(a.v_, b.v_); }

  int sign() const { return fmpz_sgn(v_); }
  mpz_class to_mpz() const {
    mpz_class out;
    fmpz_get_mpz(out.get_mpz_t(), v_);
    return out;
  }
  std::string str() const { return to_mpz().get_str(); }
  const fmpz* raw() const { return v_; }

 private:
  fmpz_t v_;
};

}  // namespace bzg::certify
