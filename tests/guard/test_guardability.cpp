// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/guard_generators.h"
#include "reference/guard/guard_region.h"
#include "reference/guard/guardability.h"
#include "reference/guard/primitive_direction.h"
#include "reference/guard/support_witness.h"

using namespace bzg;

namespace {

const std::vector<Scalar> kBumps{rational(1, 16), rational(1, 4), Scalar(1)};

bool face_element_possible(const BezierTriangle& t) { return tangent_planes(t).has_value(); }

BezierTriangle quadratic(const std::array<Vec3, 6>& p) { return BezierTriangle(2, {p.begin(), p.end()}); }

}  // namespace

TEST_CASE("a flat linear triangle is guardable in every sense") {
  const BezierTriangle t(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  CHECK(is_guardable(t));
  CHECK(is_orthogonally_guardable(t));
  CHECK(orthogonally_guardable_rotations(t) == std::array<bool, 3>{true, true, true});
  CHECK(is_strongly_guardable(t));
}

TEST_CASE("overlapping blue and red cones: no separating plane") {
  // The red vector p_11 - p_10 = (1, 0, 0) is also a blue vector.
  const auto t = quadratic({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 1), Vec3(0, 1, 0),
                            Vec3(2, 0, 0), Vec3(0, 2, 0)});
  CHECK_FALSE(is_guardable(t));
  CHECK_FALSE(is_orthogonally_guardable(t));
}

TEST_CASE("blue and red vectors summing to zero: no supporting plane") {
  // Gamma^0_00 = (1, 0, 0), Gamma^0_10 = (-1, 1, 1) and Gamma^1_00 = (0, -1, -1) add up to 0.
  const auto t = quadratic({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1), Vec3(0, -1, -1),
                            Vec3(1, -1, 0), Vec3(1, -2, -1)});
  CHECK_FALSE(guard_planes(t).has_value());
  CHECK_FALSE(is_orthogonally_guardable(t));
}

// The next two nets were found by an exhaustive search over small integer perturbations of a
// quadratic lattice triangle; the assertions are the facts that make them test cases.
TEST_CASE("guardable, but not with planes orthogonal to the base plane") {
  const auto t = quadratic({Vec3(0, 0, -2), Vec3(4, -1, 2), Vec3(4, 0, -1), Vec3(2, 2, 2),
                            Vec3(3, 1, -2), Vec3(0, 4, 1)});
  CHECK(is_guardable(t));
  CHECK_FALSE(is_orthogonally_guardable(t));
}

TEST_CASE("a triangle orthogonally guardable in exactly one rotation") {
  const auto t = quadratic({Vec3(0, 0, 0), Vec3(2, 1, -1), Vec3(4, 0, -1), Vec3(0, 4, -1),
                            Vec3(1, 4, -1), Vec3(0, 4, 1)});
  CHECK(orthogonally_guardable_rotations(t) == std::array<bool, 3>{true, false, false});
  CHECK(is_orthogonally_guardable(t));
  CHECK_FALSE(is_strongly_guardable(t));
  CHECK(face_element_possible(t));
}

TEST_CASE("orthogonal guardability = four tangent planes that support the base normal") {
  CHECK(rc::check("Sec. 4.1.1: T++, T--, T-+, T+- support n iff orthogonally guardable",
                  [] {
                    const BezierTriangle t = *gen::graph_triangle(1, 5, kBumps);
                    const Vec3 n = base_normal(t);
                    const auto planes = tangent_planes(t);
                    bool all_support = planes.has_value();
                    if (planes)
                      for (const Vec3& m : planes->normals()) all_support = all_support && dot(m, n) > 0;
                    RC_TAG(is_orthogonally_guardable(t) ? "orthogonally guardable" : "not");
                    RC_ASSERT(all_support == is_orthogonally_guardable(t));
                  }));
}

TEST_CASE("guardability does not depend on the side: reversal keeps it") {
  CHECK(rc::check("Def. 3-5 are invariant under reverse", [] {
    const BezierTriangle t = *gen::graph_triangle(1, 5, kBumps);
    RC_ASSERT(is_guardable(t) == is_guardable(reverse(t)));
    RC_ASSERT(is_orthogonally_guardable(t) == is_orthogonally_guardable(reverse(t)));
    RC_ASSERT(is_strongly_guardable(t) == is_strongly_guardable(reverse(t)));
  }));
}

namespace {

// The same triangle with every control point moved by k / (2^45 + 1), |k| <= 3: coordinates
// whose primitive integer directions exceed 2^40, so tangent_planes takes its GMP path.
BezierTriangle with_large_coordinates(const BezierTriangle& t) {
  const mpz_class den = (mpz_class(1) << 45) + 1;
  const auto tiny = [&] {
    Scalar q(mpz_class(*rc::gen::inRange(-3, 4)), den);
    q.canonicalize();
    return q;
  };
  std::vector<Vec3> points;
  for (const Vec3& p : t.points()) points.push_back(p + Vec3(tiny(), tiny(), tiny()));
  return BezierTriangle(t.degree(), points);
}

bool same_planes(const std::optional<TangentPlanes>& a, const std::optional<TangentPlanes>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || a->normals() == b->normals();
}

}  // namespace

TEST_CASE("primitive_direction: the primitive integer vector on the ray") {
  // 9 (2/3, -4/9, 0) = (6, -4, 0), whose coordinates have gcd 2.
  CHECK(primitive_direction(Vec3(rational(2, 3), rational(-4, 9), Scalar(0))) ==
        PrimitiveDirection{3, -2, 0});
  CHECK(primitive_direction(Vec3(Scalar(0), Scalar(0), rational(-5, 7))) ==
        PrimitiveDirection{0, 0, -1});
  CHECK(primitive_direction(Vec3{}) == PrimitiveDirection{});
}

TEST_CASE("tangent_planes finds the normals of the search over all pairs, exactly") {
  // The hand-made nets above, among them cones that admit no tangent plane of some kind.
  for (const auto& t : {quadratic({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 1), Vec3(0, 1, 0),
                                   Vec3(2, 0, 0), Vec3(0, 2, 0)}),
                        quadratic({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1), Vec3(0, -1, -1),
                                   Vec3(1, -1, 0), Vec3(1, -2, -1)}),
                        quadratic({Vec3(0, 0, -2), Vec3(4, -1, 2), Vec3(4, 0, -1), Vec3(2, 2, 2),
                                   Vec3(3, 1, -2), Vec3(0, 4, 1)})})
    for (int r = 0; r < 3; ++r)
      CHECK(same_planes(tangent_planes(rotated(t, r)), tangent_planes_all_pairs(rotated(t, r))));
  CHECK(rc::check("the fast search (rays, integer signs) = tangent_planes_all_pairs", [] {
    const int kind = *rc::gen::inRange(0, 3);
    BezierTriangle t =
        kind == 0 ? *gen::graph_triangle(1, 6, kBumps) : *gen::curved_triangle(1, 6, kBumps);
    if (kind == 2) t = with_large_coordinates(t);
    const auto fast = tangent_planes(t);
    RC_TAG(kind == 0   ? "graph (repeated rays)"
           : kind == 1 ? "curved"
                       : "large coordinates (GMP path)",
           fast ? "four planes" : "none");
    RC_ASSERT(same_planes(fast, tangent_planes_all_pairs(t)));
    const BezierTriangle r = rotated(t, 1);
    RC_ASSERT(same_planes(tangent_planes(r), tangent_planes_all_pairs(r)));
  }));
}

TEST_CASE("quick witnesses: is_guardable and is_orthogonally_guardable = the exact searches") {
  CHECK(rc::check("float-proposed, exactly checked witnesses change no answer", [] {
    const int kind = *rc::gen::inRange(0, 3);
    BezierTriangle t = kind == 0 ? *gen::graph_triangle(1, 6, kBumps) : *gen::curved_triangle(1, 6, kBumps);
    if (kind == 2) t = with_large_coordinates(t);
    const bool guardable = guard_planes(t).has_value();
    const bool orthogonal = orthogonal_guard_planes(t).has_value();
    RC_TAG(kind == 0 ? "graph" : kind == 1 ? "curved" : "large coordinates", guardable ? "guardable" : "not",
           orthogonal ? "orthogonally" : "not orthogonally");
    RC_ASSERT(is_guardable(t) == guardable);
    RC_ASSERT(is_orthogonally_guardable(t) == orthogonal);
  }));
  // (1, 0, 0), (0, 1, 0), (-1, -1, 0) sum to 0: no open half-space holds all three; any two
  // of them with (0, 0, 1) are linearly independent, so some m is positive on all three.
  CHECK_FALSE(quick_support_witness({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, -1, 0)}).has_value());
  CHECK(quick_support_witness({Vec3(1, 0, 0), Vec3(-1, -1, 0), Vec3(0, 0, 1)}).has_value());
  // Witnesses orthogonal to n = (0, 0, 1): m . (0, 0, 1) > 0 is impossible then.
  CHECK_FALSE(quick_support_witness({Vec3(0, 0, 1)}, Vec3(0, 0, 1)).has_value());
  const auto m = quick_support_witness({Vec3(1, 0, 5), Vec3(1, 1, -5)}, Vec3(0, 0, 1));
  REQUIRE(m.has_value());
  CHECK(m->z == 0);
}
