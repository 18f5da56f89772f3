// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "certify/bernstein/bounded_double.h"
#include "certify/bernstein/evaluate.h"
#include "certify/bernstein/integer.h"
#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/subdivision.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;

namespace {

// The generators' coordinates have denominators dividing 960 (8 n and 16, n <= 5).
const long kScale = 960;

// Integer coordinates: the element scaled by `scale`.
Coords<Integer> integer_coords(const ElementNet& e, const mpz_class& scale) {
  Coords<Integer> out;
  for (const RawPoint& p : e.points)
    for (std::size_t c = 0; c < 3; ++c) {
      const mpq_class x = p[c] * scale;
      REQUIRE(x.get_den() == 1);
      out[c].push_back(Integer(x.get_num()));
    }
  return out;
}

// Sum of E_gamma B_gamma(b): the polynomial the coefficients stand for, at b.
mpq_class bernstein_value(const TetPoly<Integer>& e, const Barycentric& b) {
  mpq_class sum = 0;
  for_each_index4(e.degree, [&](const Index4& a) {
    mpq_class term = multinomial4(a);
    for (std::size_t p = 0; p < 4; ++p)
      for (int r = 0; r < a[p]; ++r) term *= b[p];
    sum += term * mpq_class(e.at(a).to_mpz());
  });
  return sum;
}

Barycentric point(const mpq_class& u, const mpq_class& v, const mpq_class& w) {
  return {u, v, w, 1 - u - v - w};
}

}  // namespace

TEST_CASE("a straight tetrahedron has one coefficient, its 6-volume") {
  const ElementNet e = gen::affine_element(
      1, {RawPoint{0, 0, 0}, RawPoint{2, 0, 0}, RawPoint{0, 3, 0}, RawPoint{0, 0, 5}});
  const auto s = jacobian_bernstein(integer_coords(e, 1), 1);
  REQUIRE(s.coeffs.size() == 1);
  CHECK(s.coeffs[0] == Integer(30));
}

TEST_CASE("the product rule equals the Appendix A sum") {
  CHECK(rc::check("E_gamma = ((n-1)!)^3 A_gamma, orders 1-5", [] {
    const ElementNet e = *gen::perturbed_element(1, 5);
    const Coords<Integer> p = integer_coords(e, kScale);
    const auto fast = jacobian_bernstein(p, e.degree);
    const auto slow = jacobian_appendix_a(p, e.degree);
    const Integer c = Integer(factorial(e.degree - 1)) * Integer(factorial(e.degree - 1)) *
                      Integer(factorial(e.degree - 1));
    RC_ASSERT(fast.coeffs.size() == slow.coeffs.size());
    for (std::size_t i = 0; i < fast.coeffs.size(); ++i) RC_ASSERT(fast.coeffs[i] == c * slow.coeffs[i]);
  }));
}

TEST_CASE("the coefficients are det J in the Bernstein basis, up to N!/n^3 and the scale") {
  CHECK(rc::check("sum E_gamma B_gamma(b) = det J(b) * N! / n^3 * 960^3", [] {
    const ElementNet e = *gen::perturbed_element(1, 4);
    const auto coeffs = jacobian_bernstein(integer_coords(e, kScale), e.degree);
    const int n = e.degree;
    const int d = *rc::gen::inRange(1, 9);
    const int i = *rc::gen::inRange(0, d + 1);
    const int j = *rc::gen::inRange(0, d - i + 1);
    const int k = *rc::gen::inRange(0, d - i - j + 1);
    const Barycentric b = point(gen::rational(i, d), gen::rational(j, d), gen::rational(k, d));
    const mpq_class expected = jacobian_determinant_at(e.points, n, b) *
                               factorial(3 * (n - 1)) / (n * n * n) * kScale * kScale * kScale;
    RC_ASSERT(bernstein_value(coeffs, b) == expected);
  }));
}

TEST_CASE("bisection reproduces the polynomial on both halves") {
  CHECK(rc::check("half(b') * 2^-N = original at the mapped point", [] {
    const ElementNet e = *gen::perturbed_element(2, 4);
    const auto coeffs = jacobian_bernstein(integer_coords(e, kScale), e.degree);
    const int p = *rc::gen::inRange(0, 4);
    const int q = (p + *rc::gen::inRange(1, 4)) % 4;
    const auto halves = bisect(coeffs, p, q);
    const auto domains = bisect(reference_domain(), p, q);
    const Barycentric local = point(gen::rational(1, 3), gen::rational(1, 5), gen::rational(1, 7));
    mpz_class two_n;
    mpz_ui_pow_ui(two_n.get_mpz_t(), 2, static_cast<unsigned long>(coeffs.degree));
    for (const auto& [c, dom] : {std::pair{halves.first, domains.first},
                                 std::pair{halves.second, domains.second}}) {
      Barycentric global{0, 0, 0, 0};  // the local point mapped into the reference tetrahedron
      for (std::size_t corner = 0; corner < 4; ++corner)
        for (std::size_t x = 0; x < 4; ++x) global[x] += local[corner] * dom[corner][x];
      RC_ASSERT(bernstein_value(c, local) == bernstein_value(coeffs, global) * two_n);
    }
  }));
}

TEST_CASE("the filter's bounded doubles bracket the exact coefficients") {
  CHECK(rc::check("|S_double - S_exact| <= 1.25 d u magnitude", [] {
    const ElementNet e = *gen::perturbed_element(1, 5);
    Coords<BoundedDouble> pd;
    for (const RawPoint& q : e.points)
      for (std::size_t c = 0; c < 3; ++c) pd[c].push_back(BoundedDouble::rounded(q[c].get_d()));
    const auto approx = jacobian_scaled(pd, e.degree);
    const auto exact = jacobian_scaled(integer_coords(e, kScale), e.degree);
    for (std::size_t i = 0; i < exact.coeffs.size(); ++i) {
      const mpq_class truth = mpq_class(exact.coeffs[i].to_mpz()) / (kScale * kScale * kScale);
      const BoundedDouble& a = approx.coeffs[i];
      const mpq_class err = abs(mpq_class(a.value) - truth);
      RC_ASSERT(err <= mpq_class(1.25 * a.depth * 0x1p-53 * a.magnitude));
      if (const auto s = a.sign_if_certain()) RC_ASSERT(*s == sgn(truth));
    }
  }));
}
