// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact contact witnesses (common_point.h): patches that touch without crossing are invalid
// with an exact common point; patches that come close without touching never get one.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/validate_generators.h"
#include "reference/core/de_casteljau.h"
#include "reference/validate/common_point.h"
#include "reference/validate/pair_check.h"

using namespace bzg;

namespace {

BezierTriangle flat_floor() {  // z = 0 over (0,0), (2,0), (0,2), as a quadratic
  return BezierTriangle(2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0),
                            Vec3(1, 1, 0), Vec3(0, 2, 0)});
}

PairCheck check(const BezierTriangle& p, const BezierTriangle& q) {
  return check_pair(p, q, SharedBoundary{}, PairCheckOptions{4, 20000});
}

}  // namespace

TEST_CASE("simplest rationals near a double") {
  CHECK(simplest_rational_near(1.0 / 3, 1e-12, 1L << 40) == rational(1, 3));
  CHECK(simplest_rational_near(-5.0 / 12, 1e-12, 1L << 40) == rational(-5, 12));
  CHECK(simplest_rational_near(0.875, 0, 1L << 40) == rational(7, 8));
  CHECK(simplest_rational_near(0.3333, 1e-3, 1L << 40) == rational(1, 3));  // simplest, not closest
  CHECK_FALSE(simplest_rational_near(3.14159265358979, 1e-14, 1000).has_value());
  CHECK(rc::check("p/q comes back from its double", [] {
    const long q = *rc::gen::inRange(1, 100000);
    const long p = *rc::gen::inRange(-3 * q, 3 * q);
    RC_ASSERT(simplest_rational_near(rational(p, q).get_d(), 1e-12, 1L << 40) == rational(p, q));
  }));
}

TEST_CASE("two patches touching tangentially at one interior point: invalid, the exact point") {
  CHECK(rc::check("q on one side of p, meeting it only at p(x0) = q(y0), either orientation",
                  [](const gen::TouchingPair& t) {
                    RC_ASSERT(evaluate(t.p, t.contact) == evaluate(t.q, t.contact_q));
                    RC_TAG(t.hard ? "hard parameters" : "general parameters");
                    // Reversed, q(u, v) becomes q(v, u): the same contact, swapped coordinates.
                    const ParamPoint swapped{t.contact_q.v, t.contact_q.u};
                    for (const auto& [q, y0] :
                         {std::pair{t.q, t.contact_q}, std::pair{reverse(t.q), swapped}}) {
                      const PairCheck c = check(t.p, q);
                      if (t.hard && c.verdict == Validity::Inconclusive) {
                        RC_TAG("hard: not found (inconclusive)");
                        continue;
                      }
                      RC_ASSERT(c.verdict == Validity::Invalid);
                      RC_ASSERT(c.intersection.has_value() && !c.bracketed);
                      RC_ASSERT(*c.intersection == evaluate(t.p, t.contact));
                      RC_ASSERT(c.crossing_params->first == t.contact);
                      RC_ASSERT(c.crossing_params->second == y0);
                    }
                  }));
}

TEST_CASE("two patches a small gap apart are never invalid") {
  CHECK(rc::check("q moved away from p by 1/64 along the side it lies on, either orientation",
                  [](const gen::TouchingPair& t) {
                    BezierTriangle q = t.q;
                    for_each_triangle_index(
                        q.degree(), [&](int i, int j) { q.at(i, j) += rational(1, 64) * t.up; });
                    for (const BezierTriangle& n : {q, reverse(q)}) {
                      const PairCheck c = check(t.p, n);
                      RC_ASSERT(c.verdict != Validity::Invalid);
                      RC_TAG(to_string(c.verdict));
                    }
                  }));
}

TEST_CASE("a corner resting on another patch: invalid, the corner") {
  // q leaves the floor at its corner (1/2, 1/2, 0) upwards; the rest of q is above the floor.
  const BezierTriangle q(
      2, {Vec3(rational(1, 2), rational(1, 2), 0),
          Vec3(rational(3, 4), rational(1, 2), rational(1, 2)), Vec3(1, rational(1, 2), 1),
          Vec3(rational(1, 2), rational(3, 4), rational(1, 2)),
          Vec3(rational(3, 4), rational(3, 4), 2), Vec3(rational(1, 2), 1, 1)});
  const PairCheck c = check(flat_floor(), q);
  CHECK(c.verdict == Validity::Invalid);
  REQUIRE(c.intersection.has_value());
  CHECK(*c.intersection == Vec3(rational(1, 2), rational(1, 2), 0));
  CHECK(c.crossing_params->first == ParamPoint{rational(1, 4), rational(1, 4)});
  CHECK(c.crossing_params->second == ParamPoint{0, 0});
}

TEST_CASE("an edge touching another patch tangentially at one point: invalid, that point") {
  // q's edge 0 is the parabola z = (w - 1/2)^2 from (1/2, 1/2) to (3/2, 1/2), which touches
  // the floor at (1, 1/2, 0); q's interior rises away from the floor.
  const BezierTriangle q(2, {Vec3(rational(1, 2), rational(1, 2), rational(1, 4)),
                             Vec3(1, rational(1, 2), rational(-1, 4)),
                             Vec3(rational(3, 2), rational(1, 2), rational(1, 4)),
                             Vec3(rational(1, 2), rational(3, 4), 1), Vec3(1, rational(3, 4), 1),
                             Vec3(rational(1, 2), 1, 2)});
  const PairCheck c = check(flat_floor(), q);
  CHECK(c.verdict == Validity::Invalid);
  REQUIRE(c.intersection.has_value());
  CHECK(*c.intersection == Vec3(1, rational(1, 2), 0));
  CHECK(c.crossing_params->second == ParamPoint{rational(1, 2), 0});
}
