// SPDX-License-Identifier: AGPL-3.0-or-later
// Irregular elements are told apart (issue 14): inverted (det J < 0 everywhere) or tangled
// (det J takes both signs). Checked against det J evaluated exactly at sample points and at
// the corners (certify/bernstein/evaluate.h), independently of the Bernstein coefficients.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <map>

#include "certify/bernstein/evaluate.h"
#include "certify/checks/regularity.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;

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
        const int a = *rc::gen::inRange(0, 9), b = *rc::gen::inRange(0, 9 - a), c = *rc::gen::inRange(0, 9 - a - b);
        const Barycentric x{gen::rational(a, 8), gen::rational(b, 8), gen::rational(c, 8),
                            gen::rational(8 - a - b - c, 8)};
        RC_ASSERT(jacobian_determinant_at(e.points, n, x) < 0);
      }
    }
    if (r.kind == Irregularity::Tangled) {
      bool positive_corner = false;
      for (int k = 0; k < 4; ++k) {
        Barycentric x{0, 0, 0, 0};
        x[static_cast<std::size_t>(k)] = 1;
        positive_corner = positive_corner || jacobian_determinant_at(e.points, n, x) > 0;
      }
      RC_ASSERT(positive_corner);
      RC_ASSERT(r.witness->det_j <= 0);
    }
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
  CHECK(branch["inverted"] > 0);
  CHECK(branch["tangled"] > 0);
}
