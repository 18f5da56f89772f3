// SPDX-License-Identifier: AGPL-3.0-or-later
// The input conditions of Sec. 3.2: valid inputs validate, each kind of invalid input is
// recognised by the right check with the right patches.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <set>

#include "certify/io/patch_file.h"
#include "generators/guard_generators.h"
#include "generators/validate_generators.h"
#include "reference/core/subdivision.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/crossing_witness.h"
#include "reference/validate/degeneracy.h"
#include "reference/validate/normal_net.h"
#include "reference/validate/pair_check.h"
#include "reference/validate/validate.h"

using namespace bzg;

namespace {

std::vector<BezierTriangle> nets_of(const std::string& fixture) {
  std::vector<BezierTriangle> nets;
  for (const InputPatch& p :
       input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + fixture)).patches)
    nets.push_back(p.net);
  return nets;
}

Validation validate(const std::vector<BezierTriangle>& nets, int depth = 6) {
  return validate_patches(nets, build_patch_mesh(nets, LensPolicy::AllowLenses),
                          ValidationOptions{depth, 1, nullptr});
}

Validation validate(const std::string& fixture) {
  return validate(nets_of(fixture));
}

bool has_problem(const Validation& v, InputCheck check, Validity verdict,
                 std::vector<std::size_t> patches) {
  for (const InputProblem& p : v.problems)
    if (p.check == check && p.verdict == verdict && p.patches == patches) return true;
  return false;
}

}  // namespace

TEST_CASE("the normal net is the cross product of the partial derivatives") {
  CHECK(rc::check("N(x) = P_u(x) x P_v(x)", [](const BezierTriangle& p, const ParamPoint& x) {
    RC_ASSERT(evaluate(normal_net(p), x) ==
              cross(evaluate(partial_u(p), x), evaluate(partial_v(p), x)));
  }));
}

TEST_CASE("valid fixtures validate") {
  for (const char* f : {"octahedron_quadratic.bv", "two_quadratic.bv", "cubic_triangle.bv",
                        "bicubic.bv", "three_on_an_edge.bv", "polyhedron_quad.bv",
                        "mixed_degrees.bv", "biquadratic_kind4.bv", "teapot_body.bpt"}) {
    CAPTURE(f);
    const Validation v = validate(f);
    CHECK(v.verdict == Validity::Valid);
    CHECK(v.problems.empty());
  }
}

TEST_CASE("a collapsed edge is irregular: N = 0 at a corner") {
  const Validation v = validate("invalid/collapsed_edge.bv");
  CHECK(v.verdict == Validity::Invalid);
  CHECK(has_problem(v, InputCheck::Irregularity, Validity::Invalid, {0}));
}

TEST_CASE("a self-folding patch is irregular: N changes sign along a line") {
  const Validation v = validate("invalid/self_fold.bv");
  CHECK(v.verdict == Validity::Invalid);
  CHECK(has_problem(v, InputCheck::Irregularity, Validity::Invalid, {0}));
}

TEST_CASE("a zero-angle crease is degenerate") {
  const Validation v = validate("invalid/zero_angle.bv");
  CHECK(v.verdict == Validity::Invalid);
  CHECK(has_problem(v, InputCheck::Degeneracy, Validity::Invalid, {0, 1}));
}

namespace {

std::vector<BezierTriangle> with_reversed(std::vector<BezierTriangle> nets, std::size_t k) {
  nets[k] = reverse(nets[k]);
  return nets;
}

}  // namespace

TEST_CASE("two flat triangles sharing only a corner, in opposite quadrants: valid either way") {
  // Was a crash (a reference into the temporary corners()). The sectors at the origin, the
  // first and the third quadrant, share no direction: a positive angle, whatever the normals.
  const std::vector<BezierTriangle> nets = nets_of("corner_only.bv");  // normals +z and -z
  for (const auto& n : {nets, with_reversed(nets, 0), with_reversed(nets, 1)}) {
    const Validation v = validate(n);
    CHECK(v.verdict == Validity::Valid);
    CHECK(v.problems.empty());
  }
}

TEST_CASE("a flat square in two triangles validates in every orientation") {
  // flat_square_same_way.bv is flat_square.bv with the second triangle reversed.
  const std::vector<BezierTriangle> a = nets_of("flat_square.bv");
  const std::vector<BezierTriangle> b = nets_of("flat_square_same_way.bv");
  CHECK(b[1] == reverse(a[1]));
  for (const auto& n : {a, b, with_reversed(a, 0), with_reversed(b, 0)}) {
    const Validation v = validate(n);
    CHECK(v.verdict == Validity::Valid);
    CHECK(v.problems.empty());
  }
}

TEST_CASE("a zero-angle fold is degenerate whichever way each patch runs the shared edge") {
  const std::vector<BezierTriangle> a = nets_of("invalid/zero_angle.bv");
  const std::vector<BezierTriangle> b = nets_of("invalid/zero_angle_same_way.bv");
  CHECK(b[1] == reverse(a[1]));
  for (const auto& n : {a, b, with_reversed(a, 0), with_reversed(b, 0)}) {
    const Validation v = validate(n);
    CHECK(v.verdict == Validity::Invalid);
    CHECK(has_problem(v, InputCheck::Degeneracy, Validity::Invalid, {0, 1}));
  }
}

TEST_CASE("a zero angle at a corner shared without an edge, in every orientation") {
  // A bowl leaving the origin inside the flat triangle's sector, tangent to it there.
  const std::vector<BezierTriangle> nets = nets_of("invalid/corner_zero_angle.bv");
  for (const auto& n : {nets, with_reversed(nets, 0), with_reversed(nets, 1)}) {
    const Validation v = validate(n);
    CHECK(v.verdict == Validity::Invalid);
    CHECK(has_problem(v, InputCheck::Degeneracy, Validity::Invalid, {0, 1}));
  }
}

TEST_CASE("zero angles at a shared corner: one tangent plane and a common direction") {
  const BezierTriangle p(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});  // sector 0..90 deg
  const auto flat = [](const Vec3& a, const Vec3& b) {
    return BezierTriangle(1, {Vec3(0, 0, 0), a, b});
  };
  // Overlapping sectors (45..135 deg), either orientation.
  CHECK(zero_angle_at_corner(p, 0, flat(Vec3(1, 1, 0), Vec3(-1, 1, 0)), 0));
  CHECK(zero_angle_at_corner(p, 0, flat(Vec3(-1, 1, 0), Vec3(1, 1, 0)), 0));
  // One inside the other; sharing only a bounding ray (the +x axis).
  CHECK(zero_angle_at_corner(p, 0, flat(Vec3(1, 1, 0), Vec3(1, 2, 0)), 0));
  CHECK(zero_angle_at_corner(p, 0, flat(Vec3(1, 0, 0), Vec3(1, -1, 0)), 0));
  // Disjoint sectors in the same plane (135..225 deg; the third quadrant): no zero angle.
  CHECK_FALSE(zero_angle_at_corner(p, 0, flat(Vec3(-1, 1, 0), Vec3(-1, -1, 0)), 0));
  CHECK_FALSE(zero_angle_at_corner(p, 0, flat(Vec3(0, -1, 0), Vec3(-1, 0, 0)), 0));
  // Another tangent plane: no zero angle, even with a common edge direction.
  CHECK_FALSE(zero_angle_at_corner(p, 0, flat(Vec3(1, 0, 0), Vec3(0, 0, 1)), 0));
  // Corners other than 0: p's corner 1 at (1, 0, 0), its sector between -x and (-1, 1).
  const BezierTriangle q(1, {Vec3(1, 0, 0), Vec3(0, rational(1, 2), 0), Vec3(2, 1, 0)});
  CHECK(zero_angle_at_corner(p, 1, q, 0));  // (-1, 1/2) lies between -x and (-1, 1)
  CHECK(zero_angle_at_corner(q, 0, p, 1));
}

TEST_CASE("two flat patches crossing: invalid, with an exact common point") {
  const Validation v = validate("invalid/crossing.bv");
  CHECK(v.verdict == Validity::Invalid);
  REQUIRE(has_problem(v, InputCheck::Intersection, Validity::Invalid, {0, 1}));
  CHECK(v.problems.front().location.find("(exactly (1/4, 1/4, 0))") != std::string::npos);
}

TEST_CASE(
    "a curved patch crossing its neighbour near their shared edge: invalid, crossing proven") {
  const Validation v = validate("invalid/crossing_near_edge.bv");
  CHECK(v.verdict == Validity::Invalid);
  REQUIRE(has_problem(v, InputCheck::Intersection, Validity::Invalid, {0, 1}));
  // Q's edge 1 passes through P at rational parameters: found and checked exactly.
  CHECK(v.problems.front().location.find("exactly (397/845, 112/845, 0)") != std::string::npos);
}

TEST_CASE("a curved patch touching another at one interior point: invalid, the exact point") {
  // Tangential contact: no crossing to prove; the contact point is found and checked exactly.
  const Validation v = validate("invalid/touching_point.bv");
  CHECK(v.verdict == Validity::Invalid);
  REQUIRE(has_problem(v, InputCheck::Intersection, Validity::Invalid, {0, 1}));
  CHECK(
      v.problems.front().location.find(
          "(exactly (1/2, 1/2, 0), at (u, v) = (1/4, 1/4) on the first and (u, v) = (1/3, 1/3)") !=
      std::string::npos);
}

TEST_CASE("a touch at an irrational point has no exact witness: inconclusive, never valid") {
  const Validation v = validate("invalid/touching_irrational.bv");
  CHECK(v.verdict == Validity::Inconclusive);
  REQUIRE(has_problem(v, InputCheck::Intersection, Validity::Inconclusive, {0, 1}));
  // The witness is the pair of unresolved pieces, near the contact (sqrt 2, 1/2, 0), which is
  // at (u, v) = (sqrt 2 / 3, 1/6) on the flat triangle.
  const ProblemWitness& w = v.problems.front().witness;
  CHECK_FALSE(w.point.has_value());
  REQUIRE(w.pieces.size() == 2);
  const ParamPoint c = map_to(w.pieces[0], ParamPoint{rational(1, 3), rational(1, 3)});
  CHECK(abs(c.u - rational(4714, 10000)) < rational(1, 16));
  CHECK(abs(c.v - rational(1, 6)) < rational(1, 16));
}

TEST_CASE("the witness of a contact: the exact point and both parameter points") {
  const Validation v = validate("invalid/touching_point.bv");
  REQUIRE(v.problems.size() == 1);
  const ProblemWitness& w = v.problems.front().witness;
  REQUIRE(w.point.has_value());
  CHECK(w.exact);
  CHECK(*w.point == Vec3(rational(1, 2), rational(1, 2), 0));
  CHECK(w.parameters == std::vector<ParamPoint>{{rational(1, 4), rational(1, 4)},
                                                {rational(1, 3), rational(1, 3)}});
  CHECK(w.pieces.empty());
}

TEST_CASE("a lens (two different edges between the same corners) validates") {
  // The edges leave each shared corner almost together: only the exhaustive search for the
  // corner certificate's plane, at the depth limit, finds it.
  const Validation v = validate("invalid/mismatched_edge.bv");
  CHECK(v.verdict == Validity::Valid);
  CHECK(v.problems.empty());
}

TEST_CASE("curved patches crossing transversally are invalid") {
  CHECK(rc::check("a bumpy horizontal and a bumpy vertical triangle through it", [] {
    const int n = *rc::gen::inRange(2, 4);
    auto bump = [] { return rational(*rc::gen::inRange(-4, 5), 32); };
    auto p = BezierTriangle::filled(n, Vec3{}), q = BezierTriangle::filled(n, Vec3{});
    for_each_triangle_index(n, [&](int i, int j) {
      p.at(i, j) = Vec3(rational(3 * i, n), rational(3 * j, n), bump());          // z ~ 0
      q.at(i, j) = Vec3(rational(3 * i, n), 1 + bump(), rational(3 * j, n) - 1);  // y ~ 1
    });
    const Validation v = validate({p, q}, 4);
    RC_LOG() << p << "\n" << q << "\n";
    for (const InputProblem& pr : v.problems)
      RC_LOG() << to_string(pr.verdict) << ": " << pr.location << "\n";
    RC_ASSERT(v.verdict == Validity::Invalid);
    RC_ASSERT(has_problem(v, InputCheck::Intersection, Validity::Invalid, {0, 1}));
    // The same geometry with q reversed: the same verdict.
    RC_ASSERT(validate({p, reverse(q)}, 4).verdict == Validity::Invalid);
    // The crossing proof on its own, for the whole patches: a zero of p - q in a box of
    // half-width 2^-24, so the two parameter points map to nearby points.
    const auto w = prove_crossing(p, unit_param_triangle(), q, unit_param_triangle());
    RC_ASSERT(w.has_value());
    const Vec3 gap = evaluate(p, w->a_point) - evaluate(q, w->b_point);
    const Scalar distance =
        abs(gap.x) + abs(gap.y) + abs(gap.z);  // a value: RC_ASSERT keeps references
    RC_ASSERT(distance < rational(1, 1024));
  }));
}

TEST_CASE("the teapot: collapsed lid and bottom, handle and spout against the body") {
  const Validation v = validate("teapot.bpt");
  CHECK(v.verdict == Validity::Invalid);
  std::set<std::size_t> irregular, touching_body;
  std::size_t proven = 0;
  for (const InputProblem& p : v.problems) {
    if (p.check == InputCheck::Irregularity) irregular.insert(p.patches[0]);
    if (p.check == InputCheck::Intersection) {
      if (p.verdict == Validity::Invalid) ++proven;
      // Triangles 8-23 are the body (records 4-11), 24-31 the handle, 32-39 the spout.
      CHECK(p.patches[0] >= 8);
      CHECK(p.patches[0] < 24);
      CHECK(p.patches[1] >= 24);
      CHECK(p.patches[1] < 40);
      touching_body.insert(p.patches[1] < 32 ? 0 : 1);
    }
  }
  // The lid's top (records 20-23) and the bottom (records 28-31) meet in one point each.
  std::set<std::size_t> collapsed;
  for (std::size_t t = 40; t < 48; ++t) collapsed.insert(t);
  for (std::size_t t = 56; t < 64; ++t) collapsed.insert(t);
  CHECK(irregular == collapsed);
  // The pair counts, independently of the sweep: every pair whose control-point boxes meet
  // (closed), by brute force; those with a collapsed patch are skipped, the rest checked.
  // (The CLI tests pin today's 484 and 184, the program's own output, to catch changes.)
  const std::vector<BezierTriangle> nets = nets_of("teapot.bpt");
  REQUIRE(nets.size() == 64);  // 32 bicubic records, two triangles each
  std::size_t meeting = 0, with_collapsed = 0;
  for (std::size_t i = 0; i < nets.size(); ++i)
    for (std::size_t j = i + 1; j < nets.size(); ++j) {
      bool meet = true;
      for (int axis = 0; axis < 3; ++axis) {
        const auto coord = [axis](const Vec3& x) {
          return axis == 0 ? x.x : axis == 1 ? x.y : x.z;
        };
        Scalar lo_i = coord(nets[i].points()[0]), hi_i = lo_i, lo_j = coord(nets[j].points()[0]),
               hi_j = lo_j;
        for (const Vec3& x : nets[i].points())
          lo_i = std::min(lo_i, coord(x)), hi_i = std::max(hi_i, coord(x));
        for (const Vec3& x : nets[j].points())
          lo_j = std::min(lo_j, coord(x)), hi_j = std::max(hi_j, coord(x));
        meet = meet && lo_i <= hi_j && lo_j <= hi_i;
      }
      if (!meet) continue;
      ++meeting;
      if (collapsed.count(i) || collapsed.count(j)) ++with_collapsed;
    }
  CHECK(v.pairs_checked + v.pairs_skipped == meeting);
  CHECK(v.pairs_skipped == with_collapsed);
  CHECK(v.patches_self_checked == 64 - collapsed.size());
  CHECK(touching_body == std::set<std::size_t>{0, 1});  // both handle and spout
  // Most contacts are proven: crossings of the surfaces, and of the seams on the symmetry plane
  // y = 0 (body patch 19 and handle patch 30 meet only there).
  CHECK(proven >= 24);
  // The undecided rest: a handle patch leaving a shared corner along the body's edge.
  for (const InputProblem& p : v.problems)
    if (p.check == InputCheck::Intersection && p.verdict == Validity::Inconclusive)
      CHECK(p.location.find("leave in the same direction") != std::string::npos);
  CHECK(has_problem(v, InputCheck::Intersection, Validity::Invalid, {19, 30}));
}

TEST_CASE("regular patch sets from the generators validate") {
  CHECK(rc::check("the four pieces of a 1:4 split of a regular graph triangle", [] {
    const BezierTriangle t = *gen::graph_triangle(1, 3, {rational(1, 16), rational(1, 4)});
    std::vector<BezierTriangle> pieces;
    for (const SubPatch& s : split_1to4(whole_patch(0, t))) pieces.push_back(s.net);
    const Validation v = validate(pieces, 5);
    RC_ASSERT(v.verdict == Validity::Valid);
    // One piece reversed (the same surface, opposite orientation there): still valid.
    const std::size_t k = *rc::gen::inRange<std::size_t>(0, 4);
    RC_ASSERT(validate(with_reversed(pieces, k), 5).verdict == Validity::Valid);
  }));
}

TEST_CASE("disjoint pairs validate; the same pair moved into each other does not") {
  CHECK(rc::check("translate Q far away: valid; so that Q(1/3,1/3) = P(1/3,1/3): invalid", [] {
    const BezierTriangle p = *gen::graph_triangle(1, 2, {rational(1, 16), rational(1, 4)});
    const BezierTriangle q0 = *gen::graph_triangle(1, 2, {rational(1, 16), rational(1, 4)});
    const auto moved = [&](const Vec3& d) {
      BezierTriangle q = elevate_to(q0, std::max(p.degree(), q0.degree()));
      for_each_triangle_index(q.degree(), [&](int i, int j) { q.at(i, j) += d; });
      return q;
    };
    const int n = std::max(p.degree(), q0.degree());
    const BezierTriangle pn = elevate_to(p, n);
    RC_ASSERT(validate({pn, moved(Vec3(100, 0, 0))}, 4).verdict == Validity::Valid);
    RC_ASSERT(validate({pn, reverse(moved(Vec3(100, 0, 0)))}, 4).verdict == Validity::Valid);
    const ParamPoint third{rational(1, 3), rational(1, 3)};
    const BezierTriangle touching = moved(evaluate(p, third) - evaluate(q0, third));
    RC_ASSERT(validate({pn, touching}, 4).verdict == Validity::Invalid);
    RC_ASSERT(validate({pn, reverse(touching)}, 4).verdict == Validity::Invalid);
  }));
}

TEST_CASE("curved pairs a small gap apart, boxes overlapping: never invalid") {
  // Far-apart pairs never reach the pair check (the box sweep drops them). Here q lies on one
  // side of p, 2^-k (k up to 20) away at the closest (boxes overlap for all but the largest
  // gaps), and the pair check runs directly.
  CHECK(rc::check("a touching pair moved 2^-k apart, either orientation", [] {
    const gen::TouchingPair t = *gen::touching_pair();
    const int k = *rc::gen::elementOf(std::vector<int>{1, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20});
    BezierTriangle q = t.q;
    const Scalar gap = Scalar(mpz_class(1)) / Scalar(mpz_class(1) << k);
    for_each_triangle_index(q.degree(), [&](int i, int j) { q.at(i, j) += gap * t.up; });
    // The pair check itself, as validate_patches runs it for overlapping boxes.
    const PairCheckOptions options{4, 20000};
    const PairCheck c = check_pair(t.p, q, SharedBoundary{}, options);
    RC_ASSERT(c.verdict != Validity::Invalid);
    RC_ASSERT(check_pair(t.p, reverse(q), SharedBoundary{}, options).verdict == c.verdict);
    RC_TAG(k <= 6 ? "gap 2^-1..2^-6" : k <= 12 ? "gap 2^-7..2^-12" : "gap 2^-13..2^-20");
    RC_TAG(c.verdict == Validity::Valid ? "decided: valid" : "inconclusive");
  }));
}

TEST_CASE("the report does not depend on the number of threads") {
  CHECK(rc::check("a touching pair and two random triangles, on 1 and on 4 threads", [] {
    const gen::TouchingPair a = *gen::touching_pair();
    const auto other = [] { return *gen::graph_triangle(1, 3, {rational(1, 8), rational(1, 2)}); };
    std::vector<BezierTriangle> nets{a.p, a.q, other(), other()};
    int n = 0;
    for (const BezierTriangle& t : nets) n = std::max(n, t.degree());
    for (BezierTriangle& t : nets) t = elevate_to(t, n);
    const PatchMesh mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
    const Validation one = validate_patches(nets, mesh, ValidationOptions{3, 1, nullptr});
    const Validation four = validate_patches(nets, mesh, ValidationOptions{3, 4, nullptr});
    RC_ASSERT(one.verdict == Validity::Invalid);  // the touching pair at least
    nets[1] = reverse(nets[1]);  // the touching pair with q reversed: the same verdict
    RC_ASSERT(validate_patches(nets, build_patch_mesh(nets, LensPolicy::AllowLenses),
                               ValidationOptions{3, 1, nullptr})
                  .verdict == one.verdict);
    RC_ASSERT(one.verdict == four.verdict);
    RC_ASSERT(one.pairs_checked == four.pairs_checked);
    RC_ASSERT(one.problems.size() == four.problems.size());
    for (std::size_t k = 0; k < one.problems.size(); ++k) {
      RC_ASSERT(one.problems[k].patches == four.problems[k].patches);
      RC_ASSERT(one.problems[k].location == four.problems[k].location);
    }
  }));
}

TEST_CASE("edges leaving a shared corner in the same direction are found, exactly") {
  // p: the unit triangle in z = 0; q: its edge 0 leaves the origin along +x and curves up.
  const BezierTriangle p(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  BezierTriangle q(
      2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 2), Vec3(0, rational(-1, 2), rational(1, 2)),
          Vec3(1, rational(-1, 2), 1), Vec3(0, -1, 1)});
  CHECK(common_tangent_at_corner(p, 0, q, 0) == std::pair{0, 0});
  q.at(1, 0) = Vec3(1, rational(1, 1000), 0);  // a hair off the x-axis
  CHECK_FALSE(common_tangent_at_corner(p, 0, q, 0).has_value());
  q.at(1, 0) = Vec3(-1, 0, 0);  // opposite, not the same direction
  CHECK_FALSE(common_tangent_at_corner(p, 0, q, 0).has_value());
}

TEST_CASE("every intersection witness is a common point of the two patches") {
  CHECK(rc::check("random overlapping pairs: exact witnesses meet exactly, proven ones nearly", [] {
    const int n = *rc::gen::inRange(1, 4);
    const BezierTriangle p =
        elevate_to(*gen::graph_triangle(1, n, {rational(1, 4), rational(1, 2)}), n);
    BezierTriangle q = elevate_to(*gen::graph_triangle(1, n, {rational(1, 4), rational(1, 2)}), n);
    // Moved so that both pass through p(s, t) at random rational (s, t), (s', t'): they meet.
    const ParamPoint x{rational(*rc::gen::inRange(1, 4), 8), rational(*rc::gen::inRange(1, 4), 8)};
    const ParamPoint y{rational(*rc::gen::inRange(1, 4), 8), rational(*rc::gen::inRange(1, 4), 8)};
    const Vec3 move = evaluate(p, x) - evaluate(q, y);
    for_each_triangle_index(n, [&](int i, int j) { q.at(i, j) += move; });
    const Validation v = validate({p, q}, 4);
    RC_ASSERT(v.verdict == Validity::Invalid);
    RC_ASSERT(validate({p, reverse(q)}, 4).verdict == Validity::Invalid);  // either orientation
    for (const InputProblem& pr : v.problems) {
      if (pr.check != InputCheck::Intersection || pr.verdict != Validity::Invalid) continue;
      RC_TAG(pr.witness.exact ? "exact" : "proven within 2^-24");
      RC_ASSERT(pr.witness.point.has_value());
      if (pr.witness.parameters.size() != 2) {
        RC_ASSERT(pr.witness.exact);  // two flat pieces: the point itself is exact
        continue;
      }
      const Vec3 a = evaluate(p, pr.witness.parameters[0]),
                 b = evaluate(q, pr.witness.parameters[1]);
      if (pr.witness.exact) {
        RC_ASSERT(a == b);
        RC_ASSERT(a == *pr.witness.point);
      } else {
        const Vec3 d = a - b;
        const Scalar gap = abs(d.x) + abs(d.y) + abs(d.z);  // a value: RC_ASSERT keeps references
        RC_ASSERT(gap < rational(1, 1 << 16));
      }
    }
  }));
}

TEST_CASE("the corner normal is the whole normal net's corner coefficient, up to n^2") {
  CHECK(rc::check("all three corners of a random triangle and of its reverse", [] {
    const BezierTriangle p = *gen::bezier_triangle(1, 4);
    for (const BezierTriangle& t : {p, reverse(p)})
      for (int c = 0; c < 3; ++c) {
        const Vec3 net = normal_net(t).corners()[static_cast<std::size_t>(c)];
        RC_ASSERT(corner_normal(t, c) * Scalar(t.degree() * t.degree()) == net);
      }
  }));
}
