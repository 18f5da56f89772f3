// SPDX-License-Identifier: AGPL-3.0-or-later
// A patch against itself (self_check.h): regular patches that pass through or touch
// themselves are invalid with a witness checked back here; injective ones are never invalid.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "certify/io/patch_file.h"
#include "generators/guard_generators.h"
#include "generators/validate_generators.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/self_check.h"
#include "reference/validate/validate.h"

using namespace bzg;

namespace {

BezierTriangle net_of(const std::string& fixture) {
  return input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + fixture))
      .patches.front()
      .net;
}

Validation validate_one(const BezierTriangle& t, int depth = 6) {
  const std::vector<BezierTriangle> nets{t};
  return validate_patches(nets, build_patch_mesh(nets), ValidationOptions{depth, 1, nullptr});
}

const InputProblem* self_problem(const Validation& v) {
  for (const InputProblem& p : v.problems)
    if (p.check == InputCheck::Intersection && p.patches == std::vector<std::size_t>{0}) return &p;
  return nullptr;
}

Scalar l1(const Vec3& d) {
  return abs(d.x) + abs(d.y) + abs(d.z);
}

}  // namespace

TEST_CASE("a regular cubic loop swept along a line passes through itself: invalid, exactly") {
  // The loop's control points (0, 0), (11, 4), (-2, 4), (9, 0) in (x, z): x(t) + x(1 - t) = 9
  // and z(t) = z(1 - t) by symmetry, and x(1/4) = 9 (18 (11/9) + 10) / 64 = 9/2, so
  // P(1/4, v) = P(3/4, v) for 0 <= v <= 1/4 (fixtures/invalid/self_crossing.bv).
  const BezierTriangle t = net_of("invalid/self_crossing.bv");
  CHECK(evaluate(t, ParamPoint{rational(1, 4), rational(1, 8)}) ==
        evaluate(t, ParamPoint{rational(3, 4), rational(1, 8)}));
  for (const BezierTriangle& n : {t, reverse(t)}) {
    const Validation v = validate_one(n);
    CHECK(v.verdict == Validity::Invalid);
    CHECK(v.patches_self_checked == 1);
    const InputProblem* p = self_problem(v);
    REQUIRE(p != nullptr);
    CHECK(p->verdict == Validity::Invalid);
    REQUIRE(p->witness.parameters.size() == 2);
    const ParamPoint& a = p->witness.parameters[0];
    const ParamPoint& b = p->witness.parameters[1];
    CHECK_FALSE(a == b);
    if (p->witness.exact) CHECK(evaluate(n, a) == evaluate(n, b));
  }
}

TEST_CASE("a patch touching itself tangentially: invalid, the exact contact") {
  // x = t^2 - 1, z = t (t^2 - 1)^2, t = 3u - 3/2, swept by y = v: the points t and -t have the
  // same x; z(t) - z(-t) = 2t (t^2 - 1)^2 vanishes (doubly) only at t = +-1, u = 1/6 and 5/6,
  // where both tangents are horizontal (fixtures/invalid/self_touching.bv).
  const BezierTriangle t = net_of("invalid/self_touching.bv");
  const Validation v = validate_one(t);
  CHECK(v.verdict == Validity::Invalid);
  const InputProblem* p = self_problem(v);
  REQUIRE(p != nullptr);
  REQUIRE(p->witness.parameters.size() == 2);
  CHECK(p->witness.exact);
  const ParamPoint& a = p->witness.parameters[0];
  const ParamPoint& b = p->witness.parameters[1];
  CHECK(evaluate(t, a) == evaluate(t, b));
  CHECK(((a.u == rational(1, 6) && b.u == rational(5, 6)) ||
         (a.u == rational(5, 6) && b.u == rational(1, 6))));
  CHECK(a.v == b.v);
}

TEST_CASE("the injectivity certificate: flat patches yes, the loop no") {
  CHECK(injectivity_certificate(BezierTriangle(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)})));
  CHECK_FALSE(injectivity_certificate(net_of("invalid/self_crossing.bv")));
}

TEST_CASE("random self-crossing patches: invalid, with a witness checked back") {
  CHECK(rc::check("a swept cubic loop crossing itself, either orientation", [] {
    const bool perturbed = *rc::gen::arbitrary<bool>();
    const gen::SweptCubic s = *gen::swept_cubic(true, perturbed);
    RC_TAG(perturbed ? "perturbed" : "crossing at u = t1, 1 - t1");
    for (const BezierTriangle& n : {s.net, reverse(s.net)}) {
      RC_ASSERT(!injectivity_certificate(n));  // sound: the patch is not injective
      const Validation v = validate_one(n, 5);
      RC_ASSERT(v.verdict == Validity::Invalid);
      const InputProblem* p = self_problem(v);
      RC_ASSERT(p != nullptr);
      RC_ASSERT(p->verdict == Validity::Invalid);
      RC_ASSERT(p->witness.parameters.size() == 2u);
      const ParamPoint a = p->witness.parameters[0], b = p->witness.parameters[1];
      // Distinct parameters: the loop's two sheets are far apart in u (1 - 2 t1 >= 3/10 when
      // unperturbed), and a proven zero is within 2^-24 of each point.
      RC_ASSERT(abs(a.u - b.u) + abs(a.v - b.v) > rational(1, 8));
      const Scalar gap = l1(evaluate(n, a) - evaluate(n, b));
      if (p->witness.exact) {
        RC_TAG("exact");
        RC_ASSERT(gap == 0);
      } else {
        RC_TAG("proven within 2^-24");
        RC_ASSERT(gap < rational(1, 1 << 16));
      }
    }
  }));
}

TEST_CASE("injective patches are never self-intersecting") {
  CHECK(rc::check("graph triangles (always certified whole) and swept cubics without a loop", [] {
    const bool graph = *rc::gen::arbitrary<bool>();
    const BezierTriangle t =
        graph ? *gen::graph_triangle(2, 4, {rational(1, 4), Scalar(1), Scalar(2)})
              : gen::SweptCubic(*gen::swept_cubic(false, *rc::gen::arbitrary<bool>())).net;
    const PairCheck c = check_self(t, PairCheckOptions{5, 20000});
    RC_ASSERT(c.verdict != Validity::Invalid);
    RC_TAG(graph ? "graph" : "swept");
    RC_TAG(injectivity_certificate(t) ? "certified whole" : "subdivided");
    RC_TAG(to_string(c.verdict));
  }));
}
