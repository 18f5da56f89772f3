// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <cmath>

#include "generators/core_generators.h"
#include "reference/core/vec3.h"

using namespace bzg;

TEST_CASE("cross, dot and det follow the right-hand rule exactly") {
  const Vec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  CHECK(cross(ex, ey) == ez);
  CHECK(cross(ey, ex) == -ez);
  CHECK(dot(Vec3(rational(1, 3), 2, 0), Vec3(3, rational(1, 2), 7)) == 2);
  CHECK(det(ex, ey, ez) == 1);
  CHECK(det(ey, ex, ez) == -1);
  CHECK(det(ex, ey, ex + ey) == 0);
}

TEST_CASE("det is alternating and cross is orthogonal to its factors") {
  CHECK(rc::check("det(a,b,c) = -det(b,a,c) = det(b,c,a); a.(a x b) = 0", [] {
    const Vec3 a = *gen::small_vec3(), b = *gen::small_vec3(), c = *gen::small_vec3();
    RC_ASSERT(det(a, b, c) == -det(b, a, c));
    RC_ASSERT(det(a, b, c) == det(b, c, a));
    RC_ASSERT(dot(a, cross(a, b)) == 0);
    RC_ASSERT(dot(b, cross(a, b)) == 0);
  }));
}

TEST_CASE("nearest_double rounds to the nearest double, ties to even (get_d truncates)") {
  // The expected values come from the compiler (decimal literals round to nearest) and from
  // IEEE division (correctly rounded), not from nearest_double.
  CHECK(nearest_double(rational(1, 10)) == 0.1);
  CHECK(nearest_double(rational(-1, 10)) == -0.1);
  CHECK(nearest_double(rational(1, 3)) == 1.0 / 3.0);
  CHECK(nearest_double(rational(2, 3)) == 2.0 / 3.0);
  CHECK(nearest_double(Scalar(5)) == 5.0);
  // 1 + 2^-53 lies halfway between 1 and 1 + 2^-52: the even one is 1. 1 + 3 2^-53 lies halfway
  // between 1 + 2^-52 and 1 + 2^-51: the even one is 1 + 2^-51.
  const Scalar ulp_half = Scalar(1) / Scalar(mpz_class(1) << 53);
  CHECK(nearest_double(1 + ulp_half) == 1.0);
  CHECK(nearest_double(1 + 3 * ulp_half) == 1.0 + std::ldexp(1.0, -51));
  CHECK(nearest_double(-(1 + 3 * ulp_half)) == -(1.0 + std::ldexp(1.0, -51)));
  // Just above and below a tie: the sticky remainder decides.
  const Scalar tiny = Scalar(1) / Scalar(mpz_class(1) << 200);
  CHECK(nearest_double(1 + ulp_half + tiny) == 1.0 + std::ldexp(1.0, -52));
  CHECK(nearest_double(1 + ulp_half - tiny) == 1.0);
  // Rounding up to the next power of two: 2 - 2^-54 is nearer 2 than 2 - 2^-52.
  CHECK(nearest_double(2 - ulp_half / 2) == 2.0);
  // Outside [2^-1000, 2^1000] the reference path decides: the smallest subnormal, 2^-1074.
  CHECK(nearest_double(Scalar(1) / Scalar(mpz_class(1) << 1074)) == std::ldexp(1.0, -1074));
  CHECK(nearest_double(Scalar(mpz_class(1) << 1020) * 3) == std::ldexp(3.0, 1020));
  // A fraction not in lowest terms: 6 / 60.
  CHECK(nearest_double(mpz_class(6).get_mpz_t(), mpz_class(60).get_mpz_t()) == 0.1);
}

TEST_CASE("property: nearest_double agrees with the slow reference (two exact differences)") {
  // Rationals of every size, with near-ties: a double plus a tiny signed offset.
  CHECK(rc::check("nearest_double(q) == nearest_double_reference(q)", [] {
    const auto num = *rc::gen::arbitrary<long>();
    const auto den_bits = *rc::gen::inRange(0, 400);
    const auto den_extra = *rc::gen::inRange<long>(1, 1000000);
    const bool near_tie = *rc::gen::arbitrary<bool>();
    Scalar q{mpz_class(num), (mpz_class(1) << static_cast<mp_bitcnt_t>(den_bits)) * den_extra};
    q.canonicalize();
    if (near_tie) {
      const double d = nearest_double_reference(q);
      const double next = std::nextafter(d, HUGE_VAL);
      const auto offset = *rc::gen::inRange(-3, 4);
      q = (Scalar(d) + Scalar(next)) / 2 + Scalar(offset) / Scalar(mpz_class(1) << 300);
    }
    RC_CLASSIFY(near_tie, "near a tie");
    RC_ASSERT(nearest_double(q) == nearest_double_reference(q));
    // Not in lowest terms: the same value, the same double.
    const mpz_class k = *rc::gen::inRange<long>(2, 1000);
    RC_ASSERT(nearest_double(mpz_class(q.get_num() * k).get_mpz_t(), mpz_class(q.get_den() * k).get_mpz_t()) ==
              nearest_double_reference(q));
  }));
}
