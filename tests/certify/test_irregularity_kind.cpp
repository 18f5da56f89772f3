// SPDX-License-Identifier: AGPL-3.0-or-later
// Irregular elements are told apart (issue 14): inverted (det J < 0 everywhere) or tangled
// (det J takes both signs). Checked against det J evaluated exactly at sample points and at
// the corners (certify/bernstein/evaluate.h), independently of the Bernstein coefficients.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <map>

#include "certify/bernstein/evaluate.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/regularity.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;

namespace {

// The witness's point as barycentric coordinates (u, v, w, 1 - u - v - w).
Barycentric witness_point(const Witness& w) {
  return Barycentric{w.point[0], w.point[1], w.point[2], 1 - w.point[0] - w.point[1] - w.point[2]};
}

}  // namespace

TEST_CASE("an affine element with two corners swapped is inverted, exactly") {
  const ElementNet e = gen::affine_element(
      3, {RawPoint{0, 0, 0}, RawPoint{0, 1, 0}, RawPoint{1, 0, 0}, RawPoint{0, 0, 1}});
  const RegularityResult r = certify_regularity(e);
  CHECK(r.verdict == Verdict::Irregular);
  CHECK(r.kind == Irregularity::Inverted);
}

TEST_CASE("inverted and tangled verdicts agree with det J sampled exactly") {
  std::map<std::string, int> branch;
  CHECK(rc::check("inverted: det J < 0 at every sample; tangled: a corner with det J > 0", [&] {
    ElementNet e = *gen::perturbed_element(1, 4);
    if (*rc::gen::arbitrary<bool>())  // mirror: mostly inverted, sometimes tangled
      for (RawPoint& p : e.points) p[0] = -p[0];
    const RegularityResult r = certify_regularity(e);
    ++branch[r.verdict == Verdict::Irregular ? to_string(r.kind) : to_string(r.verdict)];
    if (r.verdict != Verdict::Irregular) return;
    const int n = e.degree;
    if (r.kind == Irregularity::Inverted) {
      for (int s = 0; s < 20; ++s) {
        const int a = *rc::gen::inRange(0, 9), b = *rc::gen::inRange(0, 9 - a),
                  c = *rc::gen::inRange(0, 9 - a - b);
        const Barycentric x{gen::rational(a, 8), gen::rational(b, 8), gen::rational(c, 8),
                            gen::rational(8 - a - b - c, 8)};
        RC_ASSERT(jacobian_determinant_at(e.points, n, x) < 0);
      }
    }
    bool positive_corner = false, negative_corner = false;
    for (int k = 0; k < 4; ++k) {
      Barycentric x{0, 0, 0, 0};
      x[static_cast<std::size_t>(k)] = 1;
      const mpq_class d = jacobian_determinant_at(e.points, n, x);
      positive_corner = positive_corner || d > 0;
      negative_corner = negative_corner || d < 0;
    }
    RC_ASSERT(jacobian_determinant_at(e.points, n, witness_point(*r.witness)) == r.witness->det_j);
    RC_ASSERT(r.witness->det_j <= 0);
    const bool negative = negative_corner || r.witness->det_j < 0;
    if (r.kind == Irregularity::Tangled) RC_ASSERT(positive_corner && negative);
    if (r.kind == Irregularity::Degenerate) RC_ASSERT(!negative && r.witness->det_j == 0);
    if (r.kind == Irregularity::Negative) RC_ASSERT(negative && !positive_corner);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
  CHECK(branch["inverted"] > 0);
  CHECK(branch["tangled"] > 0);
}

namespace {

// H(u, v, w) = (u, v, f) with f = w (u + v + w / 2), so det J = f_w = u + v + w (by hand):
// >= 0, zero at the corner p_000 only. In Bernstein form (degree 2, multi-index (a_u, a_v, a_w,
// a_0)): w u, w v and w^2 / 2 are each half of B_(1,0,1,0), B_(0,1,1,0), B_(0,0,2,0). Mirrored
// (x -> -x): det J = -(u + v + w) <= 0, zero at p_000.
ElementNet zero_at_a_corner(bool mirrored) {
  ElementNet e = gen::affine_element(
      2, {RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0}, RawPoint{0, 0, 1}});
  for_each_index4(2, [&](const Index4& a) {
    RawPoint& p = e.points[simplex3_index(2, a)];
    const bool half = a == Index4{1, 0, 1, 0} || a == Index4{0, 1, 1, 0} || a == Index4{0, 0, 2, 0};
    p[2] = half ? gen::rational(1, 2) : mpq_class(0);
    if (mirrored) p[0] = -p[0];
  });
  return e;
}

}  // namespace

TEST_CASE("det J zero at a corner: degenerate (>= 0 elsewhere) or negative (<= 0), never tangled") {
  // From review: det J >= 0 with a zero at a vertex was reported "tangled: of both signs".
  const RegularityResult zero = certify_regularity(zero_at_a_corner(false));
  REQUIRE(zero.verdict == Verdict::Irregular);
  CHECK(zero.kind == Irregularity::Degenerate);
  CHECK(zero.witness->det_j == 0);
  CHECK(std::string(to_string(zero.kind)) == "degenerate");
  const RegularityResult mirrored = certify_regularity(zero_at_a_corner(true));
  REQUIRE(mirrored.verdict == Verdict::Irregular);
  CHECK(mirrored.kind == Irregularity::Negative);
  CHECK(std::string(to_string(mirrored.kind)) == "negative");
  // det J by hand at (1/4, 1/4, 1/4): 3/4, and -3/4 mirrored.
  const Barycentric x{gen::rational(1, 4), gen::rational(1, 4), gen::rational(1, 4),
                      gen::rational(1, 4)};
  CHECK(jacobian_determinant_at(zero_at_a_corner(false).points, 2, x) == gen::rational(3, 4));
  CHECK(jacobian_determinant_at(zero_at_a_corner(true).points, 2, x) == gen::rational(-3, 4));
}

namespace {

// H(u, v, w) = (x, v, w) with x = e u + (u - 1/3)^3 / 3 + u (v - 1/5)^2 + u (w - 1/7)^2, so
// det J = x_u = e + (u - 1/3)^2 + (v - 1/5)^2 + (w - 1/7)^2 (by hand): smallest, e, at the
// interior point (1/3, 1/5, 1/7), which no bisection vertex reaches; about 1 at the corners.
// The order-3 element whose Lagrange nodes are map(u, v, w) at the lattice points /3: exactly
// the cubic map itself when map is a polynomial of degree 3 or less.
template <class Map>
ElementNet cubic_element(const Map& map) {
  std::vector<double> coords;
  std::vector<RawPoint> nodes;
  for_each_index4(3, [&](const Index4& a) {
    for (std::size_t k = 0; k < 3; ++k) coords.push_back(a[k] / 3.0);
    nodes.push_back(map(gen::rational(a[0], 3), gen::rational(a[1], 3), gen::rational(a[2], 3)));
  });
  return LagrangeToBernstein(3, coords).convert(nodes);
}

ElementNet dipping_element(const mpq_class& e, const mpq_class& c1 = gen::rational(1, 3),
                           const mpq_class& c2 = gen::rational(1, 5),
                           const mpq_class& c3 = gen::rational(1, 7)) {
  return cubic_element([&](const mpq_class& u, const mpq_class& v, const mpq_class& w) {
    const mpq_class x = e * u + (u - c1) * (u - c1) * (u - c1) / 3 + u * (v - c2) * (v - c2) +
                        u * (w - c3) * (w - c3);
    return RawPoint{x, v, w};
  });
}

}  // namespace

TEST_CASE("det J zero at a piece corner and negative inside: tangled, with a negative witness") {
  // From review: H(u, v, w) = (u, v, f), f = w + u w / 2 - w^2 / 4 - 2 u w^2, so det J = f_w =
  // 1 + (u - w) / 2 - 4 u w (by hand): 1, 3/2, 1, 1/2 at the corners, 0 at the edge midpoint
  // (1/2, 0, 1/2) (the first bisection's new corner), -1/16 at (3/8, 0, 5/8). It was called
  // degenerate (det J = 0 at the witness, no negative value found).
  const ElementNet e =
      cubic_element([](const mpq_class& u, const mpq_class& v, const mpq_class& w) {
        return RawPoint{u, v, w + u * w / 2 - w * w / 4 - 2 * u * w * w};
      });
  const Barycentric inside{gen::rational(3, 8), 0, gen::rational(5, 8), 0};
  REQUIRE(jacobian_determinant_at(e.points, 3, inside) == gen::rational(-1, 16));
  const RegularityResult r = certify_regularity(e);
  REQUIRE(r.verdict == Verdict::Irregular);
  CHECK(r.kind == Irregularity::Tangled);
  CHECK(r.witness->det_j < 0);
  CHECK(jacobian_determinant_at(e.points, 3, witness_point(*r.witness)) == r.witness->det_j);
}

TEST_CASE("best-first subdivision decides an element whose det J dips to 1e-8 inside") {
  const mpq_class e = gen::rational(1, 100000000);
  const RegularityResult valid = certify_regularity(dipping_element(e));
  CHECK(valid.verdict == Verdict::Regular);
  CHECK(valid.depth > 24);  // deeper than the old uniform limit: it needed the budget there
  MESSAGE("regular after " << valid.subdomains << " pieces, depth " << valid.depth);
  const RegularityResult invalid = certify_regularity(dipping_element(-e));
  REQUIRE(invalid.verdict == Verdict::Irregular);
  CHECK(invalid.witness->det_j <= 0);
  CHECK(invalid.kind == Irregularity::Tangled);
  MESSAGE("irregular after " << invalid.subdomains << " pieces");
  RegularityOptions tiny;
  tiny.max_subdomains = 10;
  const RegularityResult cut = certify_regularity(dipping_element(e), tiny);
  CHECK(cut.verdict == Verdict::Inconclusive);
  CHECK(cut.min_lower_bound < 1e-8);                // a lower bound of the minimum
  CHECK(cut.min_upper_bound >= 1e-8 * (1 - 1e-6));  // a value of det J
  CHECK(cut.reason.find("min det J is between") != std::string::npos);
}

TEST_CASE(
    "elements pushed to a tiny positive minimum are Regular, to a tiny negative one Irregular") {
  std::map<std::string, int> branch;
  CHECK(rc::check("det J = e + |x - c|^2 with c inside, |e| = 10^-k, k in 2..8", [&] {
    const int k = *rc::gen::element(2, 3, 4, 5, 6, 7, 8);
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(k));
    const bool positive = *rc::gen::arbitrary<bool>();
    const mpq_class e = mpq_class(positive ? 1 : -1) / mpq_class(power);
    // c in the open tetrahedron: positive integer weights over 4 corners.
    const int a = *rc::gen::inRange(1, 20), b = *rc::gen::inRange(1, 20),
              c = *rc::gen::inRange(1, 20), d = *rc::gen::inRange(1, 20);
    const int sum = a + b + c + d;
    const RegularityResult r = certify_regularity(
        dipping_element(e, gen::rational(a, sum), gen::rational(b, sum), gen::rational(c, sum)));
    ++branch[std::string(positive ? "positive" : "negative") + (k >= 6 ? ", 1e-6 or less" : "")];
    if (positive) {
      RC_ASSERT(r.verdict == Verdict::Regular);
    } else {
      RC_ASSERT(r.verdict == Verdict::Irregular);
      RC_ASSERT(r.witness->det_j <= 0);  // exact value at an exact point
    }
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
}
