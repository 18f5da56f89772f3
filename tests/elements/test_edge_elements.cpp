// SPDX-License-Identifier: AGPL-3.0-or-later
// Edge elements (Sec. 4.3, Algorithms 3 and 4) and Lemmas 5, 6 and 10 on fans of k = 1..4
// curved patches around one edge, with the certifier as the regularity oracle and exact
// checks of conformity, planarity and disjointness written here.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <iostream>
#include <map>

#include "generators/edge_generators.h"
#include "reference/core/subdivision.h"
#include "reference/elements/curved_layer.h"
#include "reference/elements/edge_sectors.h"
#include "reference/elements/planar_facet.h"
#include "reference/elements/tet_disjoint.h"
#include "tests/support/certify_oracle.h"

using namespace bzg;
using certify::Verdict;

namespace {

// a and b are the same triangle up to one of the six re-indexings.
bool same_facet(const BezierTriangle& a, const BezierTriangle& b) {
  for (int r = 0; r < 3; ++r)
    if (rotated(a, r) == b || rotated(reverse(a), r) == b) return true;
  return false;
}

// The edge of the fan's patch mesh with k uses (the shared one).
std::size_t shared_edge(const PatchMesh& mesh, std::size_t k) {
  for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    if (mesh.edges[e].uses.size() == k) return e;
  throw std::logic_error("no shared edge");
}

// What one edge's fan R_e must satisfy; the branch counts go to `count`.
void check_fan(const PatchMesh& mesh, const CurvedLayer& layer,
               std::size_t edge, std::map<std::string, int>& count) {
  std::vector<const BezierTet*> fan;
  std::vector<BezierTriangle> walls;  // facets over e that edge elements must lean on
  for (const FaceElement& f : layer.face_elements)
    for (const EdgeUse& u : mesh.edges[edge].uses)
      if (f.patch == u.patch) {
        fan.push_back(&f.net);
        walls.push_back(f.facets[static_cast<std::size_t>(element_edge(f.side, u.local_edge))].facet);
      }
  std::vector<BezierTriangle> leaning;  // bases and side facets 0 of the edge elements
  for (const EdgeElement& k : layer.edge_elements) {
    if (k.edge != edge) continue;
    ++count[to_string(k.role)];
    fan.push_back(&k.net);
    // Lemma 5: regular by the certifier.
    RC_ASSERT(test::certified_verdict(k.net) == Verdict::Regular);
    // Lemma 6: the exposed facets, over the straight base edges 1 and 2, are planar with
    // straight edges.
    RC_ASSERT(is_planar_with_straight_edges(side_facet(k.net, 1)));
    RC_ASSERT(is_planar_with_straight_edges(side_facet(k.net, 2)));
    leaning.push_back(base(k.net));
    leaning.push_back(side_facet(k.net, 0));
  }
  // C0 around e: every wall is matched by exactly one edge element's facet, and every edge
  // element facet on e by exactly one other facet of the fan (a wall or another element's).
  for (const BezierTriangle& w : walls) {
    int matches = 0;
    for (const BezierTriangle& l : leaning) matches += same_facet(w, l);
    RC_ASSERT(matches == 1);
  }
  for (std::size_t i = 0; i < leaning.size(); ++i) {
    int matches = 0;
    for (const BezierTriangle& w : walls) matches += same_facet(leaning[i], w);
    for (std::size_t j = 0; j < leaning.size(); ++j)
      if (j / 2 != i / 2) matches += same_facet(leaning[i], leaning[j]);
    RC_ASSERT(matches == 1);
  }
  // Sec. 4.6 within one fan: pairwise interior-disjoint linear versions.
  for (std::size_t a = 0; a < fan.size(); ++a)
    for (std::size_t b = a + 1; b < fan.size(); ++b)
      RC_ASSERT(interiors_disjoint(linear_version(*fan[a]), linear_version(*fan[b])));
}

void print(const char* what, const std::map<std::string, int>& count) {
  std::cout << what << ":";
  for (const auto& [k, n] : count) std::cout << " [" << k << "] " << n;
  std::cout << "\n";
}

}  // namespace

TEST_CASE("sectors: three half-planes around the x axis, in counter-clockwise order") {
  // Flat wings leaving e = (0,0,0)-(1,0,0) along z, -y-z and y. Counter-clockwise around +x
  // (right-hand rule) z turns towards -y: from z, the wings lie at 0, 135 and 270 degrees.
  const auto wing = [](const Vec3& d, bool reversed) {
    BezierTriangle p(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), d});
    return reversed ? reverse(p) : p;
  };
  const std::vector<Vec3> edge{Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const std::vector<EdgeSurface> s{{wing(Vec3(0, 0, 1), false), 0, false},
                                   {wing(Vec3(0, -1, -1), true), 2, true},
                                   {wing(Vec3(0, 1, 0), false), 0, false}};
  const auto fan = edge_fan(edge, s);
  REQUIRE(fan);
  CHECK(fan->order == std::vector<std::size_t>{0, 1, 2});
  REQUIRE(fan->sectors.size() == 3u);
  // Wing 0 (z) has normal (1,0,0) x (0,0,1) = (0,-1,0): its + side faces -y, the
  // counter-clockwise side, so sector 0 (from z to -y-z) sees its + side, and sector 2 (from
  // y round to z) its - side. Wing 1 is reversed: normal (0,-1,-1) x (1,0,0) = (0,-1,1),
  // pointing clockwise back towards z: sector 0 sees its + side.
  CHECK(fan->sectors[0].first == 0u);
  CHECK(fan->sectors[0].first_side == Side::Positive);
  CHECK(fan->sectors[0].second == 1u);
  CHECK(fan->sectors[0].second_side == Side::Positive);
  // Wing 2 (y) has normal (0,0,1), facing counter-clockwise (y turns towards z): sector 2.
  CHECK(fan->sectors[2].first == 2u);
  CHECK(fan->sectors[2].first_side == Side::Positive);
  CHECK(fan->sectors[2].second == 0u);
  CHECK(fan->sectors[2].second_side == Side::Negative);
}

TEST_CASE("sectors: two wings leaving in the same direction have no order") {
  const BezierTriangle a(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  const BezierTriangle b(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 2, 0)});
  std::string why;
  CHECK_FALSE(edge_fan({Vec3(0, 0, 0), Vec3(1, 0, 0)}, {{a, 0, false}, {b, 0, false}}, &why));
  CHECK(why.find("same direction") != std::string::npos);
}

TEST_CASE("interiors_disjoint: touching is allowed, crossing is not") {
  const StraightTet t{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const auto moved = [&](const Vec3& d) {
    return StraightTet{t[0] + d, t[1] + d, t[2] + d, t[3] + d};
  };
  // Mirrored through the facet z = 0: shares that facet.
  CHECK(interiors_disjoint(t, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)}));
  // Sharing only the vertex (1,0,0), or the edge (0,0,0)-(1,0,0) from the other side.
  CHECK(interiors_disjoint(t, moved(Vec3(1, 0, 0))));
  CHECK(interiors_disjoint(t, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, -1)}));
  // A shared edge with both on the same side overlaps; so does a small shift.
  CHECK_FALSE(interiors_disjoint(t, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1), Vec3(0, 1, 0)}));
  CHECK_FALSE(interiors_disjoint(t, moved(Vec3(rational(1, 8), rational(1, 8), rational(1, 8)))));
  // Edge-edge crossing with all vertices outside the other: the second tet's edge pierces
  // the first through two facets; only an edge x edge axis could separate, and none does.
  CHECK_FALSE(interiors_disjoint(t, {Vec3(rational(1, 5), rational(1, 5), -1), Vec3(rational(1, 5), rational(1, 5), 2),
                                     Vec3(-2, -2, 0), Vec3(-2, -3, 1)}));
  // Skew edges near each other, no overlap: separated by the plane x + y + z = 1 + 1/10.
  CHECK(interiors_disjoint(t, moved(Vec3(rational(11, 10), 0, 0))));
}

TEST_CASE("Lemmas 5 and 6, fans of k = 2, 3, 4 curved patches on one edge") {
  std::map<std::string, int> count;
  CHECK(rc::check("edge elements: regular, C0 around e, exposed facets planar, fan disjoint", [&] {
    const int k = *rc::gen::inRange(2, 5);
    const gen::EdgeFanCase c = *gen::edge_fan_case(k, 5);
    const PatchMesh mesh = build_patch_mesh(c.patches);
    const std::size_t e = shared_edge(mesh, static_cast<std::size_t>(k));
    const CurvedLayer layer = build_curved_layer(c.patches, mesh, {}, {e});
    ++count["k=" + std::to_string(k)];
    if (!layer.not_strongly_guardable.empty()) {
      ++count["patch not strongly guardable"];
      return;
    }
    if (!layer.uncovered.empty()) {
      const std::string& r = layer.uncovered.front().reason;
      ++count["uncoverable: " + r.substr(r.find(':') + 2)];
      return;
    }
    ++count["covered"];
    check_fan(mesh, layer, e, count);
  }));
  print("inner edges", count);
  CHECK(count["covered"] > 0);
  CHECK(count["single on T"] + count["single on T'"] > 0);
  CHECK(count["coupled"] > 0);
}

TEST_CASE("Lemmas 5 and 6, boundary edges (Algorithm 4)") {
  std::map<std::string, int> count;
  CHECK(rc::check("boundary edge elements: regular, C0 around e, planar exposed facets, disjoint", [&] {
    const int k = *rc::gen::inRange(1, 3);
    const gen::EdgeFanCase c = *gen::edge_fan_case(k, 5);
    const PatchMesh mesh = build_patch_mesh(c.patches);
    std::vector<std::size_t> boundary;
    for (std::size_t e = 0; e < mesh.edges.size(); ++e)
      if (mesh.edges[e].kind() == EdgeKind::Boundary) boundary.push_back(e);
    const std::size_t e = boundary[static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(boundary.size())))];
    const CurvedLayer layer = build_curved_layer(c.patches, mesh, {}, {e});
    if (!layer.not_strongly_guardable.empty()) {
      ++count["patch not strongly guardable"];
      return;
    }
    if (!layer.uncovered.empty()) {
      ++count["uncoverable: " + layer.uncovered.front().reason.substr(0, 40)];
      return;
    }
    ++count["covered"];
    for (const EdgeElement& el : layer.edge_elements) RC_ASSERT(el.kind == ElementKind::BoundaryEdge);
    check_fan(mesh, layer, e, count);
  }));
  print("boundary edges", count);
  CHECK(count["covered"] > 0);
  CHECK(count["auxiliary"] > 0);
}

TEST_CASE("Lemma 10, measured: uncoverable edges become coverable under 1:4 subdivision") {
  // The fan is refined towards one end of the edge: each patch is split 1:4 and the piece on
  // the half of the edge at the fan's first vertex is kept (piece l for a patch that runs the
  // edge forwards from its corner l, piece l + 1 for one that runs it backwards), so the k
  // pieces share that half-edge exactly. Stated bound: 6 levels (measured: at most 4 in several runs of 100 fans of degree <= 3).
  constexpr int kMaxLevel = 6;
  std::map<int, int> levels;
  CHECK(rc::check("coverable within 6 levels", [&] {
    const int k = *rc::gen::inRange(2, 5);
    gen::EdgeFanCase c = *gen::edge_fan_case(k, 3);
    std::vector<BezierTriangle> pieces = c.patches;
    int level = 0;
    for (;; ++level) {
      const PatchMesh mesh = build_patch_mesh(pieces);
      const std::size_t e = shared_edge(mesh, static_cast<std::size_t>(k));
      const CurvedLayer layer = build_curved_layer(pieces, mesh, {}, {e});
      if (layer.not_strongly_guardable.empty() && layer.uncovered.empty()) break;
      if (level == kMaxLevel)
        RC_FAIL(layer.uncovered.empty() ? std::string("a piece is not strongly guardable")
                                        : layer.uncovered.front().reason);
      std::vector<BezierTriangle> next;
      for (const EdgeUse& u : mesh.edges[e].uses) {
        const auto four = split_1to4(whole_patch(0, pieces[u.patch]));
        next.push_back(four[static_cast<std::size_t>((u.local_edge + (u.reversed ? 1 : 0)) % 3)].net);
      }
      pieces = std::move(next);
    }
    ++levels[level];
  }));
  std::cout << "Lemma 10: levels of 1:4 subdivision until the edge is coverable:";
  for (const auto& [level, n] : levels) std::cout << " " << level << ":" << n;
  std::cout << "\n";
  CHECK(levels.size() > 1);  // some fans needed subdivision
}

TEST_CASE("Algorithm 4: a neighbour touching the edge's end from a plane through its chord does not block S") {
  // A flat triangle A in z = 0 and a triangle C in y = 0 touching A only at A's corner
  // (1,0,0). The line where C's plane meets A's runs along A's edge (0,0,0)-(1,0,0), but C's
  // corner wedge at (1,0,0) points away from that edge, so only the half-line away from it
  // constrains S's angle there (review finding: the whole line made the edge uncoverable at
  // every level of subdivision).
  const BezierTriangle a(2, {Vec3(0, 0, 0), Vec3(rational(1, 2), 0, 0), Vec3(1, 0, 0), Vec3(0, rational(1, 2), 0),
                             Vec3(rational(1, 2), rational(1, 2), 0), Vec3(0, 1, 0)});
  const BezierTriangle c(2, {Vec3(1, 0, 0), Vec3(rational(3, 2), 0, 0), Vec3(2, 0, 0), Vec3(1, 0, rational(1, 2)),
                             Vec3(rational(3, 2), 0, rational(1, 2)), Vec3(1, 0, 1)});
  const std::vector<BezierTriangle> patches{a, c};
  const PatchMesh mesh = build_patch_mesh(patches);
  const CurvedLayer layer = build_curved_layer(patches, mesh);
  CHECK(layer.uncovered.empty());
  CHECK(layer.edge_elements.size() == 24u);  // 6 boundary edges, 4 elements each
}

TEST_CASE("the layer does not depend on the unit of length") {
  // Three flat wings scaled by 100 and by 1/100, with the input's own length unit, give the
  // same constructions as the original (the planar fallback heights scale with the input).
  const auto wings = [](const Scalar& s) {
    std::vector<BezierTriangle> out;
    for (const Vec3& apex : {Vec3(rational(1, 2), 1, 0), Vec3(rational(1, 2), rational(-1, 5), 1),
                             Vec3(rational(1, 2), rational(-3, 5), rational(-4, 5))})
      out.push_back(BezierTriangle(1, {Vec3(0, 0, 0), s * Vec3(1, 0, 0), s * apex}));
    return out;
  };
  std::vector<std::string> roles;
  for (const Scalar& s : {Scalar(1), Scalar(100), rational(1, 100)}) {
    const auto patches = wings(s);
    const CurvedLayer layer =
        build_curved_layer(patches, build_patch_mesh(patches), FaceElementOptions{1, input_length_unit(patches)});
    std::string r = std::to_string(layer.uncovered.size()) + ":";
    for (const EdgeElement& e : layer.edge_elements) r += to_string(e.role) + std::string(",");
    roles.push_back(r);
  }
  CHECK(roles[1] == roles[0]);
  CHECK(roles[2] == roles[0]);
}
