// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/core_generators.h"
#include "reference/core/subdivision.h"

using namespace bzg;

namespace {

// Sub-patches that tile their parent: positive orientation, inside the parent, areas adding
// up to the parent's, every sampled point covered by a piece that reproduces the parent there,
// and C0 agreement of control points on every interior edge. Returns the number of interior
// edges (pairs of pieces whose local edges run between the same parameter points).
template <std::size_t N>
std::size_t check_tiling(const SubPatch& parent, const std::array<SubPatch, N>& pieces,
                         const std::vector<ParamPoint>& samples) {
  Scalar area = 0;
  for (const SubPatch& s : pieces) {
    RC_ASSERT(s.parent == parent.parent);
    RC_ASSERT(signed_area(s.domain) > 0);
    for (const ParamPoint& c : s.domain) RC_ASSERT(contains(parent.domain, c));
    area += signed_area(s.domain);
  }
  RC_ASSERT(area == signed_area(parent.domain));
  for (const ParamPoint& x : samples) {
    const ParamPoint y = map_to(parent.domain, x);  // in the root's domain
    bool covered = false;
    for (const SubPatch& s : pieces) {
      if (!contains(s.domain, y)) continue;
      covered = true;
      RC_ASSERT(evaluate(s.net, local_coordinates(s.domain, y)) == evaluate(parent.net, x));
    }
    RC_ASSERT(covered);
  }
  std::size_t shared = 0;
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = a + 1; b < N; ++b)
      for (std::size_t ea = 0; ea < 3; ++ea)
        for (std::size_t eb = 0; eb < 3; ++eb) {
          const auto& da = pieces[a].domain;
          const auto& db = pieces[b].domain;
          if (!(da[ea] == db[(eb + 1) % 3] && da[(ea + 1) % 3] == db[eb])) continue;
          auto pa = edge_control_points(pieces[a].net, static_cast<int>(ea));
          const auto pb = edge_control_points(pieces[b].net, static_cast<int>(eb));
          std::reverse(pa.begin(), pa.end());
          RC_ASSERT(pa == pb);
          ++shared;
        }
  return shared;
}

std::vector<ParamPoint> samples(int count) {
  std::vector<ParamPoint> out;
  for (int i = 0; i < count; ++i) out.push_back(*gen::param_point());
  return out;
}

}  // namespace

TEST_CASE("the sub-patch over a parameter triangle reproduces the surface there") {
  CHECK(rc::check("sub_triangle(P, t)(x) = P(map_to(t, x))", [](const BezierTriangle& p) {
    const ParamTriangle t = *gen::param_triangle();
    const ParamPoint x = *gen::param_point();
    RC_ASSERT(evaluate(sub_triangle(p, t), x) == evaluate(p, map_to(t, x)));
  }));
}

TEST_CASE("the shared-step sub-triangle equals one blossom per control point") {
  CHECK(rc::check("sub_triangle = sub_triangle_by_blossoms", [](const BezierTriangle& p) {
    const ParamTriangle t = *gen::param_triangle();
    RC_ASSERT(sub_triangle(p, t) == sub_triangle_by_blossoms(p, t));
  }));
}

TEST_CASE("the sub-patch over the whole domain is the patch itself") {
  CHECK(rc::check("sub_triangle(P, unit) = P", [](const BezierTriangle& p) {
    RC_ASSERT(sub_triangle(p, unit_param_triangle()) == p);
  }));
}

TEST_CASE("the four 1:4 sub-triangles tile the patch") {
  CHECK(rc::check("1:4 split: pieces tile, reproduce P, and agree on 3 interior edges",
                  [](const BezierTriangle& p) {
                    const SubPatch whole = whole_patch(7, p);
                    RC_ASSERT(check_tiling(whole, split_1to4(whole), samples(4)) == 3u);
                  }));
}

TEST_CASE("the two 1:2 halves tile the patch, for each edge") {
  CHECK(rc::check("1:2 split at edge e: halves tile, reproduce P, share 1 edge",
                  [](const BezierTriangle& p) {
                    const SubPatch whole = whole_patch(3, p);
                    for (int e = 0; e < 3; ++e) {
                      const auto halves = split_1to2(whole, e);
                      RC_ASSERT(check_tiling(whole, halves, samples(3)) == 1u);
                      const ParamTriangle c = unit_param_triangle();
                      const ParamPoint m = midpoint(c[static_cast<std::size_t>(e)],
                                                    c[static_cast<std::size_t>((e + 1) % 3)]);
                      RC_ASSERT(halves[0].domain[1] == m);
                    }
                  }));
}

TEST_CASE("sub-patches of sub-patches remember the root's parameter triangle") {
  CHECK(rc::check("restrict_to twice = one restriction over the composed triangle",
                  [](const BezierTriangle& p) {
                    const SubPatch whole = whole_patch(0, p);
                    const auto first = split_1to4(whole)[*rc::gen::inRange(0, 4)];
                    const auto second = split_1to2(first, *rc::gen::inRange(0, 3))[1];
                    RC_ASSERT(second.net == sub_triangle(p, second.domain));
                    const auto deeper = split_1to4(second);
                    const SubPatch far = deeper[*rc::gen::inRange(0, 4)];
                    RC_ASSERT(far.net == sub_triangle(p, far.domain));
                    RC_ASSERT(signed_area(far.domain) == rational(1, 64));
                  }));
}

TEST_CASE("a 1:4 split of a split still tiles the root") {
  const BezierTriangle p(2, {Vec3(0, 0, 0), Vec3(1, 0, 1), Vec3(2, 0, 0), Vec3(0, 1, 1),
                             Vec3(1, 1, 1), Vec3(0, 2, 0)});
  const auto pieces = split_1to4(whole_patch(0, p));
  const auto inner = split_1to4(pieces[3]);
  Scalar area = 0;
  for (const auto& s : inner) area += signed_area(s.domain);
  CHECK(area == rational(1, 8));
  CHECK(inner[0].domain[0] == pieces[3].domain[0]);
}
