// SPDX-License-Identifier: AGPL-3.0-or-later
// The contact of two straight tetrahedra (Sec. 4.6) and the box search of the disjointness
// pass (reference/elements/tet_contact.h, box_pairs.h): hand-derived cases, then RapidCheck
// properties against the slow reference and the separating-axis test of tet_disjoint.h.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <iostream>
#include <map>

#include "generators/tet_generators.h"
#include "reference/elements/box_pairs.h"
#include "reference/elements/tet_contact.h"

using namespace bzg;

namespace {

Vec3 v(long x, long y, long z) {
  return Vec3(x, y, z);
}
Vec3 q(long x, long dx, long y, long dy, long z, long dz) {
  return Vec3(rational(x, dx), rational(y, dy), rational(z, dz));
}

// The unit tetrahedron {x, y, z >= 0, x + y + z <= 1}.
const StraightTet kUnit{v(0, 0, 0), v(1, 0, 0), v(0, 1, 0), v(0, 0, 1)};

StraightTet translated(const StraightTet& t, const Vec3& d) {
  return {t[0] + d, t[1] + d, t[2] + d, t[3] + d};
}

// Both verdicts, both orders.
void check_contact(const StraightTet& a, const StraightTet& b, TetContact expected) {
  CHECK(tet_contact(a, b) == expected);
  CHECK(tet_contact(b, a) == expected);
  CHECK(tet_contact_slow(a, b) == expected);
  CHECK(tet_contact_slow(b, a) == expected);
}

}  // namespace

TEST_CASE("tet_contact: a shared facet, fourth corners on opposite sides or the same side") {
  // The shared facet lies in x + y + z = 1. kUnit's fourth corner (0,0,0) has sum 0 < 1.
  // (1,1,1) has sum 3 > 1: A in x+y+z <= 1, B in x+y+z >= 1, A n B = the facet.
  check_contact(kUnit, {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(1, 1, 1)}, TetContact::SharedFace);
  // (1/4,1/4,1/4) has sum 3/4 < 1, the same side: both contain the points just below the
  // facet's centroid (1/3,1/3,1/3).
  check_contact(kUnit, {v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), q(1, 4, 1, 4, 1, 4)},
                TetContact::Overlap);
}

TEST_CASE("tet_contact: a shared edge, wedges apart or overlapping") {
  // Shared edge: the z-axis from (0,0,0) to (0,0,1). Seen along z, kUnit's wedge is the
  // quadrant between the rays (1,0) and (0,1).
  // B's wedge is spanned by (-1,-1) and (-2,-1) (angles 225 and about 207 degrees), disjoint
  // from the quadrant, so A n B lies on the z-axis: the edge. B's volume:
  // det((0,0,1), (-1,-1,0), (-2,-1,0)) = (-1)(-1) - (-1)(-2) = -1, not zero.
  check_contact(kUnit, {v(0, 0, 0), v(0, 0, 1), v(-1, -1, 0), v(-2, -1, 0)},
                TetContact::SharedFace);
  // B's wedge contains the ray (1,1) inside the quadrant: (e, e, 1/2) is in both for small e.
  // Volume det((0,0,1), (1,1,0), (-1,2,0)) = 1*2 - 1*(-1) = 3.
  check_contact(kUnit, {v(0, 0, 0), v(0, 0, 1), v(1, 1, 0), v(-1, 2, 0)}, TetContact::Overlap);
  // B's facet (0,0,0), (0,0,1), (1/2,0,0) lies inside kUnit's facet in y = 0 and B lies in
  // y <= 0: A n B is that half facet, more than the edge.
  check_contact(kUnit, {v(0, 0, 0), v(0, 0, 1), q(1, 2, 0, 1, 0, 1), v(0, -1, 0)},
                TetContact::Overlap);
}

TEST_CASE("tet_contact: a shared edge with a third corner of each coplanar, on opposite sides") {
  // kUnit lies in x >= 0, y >= 0; B = (0,0,0), (0,0,1), (-1,0,0), (0,-1,0) in x <= 0, y <= 0.
  // A n B lies in x = y = 0, the z-axis, whose part in A is the shared edge. The facet planes
  // x = 0 and y = 0 through the edge each hold a corner of both ((0,1,0), (0,-1,0) and
  // (1,0,0), (-1,0,0)), so no facet plane separates strictly; x + y = 0 does.
  // B's volume: det((0,0,1), (-1,0,0), (0,-1,0)) = (-1)(-1) - 0 = 1.
  check_contact(kUnit, {v(0, 0, 0), v(0, 0, 1), v(-1, 0, 0), v(0, -1, 0)}, TetContact::SharedFace);
}

TEST_CASE("tet_contact: a shared vertex") {
  // B = -kUnit: A in x + y + z >= 0, B in x + y + z <= 0, both touching the plane only in the
  // origin; A n B = {origin}. Every facet plane at the origin holds two corners of each.
  const StraightTet minus{v(0, 0, 0), v(-1, 0, 0), v(0, -1, 0), v(0, 0, -1)};
  check_contact(kUnit, minus, TetContact::SharedFace);
  // B's edge towards (1,1,1) enters A's interior: e (1,1,1) is in both for small e > 0.
  // B's volume: det((1,1,1), (-1,0,0), (0,-1,0)) = (1,1,1).(0,0,1) = 1.
  check_contact(kUnit, {v(0, 0, 0), v(1, 1, 1), v(-1, 0, 0), v(0, -1, 0)}, TetContact::Overlap);
  // B = (0,0,0), (-1,0,0), (0,-1,0), (1,1,-1) lies in z <= 0 and touches z = 0 in the
  // triangle (0,0,0), (-1,0,0), (0,-1,0), which meets A's facet in z = 0 (the quadrant
  // x, y >= 0 part) only in the origin. Volume det((-1,0,0), (0,-1,0), (1,1,-1)) = -1.
  check_contact(kUnit, {v(0, 0, 0), v(-1, 0, 0), v(0, -1, 0), v(1, 1, -1)}, TetContact::SharedFace);
}

TEST_CASE("tet_contact: a shared vertex, facets in one plane overlapping there") {
  // B = (0,0,0), (1,2,0), (2,1,0), (0,0,-1) lies in z <= 0; its facet in z = 0 spans the rays
  // (1,2) and (2,1), inside kUnit's quadrant x, y >= 0 there: the two facets share the small
  // triangle near the origin between those rays, a 2-D intersection. B's volume:
  // det((1,2,0), (2,1,0), (0,0,-1)) = -(1 - 4) = 3.
  check_contact(kUnit, {v(0, 0, 0), v(1, 2, 0), v(2, 1, 0), v(0, 0, -1)}, TetContact::Overlap);
  // B's edge (0,0,0)-(1,1,0) runs inside kUnit's facet in z = 0, B's facet (0,0,0), (-1,0,0),
  // (1,1,0) lies in z = 0 too, and B lies in z <= 0: A n B holds the segment to (1/2,1/2,0).
  // B's volume: det((-1,0,0), (1,1,0), (0,0,-1)) = -((-1)(1) - 0) = 1.
  check_contact(kUnit, {v(0, 0, 0), v(-1, 0, 0), v(1, 1, 0), v(0, 0, -1)}, TetContact::Overlap);
}

TEST_CASE("tet_contact: a vertex of one on a facet or an edge of the other") {
  // kUnit + (1/3,1/3,1/3): corner sums 1, 2, 2, 2, so it lies in x + y + z >= 1 and touches
  // that plane only in (1/3,1/3,1/3), inside kUnit's facet x + y + z = 1: one point, no shared
  // corner.
  check_contact(kUnit, translated(kUnit, q(1, 3, 1, 3, 1, 3)), TetContact::Overlap);
  // kUnit + (1/2,1/2,0) lies in x + y >= 1; kUnit meets x + y >= 1 only in its edge from
  // (1,0,0) to (0,1,0) (z = 0), and B's corners with x + y = 1 are (1/2,1/2,0) and
  // (1/2,1/2,1): A n B = {(1/2,1/2,0)}, the midpoint of A's edge.
  check_contact(kUnit, translated(kUnit, q(1, 2, 1, 2, 0, 1)), TetContact::Overlap);
}

TEST_CASE("tet_contact: disjoint, by the boxes or by a slanted plane") {
  // x in [0,1] and [2,3].
  check_contact(kUnit, translated(kUnit, v(2, 0, 0)), TetContact::Apart);
  // kUnit + (2/3,2/3,2/3) lies in x + y + z >= 2, kUnit in x + y + z <= 1; their boxes
  // [0,1]^3 and [2/3,5/3]^3 overlap.
  const StraightTet b = translated(kUnit, q(2, 3, 2, 3, 2, 3));
  check_contact(kUnit, b, TetContact::Apart);
  CHECK(tet_contact_decision(kUnit, b).branch == ContactBranch::AxisApart);
}

TEST_CASE("tet_contact: touching along part of a facet, no shared corner") {
  // B = (1/4,1/4,0), (5/4,1/4,0), (1/4,5/4,0), (1/4,1/4,-1) lies in z <= 0 and has a facet in
  // z = 0 that overlaps kUnit's facet there in a polygon (it contains (1/3,1/3,0), inside
  // both triangles): a 2-D intersection with no corner in common.
  check_contact(
      kUnit, {q(1, 4, 1, 4, 0, 1), q(5, 4, 1, 4, 0, 1), q(1, 4, 5, 4, 0, 1), q(1, 4, 1, 4, -1, 1)},
      TetContact::Overlap);
}

TEST_CASE("tet_contact: identical tetrahedra overlap, in any corner order") {
  check_contact(kUnit, kUnit, TetContact::Overlap);
  check_contact(kUnit, {kUnit[2], kUnit[0], kUnit[3], kUnit[1]}, TetContact::Overlap);
}

TEST_CASE("tet_contact: a flat tetrahedron is refused") {
  const StraightTet flat{v(0, 0, 0), v(1, 0, 0), v(0, 1, 0), v(1, 1, 0)};
  CHECK_THROWS_AS(tet_contact(kUnit, flat), std::invalid_argument);
  CHECK_THROWS_AS(tet_contact_slow(flat, kUnit), std::invalid_argument);
}

TEST_CASE("touching_box_pairs: closed boxes, touching in a corner counts") {
  // Box 0 = [0,1]^3; box 1 = [1,2]^3 touches it in the corner (1,1,1); box 2 = [2,3] x [0,1]^2
  // touches box 1 along an edge (x = 2, y = z = 1) and misses box 0 (x 1 < 2).
  const std::vector<BoundingBox> boxes{
      {v(0, 0, 0), v(1, 1, 1)}, {v(1, 1, 1), v(2, 2, 2)}, {v(2, 0, 0), v(3, 1, 1)}};
  const std::vector<std::array<std::size_t, 2>> expected{{0, 1}, {1, 2}};
  CHECK(touching_box_pairs(boxes) == expected);
  CHECK(tet_box(kUnit).min == v(0, 0, 0));
  CHECK(tet_box(kUnit).max == v(1, 1, 1));
}

namespace {

// t scaled by f about its centroid.
StraightTet scaled(const StraightTet& t, const Scalar& f) {
  const Vec3 c = rational(1, 4) * (t[0] + t[1] + t[2] + t[3]);
  StraightTet out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = c + f * (t[i] - c);
  return out;
}

void print_counts(const std::string& title, const std::map<std::string, int>& counts) {
  std::cout << title << ":";
  for (const auto& [name, n] : counts) std::cout << " [" << name << "]: " << n;
  std::cout << "\n";
}

}  // namespace

// Rare branches (coplanar contacts at a shared vertex, touching without shared corners) need
// more than 100 draws, so each case checks a batch of pairs.
constexpr std::size_t kBatch = 10;

std::vector<gen::TetPair> pair_batch() {
  return *rc::gen::container<std::vector<gen::TetPair>>(kBatch, gen::tet_pair());
}

TEST_CASE("tet_contact: the fast path agrees with the slow reference") {
  std::map<std::string, int> branches, verdicts;
  CHECK(rc::check("tet_contact == tet_contact_slow, both orders", [&] {
    for (const gen::TetPair& p : pair_batch()) {
      const ContactDecision d = tet_contact_decision(p.a, p.b);
      ++branches[to_string(d.branch) + " " + to_string(d.contact)];
      ++verdicts["|S|=" + std::to_string(shared_corner_count(p.a, p.b)) + " " +
                 to_string(d.contact) + " (" + p.mode + ")"];
      RC_ASSERT(d.contact == tet_contact_slow(p.a, p.b));
      RC_ASSERT(tet_contact(p.b, p.a) == d.contact);
      RC_ASSERT(tet_contact_slow(p.b, p.a) == d.contact);
    }
  }));
  print_counts("tet_contact branches", branches);
  print_counts("tet_contact verdicts", verdicts);
}

TEST_CASE("tet_contact: invariant under corner order, rotation and translation") {
  CHECK(rc::check("same verdict after shuffling and an exact rigid motion", [] {
    for (const gen::TetPair& p : pair_batch()) {
      const auto rot = *gen::cayley_rotation();
      const Vec3 shift = *gen::small_vec3();
      const StraightTet a = *gen::shuffled(gen::moved(p.a, rot, shift));
      const StraightTet b = *gen::shuffled(gen::moved(p.b, rot, shift));
      const TetContact c = tet_contact(p.a, p.b);
      RC_ASSERT(tet_contact(a, b) == c);
      RC_ASSERT(tet_contact_slow(a, b) == c);
    }
  }));
}

// The verdict against interiors_disjoint (separating axes, tet_disjoint.h); counts the case.
void check_against_interiors(const gen::TetPair& p, std::map<std::string, int>& counts) {
  const TetContact c = tet_contact(p.a, p.b);
  const bool disjoint = interiors_disjoint(p.a, p.b);
  if (c != TetContact::Overlap) {
    RC_ASSERT(disjoint);
    ++counts[to_string(c)];
  } else if (!disjoint) {
    ++counts["overlap, interiors meet"];
  } else if (shared_corner_count(p.a, p.b) != 0) {
    ++counts["overlap, shared corners, interiors disjoint"];
  } else {
    // Closed sets that touch: b enlarged about its centroid (an interior point) holds the
    // touching point in its interior, so the interiors of a and the enlarged b meet, for any
    // factor > 1.
    ++counts["overlap, touching"];
    RC_ASSERT(!interiors_disjoint(p.a, scaled(p.b, rational(65, 64))));
  }
}

TEST_CASE("tet_contact: against the separating axes of interiors_disjoint") {
  std::map<std::string, int> counts;
  CHECK(
      rc::check("Apart, SharedFace: interiors disjoint; Overlap, no shared corner, interiors "
                "disjoint: touching",
                [&] {
                  for (const gen::TetPair& p : pair_batch()) check_against_interiors(p, counts);
                }));
  print_counts("interiors_disjoint cases", counts);
}

TEST_CASE("tet_contact: a tetrahedron and its point mirror through a corner, edge or facet point") {
  // b = 2p - a. Its cone at p is minus a's (K_b = -K_a), so the two meet near p only in p's
  // face. Through a corner c: S = {c}; the plane through c parallel to the opposite facet
  // has a's other corners strictly on one side and b's strictly on the other: A n B = {c},
  // SharedFace. Through an edge's midpoint: b's corners 2m - a0 = a1 and 2m - a1 = a0, S is the
  // edge, and seen along it b's wedge is minus a's, disjoint from it (the wedge has an angle
  // below 180 degrees): SharedFace. Through another point inside an edge (weights w : w + 1)
  // or a point inside a facet, no corner of b equals one of a (2p - ai = aj would make p a
  // corner or an edge midpoint), a and b lie on opposite closed sides of a facet plane of a
  // through p and meet in p: Overlap, with disjoint interiors.
  std::map<std::string, int> counts;
  CHECK(rc::check(
      "corner, edge midpoint: SharedFace; edge or facet point: Overlap, touching",
      [&](const gen::MirrorPair& m) {
        const auto& [a, b, mode] = m.pair;
        const ContactDecision d = tet_contact_decision(a, b);
        ++counts[m.where + " " + to_string(d.branch)];
        const bool shared = m.where == "corner" || m.where == "edge-midpoint";
        RC_ASSERT(shared_corner_count(a, b) == (m.where == "corner" ? 1 : shared ? 2 : 0));
        const TetContact expected = shared ? TetContact::SharedFace : TetContact::Overlap;
        RC_ASSERT(d.contact == expected);
        RC_ASSERT(tet_contact_slow(a, b) == expected);
        RC_ASSERT(interiors_disjoint(a, b));
      }));
  print_counts("mirror pairs", counts);
}

TEST_CASE("touching_box_pairs: the same pairs as all pairs, on boxes with many equal coordinates") {
  std::map<std::string, int> counts;
  CHECK(rc::check("sweep == brute force", [&] {
    // Integer coordinates 0..4 (dense: touching faces, edges and corners are common) or 0..20.
    const auto n = *rc::gen::inRange<std::size_t>(0, 40);
    const int top = *rc::gen::elementOf(std::vector<int>{4, 20});
    std::vector<BoundingBox> boxes;
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = [&] { return *rc::gen::inRange(0, top + 1); };
      const auto lo_hi = [&] {
        const int p = c(), q = c();
        return std::pair{Scalar(std::min(p, q)), Scalar(std::max(p, q))};
      };
      const auto [x0, x1] = lo_hi();
      const auto [y0, y1] = lo_hi();
      const auto [z0, z1] = lo_hi();
      boxes.push_back({Vec3(x0, y0, z0), Vec3(x1, y1, z1)});
    }
    std::vector<std::array<std::size_t, 2>> brute;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const BoundingBox &a = boxes[i], &b = boxes[j];
        if (a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
            a.min.z <= b.max.z && b.min.z <= a.max.z)
          brute.push_back({i, j});
      }
    counts["pairs"] += static_cast<int>(brute.size());
    counts["all pairs"] += static_cast<int>(n < 2 ? 0 : n * (n - 1) / 2);
    RC_ASSERT(touching_box_pairs(boxes) == brute);
  }));
  print_counts("box pairs", counts);
}

TEST_CASE("overlapping_pairs: the Overlap pairs of all pairs by the slow reference") {
  std::map<std::string, int> counts;
  CHECK(rc::check("overlapping_pairs == brute force with tet_contact_slow", [&] {
    // A few generated pairs and their partners' partners: shared corners across pairs too.
    std::vector<StraightTet> tets;
    for (const gen::TetPair& p : *rc::gen::container<std::vector<gen::TetPair>>(
             *rc::gen::inRange<std::size_t>(1, 5), gen::tet_pair())) {
      tets.push_back(p.a);
      tets.push_back(p.b);
    }
    std::vector<std::array<std::size_t, 2>> brute;
    for (std::size_t i = 0; i < tets.size(); ++i)
      for (std::size_t j = i + 1; j < tets.size(); ++j)
        if (tet_contact_slow(tets[i], tets[j]) == TetContact::Overlap) brute.push_back({i, j});
    std::vector<std::array<std::size_t, 2>> found;
    for (const ContactPair& c : overlapping_pairs(tets)) {
      RC_ASSERT(c.contact == TetContact::Overlap);
      found.push_back({c.first, c.second});
    }
    counts["overlapping"] += static_cast<int>(found.size());
    counts["all pairs"] += static_cast<int>(tets.size() * (tets.size() - 1) / 2);
    RC_ASSERT(found == brute);
  }));
  print_counts("overlapping pairs", counts);
}
