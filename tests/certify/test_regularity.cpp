// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "certify/bernstein/evaluate.h"
#include "certify/bernstein/integer.h"
#include "certify/bernstein/jacobian.h"
#include "certify/checks/regularity.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;
using gen::rational;

namespace {

using Bernstein1D = std::vector<mpq_class>;  // coefficients of a univariate polynomial

Bernstein1D elevate_to(Bernstein1D b, int n) {
  while (static_cast<int>(b.size()) - 1 < n) {
    const int m = static_cast<int>(b.size());  // new degree
    Bernstein1D next(static_cast<std::size_t>(m + 1));
    for (int i = 0; i <= m; ++i) {
      mpq_class v = 0;
      if (i > 0) v += i * b[static_cast<std::size_t>(i - 1)];
      if (i < m) v += (m - i) * b[static_cast<std::size_t>(i)];
      next[static_cast<std::size_t>(i)] = v / m;
    }
    b = next;
  }
  return b;
}

// H(u, v, w) = (x(u), y(v), z(w)): det J = x'(u) y'(v) z'(w). Each polynomial is given by its
// 1D Bernstein coefficients; p_ijk = (X_i, Y_j, Z_k) after elevating all three to degree n.
ElementNet separable(int n, const Bernstein1D& x, const Bernstein1D& y, const Bernstein1D& z) {
  const auto X = elevate_to(x, n), Y = elevate_to(y, n), Z = elevate_to(z, n);
  ElementNet e{n, {}};
  for_each_index4(n, [&](const Index4& a) {
    e.points.push_back(RawPoint{X[static_cast<std::size_t>(a[0])], Y[static_cast<std::size_t>(a[1])],
                                Z[static_cast<std::size_t>(a[2])]});
  });
  return e;
}

const Bernstein1D kLinear{0, 1};
// x' = (1 - 2u)^2 + e, with x(u) = (1 + e) u - 2u^2 + 4/3 u^3 in the cubic Bernstein basis.
Bernstein1D bump(const mpq_class& e) { return {0, (1 + e) / 3, 2 * e / 3, mpq_class(1, 3) + e}; }

const std::array<RawPoint, 4> kUnit{RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0},
                                    RawPoint{0, 0, 1}};

RegularityOptions exact_only() {
  RegularityOptions o;
  o.use_filter = false;
  return o;
}

bool all_coefficients_positive(const ElementNet& e) {
  Coords<Integer> p;
  mpz_class lcm = 1;
  for (const RawPoint& q : e.points)
    for (const mpq_class& x : q) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  for (const RawPoint& q : e.points)
    for (std::size_t c = 0; c < 3; ++c) p[c].push_back(Integer(mpz_class(q[c] * lcm)));
  for (const Integer& c : jacobian_bernstein(p, e.degree).coeffs)
    if (c.sign() <= 0) return false;
  return true;
}

}  // namespace

TEST_CASE("straight tetrahedra of orders 1-5: positive, inverted, flat") {
  for (int n = 1; n <= 5; ++n) {
    CAPTURE(n);
    CHECK(certify_regularity(gen::affine_element(n, kUnit)).verdict == Verdict::Regular);
    const auto inverted = certify_regularity(
        gen::affine_element(n, {kUnit[0], kUnit[2], kUnit[1], kUnit[3]}), exact_only());
    REQUIRE(inverted.verdict == Verdict::Irregular);
    CHECK(inverted.witness->det_j == -1);
    const auto flat = certify_regularity(
        gen::affine_element(n, {kUnit[0], kUnit[1], kUnit[2], RawPoint{1, 1, 0}}));
    REQUIRE(flat.verdict == Verdict::Irregular);
    CHECK(flat.witness->det_j == 0);
  }
}

TEST_CASE("curved valid elements that certify only after subdivision, orders 3-5") {
  for (int n = 3; n <= 5; ++n) {
    CAPTURE(n);
    const ElementNet e = separable(n, bump(rational(1, 20)), kLinear, kLinear);
    CHECK_FALSE(all_coefficients_positive(e));
    const auto r = certify_regularity(e, exact_only());
    CHECK(r.verdict == Verdict::Regular);
    CHECK(r.subdomains > 1);
    CHECK(certify_regularity(e).verdict == Verdict::Regular);
  }
}

TEST_CASE("corners positive, det J negative inside: irregular with an interior witness") {
  for (int n = 3; n <= 5; ++n) {
    CAPTURE(n);
    const ElementNet e = separable(n, bump(rational(-1, 10)), kLinear, kLinear);
    for (const auto& corner : reference_domain())
      CHECK(jacobian_determinant_at(e.points, n, corner) > 0);
    const auto r = certify_regularity(e);
    REQUIRE(r.verdict == Verdict::Irregular);
    CHECK(r.witness->det_j < 0);
    const mpq_class u = r.witness->point[0];
    CHECK(r.witness->det_j == (1 - 2 * u) * (1 - 2 * u) - rational(1, 10));
  }
}

TEST_CASE("det J = 0 at a corner: irregular, witness value 0") {
  // x = u^2/2 + u^3, x' = u + 3u^2 vanishes on the facet u = 0, corners included.
  const Bernstein1D x{0, 0, rational(1, 6), rational(3, 2)};
  for (int n = 3; n <= 5; ++n) {
    const auto r = certify_regularity(separable(n, x, kLinear, kLinear));
    REQUIRE(r.verdict == Verdict::Irregular);
    CHECK(r.witness->det_j == 0);
    CHECK(r.witness->point[0] == 0);
  }
}

TEST_CASE("det J = 0 inside only, touching zero: never regular") {
  // x' = (1 - 2u)^2: zero on the plane u = 1/2 through the interior, positive elsewhere.
  const auto plane = certify_regularity(separable(4, bump(0), kLinear, kLinear));
  REQUIRE(plane.verdict == Verdict::Irregular);
  CHECK(plane.witness->det_j == 0);
  CHECK(plane.witness->point[0] == rational(1, 2));
  // (x, y) = ((u-a)^2 - (v-a)^2) / 2, (u-a)(v-a)), z = w: det J = (u-a)^2 + (v-a)^2, a = 1/4,
  // zero only on the line u = v = 1/4. Control points are the blossom values at the corners.
  const mpq_class a = rational(1, 4);
  const auto blossom = [&](const Barycentric& s, const Barycentric& t) {
    const mpq_class su = s[0] - a, sv = s[1] - a, tu = t[0] - a, tv = t[1] - a;
    return RawPoint{(su * tu - sv * tv) / 2, (su * tv + sv * tu) / 2, (s[2] + t[2]) / 2};
  };
  const auto corners = reference_domain();
  ElementNet e{2, {}};
  for_each_index4(2, [&](const Index4& g) {
    std::vector<std::size_t> args;
    for (std::size_t p = 0; p < 4; ++p)
      for (int r = 0; r < g[p]; ++r) args.push_back(p);
    e.points.push_back(blossom(corners[args[0]], corners[args[1]]));
  });
  CHECK(jacobian_determinant_at(e.points, 2, Barycentric{a, a, rational(1, 4), rational(1, 4)}) == 0);
  RegularityOptions small;
  small.max_depth = 12;
  const auto line = certify_regularity(e, small);
  CHECK(line.verdict != Verdict::Regular);
  if (line.verdict == Verdict::Irregular) {
    CHECK(line.witness->det_j == 0);
    CHECK(line.witness->point[0] == a);
    CHECK(line.witness->point[1] == a);
  }
}

TEST_CASE("mutations of a valid curved element are caught") {
  const ElementNet valid = separable(4, bump(rational(1, 20)), kLinear, kLinear);
  REQUIRE(certify_regularity(valid).verdict == Verdict::Regular);
  SUBCASE("an interior control point moved across a facet") {
    ElementNet e = valid;
    RawPoint& p = e.points[simplex3_index(4, 1, 1, 1)];
    p[2] = -3;
    CHECK(certify_regularity(e).verdict == Verdict::Irregular);
  }
  SUBCASE("two nodes swapped") {
    ElementNet e = valid;
    std::swap(e.points[simplex3_index(4, 0, 0, 0)], e.points[simplex3_index(4, 4, 0, 0)]);
    CHECK(certify_regularity(e).verdict == Verdict::Irregular);
  }
  SUBCASE("the element flipped") {
    ElementNet e = valid;
    for (RawPoint& p : e.points) p[0] = -p[0];
    const auto r = certify_regularity(e);
    REQUIRE(r.verdict == Verdict::Irregular);
    CHECK(r.witness->det_j < 0);
  }
}

TEST_CASE("the filter and the exact path agree") {
  CHECK(rc::check("filter verdict = exact verdict on 20 elements of orders 1-5", [] {
    RegularityOptions budget = exact_only();
    budget.max_depth = 12;
    budget.max_subdomains = 2000;
    for (int trial = 0; trial < 20; ++trial) {
      const ElementNet e = *gen::perturbed_element(1, 5);
      const auto filtered = filter_regularity(e);
      if (!filtered) continue;
      const auto exact = exact_regularity(e, budget);
      if (exact.verdict == Verdict::Inconclusive) continue;
      RC_ASSERT(filtered->verdict == exact.verdict);
    }
  }));
}

TEST_CASE("bad element shapes are rejected, not certified") {
  CHECK_THROWS_AS(certify_regularity(ElementNet{2, std::vector<RawPoint>(9)}), std::invalid_argument);
  CHECK_THROWS_AS(certify_regularity(ElementNet{0, std::vector<RawPoint>(1)}), std::invalid_argument);
  CHECK_THROWS_AS(certify_regularity(ElementNet{8, std::vector<RawPoint>(165)}), std::invalid_argument);
}
