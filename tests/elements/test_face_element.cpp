// SPDX-License-Identifier: AGPL-3.0-or-later
// Face elements (Sec. 4.2, Algorithm 2) and the lemmas about them, with the certifier as the
// regularity oracle.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <iostream>
#include <map>

#include "generators/guard_generators.h"
#include "reference/core/subdivision.h"
#include "reference/elements/face_element.h"
#include "reference/guard/guardability.h"
#include "tests/support/certify_oracle.h"

using namespace bzg;
using certify::Verdict;

namespace {

const std::vector<Scalar> kBumps{rational(1, 16), rational(1, 4), Scalar(1)};

// A triangle with the property `holds`, built directly: a curved, rotated triangle (control
// points moved off the lattice in all three directions, so the cones are general 3-D cones)
// usually has it; if the draw does not, its 1:4 piece `piece` is taken, level by level
// (Lemma 9 says this ends).
template <class Property>
BezierTriangle triangle_with(Property holds, std::size_t piece) {
  BezierTriangle t = *gen::curved_triangle(1, 6, {rational(1, 16), rational(1, 8), rational(1, 4)});
  for (int level = 0; level < 6 && !holds(t); ++level) t = split_1to4(whole_patch(0, t))[piece].net;
  RC_ASSERT(holds(t));
  return t;
}

std::string rotations_key(const std::vector<int>& r) {
  std::string s = "{";
  for (int x : r) s += std::to_string(x);
  return s + "}";
}

BezierTriangle orthogonally_guardable_triangle() {
  return triangle_with([](const BezierTriangle& t) { return is_orthogonally_guardable(t); }, 0);
}

BezierTriangle strongly_guardable_triangle() {
  return triangle_with([](const BezierTriangle& t) { return is_strongly_guardable(t); }, 3);
}

bool guardable_in_some_rotation(const BezierTriangle& t) {
  return is_guardable(t) || is_guardable(rotated(t, 1)) || is_guardable(rotated(t, 2));
}

}  // namespace

TEST_CASE("Lemma 1: G_P is non-empty and lines along n meet its boundary once") {
  CHECK(rc::check("t* = max (c - m.y)/(m.n): above inside, below outside", [] {
    const BezierTriangle t = orthogonally_guardable_triangle();
    const auto region = guard_region(t, {0});
    RC_ASSERT(region.has_value());
    const Vec3 n = base_normal(t);
    for (const HalfSpace& h : *region) RC_ASSERT(dot(h.normal, n) > 0);
    const auto c = t.corners();
    const ParamPoint b = *gen::param_point();
    const Vec3 y = (1 - b.u - b.v) * c[0] + b.u * c[1] + b.v * c[2] + *gen::small_vec3();
    std::optional<Scalar> t_star;
    for (const HalfSpace& h : *region) {
      const Scalar ti = (h.offset - dot(h.normal, y)) / dot(h.normal, n);
      if (!t_star || ti > *t_star) t_star = ti;
    }
    const Scalar delta = rational(1, *rc::gen::inRange(1, 1000));
    RC_ASSERT(in_region(*region, y + (*t_star + delta) * n));
    RC_ASSERT(in_region(*region, y + *t_star * n));
    RC_ASSERT(!in_region(*region, y + (*t_star - delta) * n));
  }));
}

TEST_CASE("Lemma 2: the face element is regular and its base is P exactly") {
  std::map<std::string, int> branches;
  CHECK(rc::check("certifier: Regular; base(H) = P; both sides", [&] {
    const BezierTriangle t = orthogonally_guardable_triangle();
    for (const BezierTriangle& side : {t, reverse(t)}) {
      const auto h = face_element(side, {0});
      if (!h) {  // reverse(t) may be orthogonally guardable only in another rotation
        RC_ASSERT(side != t);
        ++branches["reverse not guardable in rotation 0"];
        continue;
      }
      RC_ASSERT(h->kind == ElementKind::Face);
      RC_ASSERT(base(h->net) == side);
      RC_ASSERT(test::certified_verdict(h->net) == Verdict::Regular);
      RC_ASSERT(in_region(h->steps.region, h->steps.tip));
      RC_ASSERT(h->steps.layer_fraction * 2 == h->steps.exit_fraction);
      if (side.degree() > 1)
        RC_ASSERT(layer(h->net, 1).at(0, 0) ==
                  h->tip() + h->steps.layer_fraction * (side.at(0, 0) - h->tip()));
      ++branches[h->steps.used_center_line ? "center line L_c" : "lowest point x"];
    }
  }));
  std::cout << "Lemma 2 branches:";
  for (const auto& [b, count] : branches) std::cout << " [" << b << "]: " << count;
  std::cout << "\n";
  CHECK(branches["center line L_c"] > 0);
  CHECK(branches["lowest point x"] > 0);
}

TEST_CASE("Lemma 2 for mu in {0.1, 1, 3} (Fig. 20's parameter)") {
  CHECK(rc::check("regular for every mu", [] {
    const BezierTriangle t = orthogonally_guardable_triangle();
    for (const Scalar& mu : {rational(1, 10), Scalar(1), Scalar(3)}) {
      const auto h = face_element(t, {0}, FaceElementOptions{mu});
      RC_ASSERT(h.has_value());
      RC_ASSERT(test::certified_verdict(h->net) == Verdict::Regular);
    }
  }));
}

TEST_CASE("Lemma 3: the two side facets through p_000 are guardable") {
  CHECK(rc::check("side facets {p_0jk}, {p_i0k} satisfy Def. 3", [] {
    const BezierTriangle t = orthogonally_guardable_triangle();
    const auto h = face_element(t, {0});
    RC_ASSERT(h.has_value());
    // Facets 0 (c0, c1, tip) and 2 (c2, c0, tip) contain p_000 = c0; rotated so that c0 is
    // their origin they are Lemma 3's facets (with blue and red swapped for facet 0, which
    // Def. 3 does not see).
    const auto facets = side_facets(h->net);
    RC_ASSERT(is_guardable(facets[0]));
    RC_ASSERT(is_guardable(rotated(facets[2], 1)));
    RC_ASSERT(h->facets[0].guardable());
    RC_ASSERT(h->facets[2].guardable());
  }));
}

TEST_CASE("Lemma 4: with two orientations all three side facets are guardable") {
  std::map<std::string, int> pairs;
  CHECK(rc::check("strongly guardable: regular, and every side facet guardable", [&] {
    const BezierTriangle t = strongly_guardable_triangle();
    const auto h = strong_face_element(t);
    RC_ASSERT(h.has_value());
    RC_ASSERT(h->rotations.size() == 2u);
    RC_ASSERT(h->steps.region.size() == 8u);
    RC_ASSERT(base(h->net) == t);
    RC_ASSERT(test::certified_verdict(h->net) == Verdict::Regular);
    for (const BezierTriangle& f : side_facets(h->net)) RC_ASSERT(guardable_in_some_rotation(f));
    for (const FacetGuard& g : h->facets) RC_ASSERT(g.guardable());
    ++pairs[rotations_key(h->rotations)];
    ++pairs[h->steps.used_center_line ? "center line" : "lowest point"];
  }));
  std::cout << "Lemma 4 branches:";
  for (const auto& [p, count] : pairs) std::cout << " " << p << ": " << count;
  std::cout << "\n";
  CHECK(pairs["{01}"] > 0);
}

TEST_CASE("Lemma 4 in the rotation pairs {0,2} and {1,2}") {
  // strong_face_element takes the first two orthogonally guardable rotations, so {0,1}
  // dominates; here each pair is built directly on triangles orthogonally guardable in all
  // three rotations, and every one must be regular with all side facets guardable.
  std::map<std::string, int> pairs;
  CHECK(rc::check("regular, all facets guardable, for every pair", [&] {
    const BezierTriangle t = triangle_with(
        [](const BezierTriangle& x) {
          const auto ok = orthogonally_guardable_rotations(x);
          return ok[0] && ok[1] && ok[2];
        },
        0);
    for (const std::vector<int>& pair : {std::vector<int>{0, 2}, std::vector<int>{1, 2}}) {
      const auto h = face_element(t, pair);
      RC_ASSERT(h.has_value());
      RC_ASSERT(base(h->net) == t);
      RC_ASSERT(test::certified_verdict(h->net) == Verdict::Regular);
      for (const FacetGuard& g : h->facets) RC_ASSERT(g.guardable());
      ++pairs[rotations_key(h->rotations)];
    }
  }));
  std::cout << "Lemma 4 pairs:";
  for (const auto& [p, count] : pairs) std::cout << " " << p << ": " << count;
  std::cout << "\n";
  CHECK(pairs["{02}"] > 0);
  CHECK(pairs["{12}"] > 0);
}

TEST_CASE("face_element refuses an empty guard region and mu <= 0") {
  const BezierTriangle t(2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0),
                             Vec3(1, 1, 1), Vec3(0, 2, 0)});
  CHECK_FALSE(face_element(t, {}).has_value());
  CHECK_THROWS_AS(face_element(t, {0}, FaceElementOptions{0}), std::invalid_argument);
  CHECK_THROWS_AS(face_element(t, {0}, FaceElementOptions{-1}), std::invalid_argument);
}

TEST_CASE("side facets: keyed by base edge, edge 0 on it, normal pointing out") {
  // The linear tetrahedron (0, e_x, e_y, e_z) of degree 2: facet e's normal must point away
  // from the base corner it does not contain.
  const BezierTriangle base_net(2, {Vec3(0, 0, 0), Vec3(rational(1, 2), 0, 0), Vec3(1, 0, 0),
                                    Vec3(0, rational(1, 2), 0), Vec3(rational(1, 2), rational(1, 2), 0),
                                    Vec3(0, 1, 0)});
  const BezierTet h = place_layers(base_net, Vec3(0, 0, 1), rational(1, 2));
  const std::array<Vec3, 3> c{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  for (int e = 0; e < 3; ++e) {
    const BezierTriangle f = side_facet(h, e);
    const auto fc = f.corners();
    CHECK(fc[0] == c[static_cast<std::size_t>(e)]);
    CHECK(fc[1] == c[static_cast<std::size_t>((e + 1) % 3)]);
    CHECK(fc[2] == Vec3(0, 0, 1));
    CHECK(edge_control_points(f, 0) == edge_control_points(base_net, e));
    const Vec3 normal = base_normal(f);
    CHECK(dot(normal, c[static_cast<std::size_t>((e + 2) % 3)] - fc[0]) < 0);
  }
}

TEST_CASE("a planar triangle: G_P is a half-space, x on L_c, tip at a height set by the area") {
  const BezierTriangle t(2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0),
                             Vec3(1, 1, 0), Vec3(0, 2, 0)});
  const auto h = face_element(t, {0});
  REQUIRE(h);
  CHECK(h->steps.used_center_line);
  CHECK(h->steps.x == Vec3(rational(2, 3), rational(2, 3), 0));
  CHECK(h->steps.tip == Vec3(rational(2, 3), rational(2, 3), 2));  // n = (0, 0, 4), mu = 1
  CHECK(test::certified_verdict(h->net) == Verdict::Regular);
}

TEST_CASE("not orthogonally guardable: no face element") {
  const BezierTriangle t(2, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 1), Vec3(0, 1, 0),
                             Vec3(2, 0, 0), Vec3(0, 2, 0)});
  CHECK_FALSE(face_element(t, {0}).has_value());
  CHECK_FALSE(strong_face_element(t).has_value());
}

TEST_CASE("Lemma 9, measured: regular triangles become strongly guardable under 1:4 splits") {
  // Random regular triangles (graphs with bumps up to their own size), split 1:4 level by
  // level until every piece is strongly guardable.
  constexpr int kMaxLevel = 4;
  std::map<int, int> levels;
  CHECK(rc::check("every piece strongly guardable within 4 levels", [&] {
    const BezierTriangle t = *gen::graph_triangle(2, 4, kBumps);
    std::vector<SubPatch> pieces{whole_patch(0, t)};
    int level = 0;
    const auto all_strong = [&] {
      for (const SubPatch& s : pieces)
        if (!is_strongly_guardable(s.net)) return false;
      return true;
    };
    while (!all_strong() && level < kMaxLevel) {
      std::vector<SubPatch> next;
      for (const SubPatch& s : pieces)
        for (const SubPatch& c : split_1to4(s)) next.push_back(c);
      pieces = std::move(next);
      ++level;
    }
    RC_ASSERT(all_strong());
    ++levels[level];
  }));
  std::cout << "Lemma 9: levels of 1:4 subdivision until strongly guardable:";
  for (const auto& [level, count] : levels) std::cout << " " << level << ":" << count;
  std::cout << "\n";
}
