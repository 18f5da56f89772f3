// SPDX-License-Identifier: AGPL-3.0-or-later
// The dot-product sign filter (reference/core/dot_filter.h) against the exact sign: it never
// claims a wrong sign, it abstains on exact zeros and on vectors whose doubles would break its
// error bound, and it decides the clear cases (counts printed).
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <iostream>

#include "reference/core/dot_filter.h"

using namespace bzg;

namespace {

// A rational with a numerator and denominator of up to ~60 bits and a random power-of-two scale.
rc::Gen<Scalar> wide_rational() {
  return rc::gen::exec([] {
    const mpz_class num(std::to_string(*rc::gen::inRange<long>(-(1L << 40), 1L << 40)) +
                        std::to_string(*rc::gen::inRange(0, 100000)),
                        10);
    mpz_class den(std::to_string(*rc::gen::inRange<long>(1, 1L << 40)), 10);
    Scalar q(num, den);
    q.canonicalize();
    const int scale = *rc::gen::inRange(-40, 41);
    if (scale >= 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(scale));
    else mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-scale));
    return q;
  });
}

rc::Gen<Vec3> wide_vector() {
  return rc::gen::exec([] { return Vec3(*wide_rational(), *wide_rational(), *wide_rational()); });
}

int exact_sign(const Vec3& m, const Vec3& v) { return sgn(dot(m, v)); }

}  // namespace

TEST_CASE("dot filter: a decided sign is the exact sign, on random and nearly orthogonal vectors") {
  std::size_t decided = 0, abstained = 0, near = 0;
  CHECK(rc::check("filtered_dot_sign is 0 or sgn(m . v)", [&] {
    const Vec3 m = *wide_vector();
    Vec3 v = *wide_vector();
    if (*rc::gen::inRange(0, 2) == 0) {
      // Nearly orthogonal: v minus most of its component along m, plus a tiny exact offset.
      const Scalar mm = dot(m, m);
      if (mm != 0) {
        v -= (dot(m, v) / mm) * m;
        v += Scalar(*rc::gen::inRange(-3, 4), mpz_class(1) << 70) * m;
        ++near;
      }
    }
    const auto md = filter_doubles(m), vd = filter_doubles(v);
    if (!md || !vd) {
      ++abstained;
      return;
    }
    const int s = filtered_dot_sign(*md, *vd);
    RC_ASSERT(s == 0 || s == exact_sign(m, v));
    if (exact_sign(m, v) == 0) RC_ASSERT(s == 0);
    (s == 0 ? abstained : decided) += 1;
    RC_ASSERT(dot_positive(m, md, v) == (exact_sign(m, v) > 0));
  }));
  std::cout << "dot filter: " << decided << " decided, " << abstained << " left to exact arithmetic (" << near
            << " nearly orthogonal cases)\n";
  CHECK(decided > 0);
  CHECK(abstained > 0);
}

TEST_CASE("dot filter: values the bound does not cover are refused, not decided") {
  Scalar tiny(mpz_class(1), mpz_class(1) << 1100);  // below the double range: get_d gives 0
  tiny.canonicalize();
  CHECK_FALSE(filter_doubles(Vec3(tiny, Scalar(1), Scalar(1))));
  Scalar subnormal(mpz_class(1), mpz_class(1) << 1030);
  subnormal.canonicalize();
  CHECK_FALSE(filter_doubles(Vec3(subnormal, Scalar(0), Scalar(0))));
  Scalar huge(mpz_class(1) << 1100);
  CHECK_FALSE(filter_doubles(Vec3(huge, Scalar(0), Scalar(0))));
  // Products below the filter's smallest magnitude: not decided, and the exact answer stands.
  Scalar small(mpz_class(1), mpz_class(1) << 500);
  small.canonicalize();
  const Vec3 a(small, Scalar(0), Scalar(0)), b(small, Scalar(0), Scalar(0));
  CHECK(filtered_dot_sign(*filter_doubles(a), *filter_doubles(b)) == 0);
  CHECK(dot_positive(a, filter_doubles(a), b));
  // Clear cases are decided: (1, 2, 3) . (3, -2, 1) = 2 and (1, 0, 0) . (-1, 5, 5) = -1.
  CHECK(filtered_dot_sign({1, 2, 3}, {3, -2, 1}) == 1);
  CHECK(filtered_dot_sign({1, 0, 0}, {-1, 5, 5}) == -1);
  CHECK(filtered_dot_sign({1, 1, 0}, {1, -1, 0}) == 0);  // exactly 0: abstains
}
