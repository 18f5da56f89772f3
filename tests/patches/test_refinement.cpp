// SPDX-License-Identifier: AGPL-3.0-or-later
// Red-green refinement of the patch mesh (Sec. 4.5, Fig. 11; reference/patches/refinement.h;
// proofs_notes/refinement.md). Every check below recomputes from the input patches alone:
// nets by restrict_to from whole_patch, tiling by exact areas and separating axes, hanging
// vertices by brute force over all corners, conformity from build_patch_mesh's edge uses.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "certify/io/patch_file.h"
#include "generators/edge_generators.h"
#include "generators/refinement_generators.h"
#include "reference/core/subdivision.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/refinement.h"

using namespace bzg;

namespace {

std::vector<BezierTriangle> fixture_nets(const std::string& name) {
  return patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + name)));
}

Scalar cross(const ParamPoint& o, const ParamPoint& a, const ParamPoint& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// Some edge line of a (counter-clockwise) has all of b on its closed outer side.
bool separated_by_edge_of(const ParamTriangle& a, const ParamTriangle& b) {
  for (std::size_t e = 0; e < 3; ++e) {
    const ParamPoint &p = a[e], &q = a[(e + 1) % 3];
    if (std::all_of(b.begin(), b.end(), [&](const ParamPoint& r) { return cross(p, q, r) <= 0; }))
      return true;
  }
  return false;
}

// Two convex polygons have disjoint interiors iff an edge line of one separates them (SAT).
bool interiors_disjoint(const ParamTriangle& a, const ParamTriangle& b) {
  return separated_by_edge_of(a, b) || separated_by_edge_of(b, a);
}

// c strictly between a and b on the segment ab.
bool strictly_inside(const ParamPoint& a, const ParamPoint& b, const ParamPoint& c) {
  if (cross(a, b, c) != 0 || c == a || c == b) return false;
  const Scalar d = (c.u - a.u) * (b.u - a.u) + (c.v - a.v) * (b.v - a.v);
  const Scalar l = (b.u - a.u) * (b.u - a.u) + (b.v - a.v) * (b.v - a.v);
  return d > 0 && d < l;
}

// Position of p along unit edge e (the w of unit_edge_point), or -1 if p is not on it.
Scalar position_on(const ParamPoint& p, int e) {
  if (!on_unit_edge(p, e)) return -1;
  const Scalar w = e == 0 ? p.u : e == 1 ? p.v : 1 - p.v;
  REQUIRE(unit_edge_point(e, w) == p);
  return w;
}

int unit_edge_of(const ParamPoint& a, const ParamPoint& b) {
  for (int e = 0; e < 3; ++e)
    if (on_unit_edge(a, e) && on_unit_edge(b, e)) return e;
  return -1;
}

struct Observed {
  Scalar max_cos2 = 0;  // the smallest acute angle has the largest cos^2
  std::size_t triangles = 0, green = 0;
};

std::string nets_and_angles(const RefinablePatchMesh& r, const std::vector<BezierTriangle>& in,
                            Observed& seen) {
  std::ostringstream err;
  for (std::size_t t = 0; t < r.triangles().size(); ++t) {
    const SubPatch& s = r.triangles()[t];
    const ParamTriangle& d = s.domain;
    if (s.parent >= in.size()) return "bad parent";
    if (signed_area(d) <= 0) err << "triangle " << t << " not counter-clockwise; ";
    if (s.net != restrict_to(whole_patch(s.parent, in[s.parent]), d).net)
      err << "triangle " << t << " net is not its parent restricted to " << d << "; ";
    if (r.colour(t) == TriangleColour::Red) {
      // A red leaf of level L is c0 + 2^-L (+-I) on the unit triangle (Sec. 4.5's 1:4 splits).
      const Scalar du = d[1].u - d[0].u, dv = d[2].v - d[0].v;
      Scalar side = 1;
      for (int l = 0; l < r.level(t); ++l) side /= 2;
      if (d[1].v != d[0].v || d[2].u != d[0].u || du != dv || abs(du) != side)
        err << "red triangle " << t << ' ' << d << " is not a scaled unit triangle; ";
    } else {
      ++seen.green;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      const ParamPoint &o = d[k], &a = d[(k + 1) % 3], &b = d[(k + 2) % 3];
      const Scalar au = a.u - o.u, av = a.v - o.v, bu = b.u - o.u, bv = b.v - o.v;
      const Scalar dot = au * bu + av * bv;
      if (dot <= 0) continue;
      const Scalar cos2 = dot * dot / ((au * au + av * av) * (bu * bu + bv * bv));
      if (10 * cos2 > 9) err << "triangle " << t << " has an angle below atan(1/3); ";
      if (cos2 > seen.max_cos2) seen.max_cos2 = cos2;
    }
  }
  seen.triangles += r.triangles().size();
  return err.str();
}

std::string tiling(const RefinablePatchMesh& r) {
  std::map<std::size_t, std::vector<ParamTriangle>> by_parent;
  for (const SubPatch& s : r.triangles()) by_parent[s.parent].push_back(s.domain);
  if (by_parent.size() != r.input_patch_count()) return "an input patch has no triangles";
  std::ostringstream err;
  for (const auto& [p, ts] : by_parent) {
    Scalar area = 0;
    for (const ParamTriangle& t : ts) {
      area += signed_area(t);
      for (const ParamPoint& c : t)
        if (!contains(unit_param_triangle(), c)) err << "patch " << p << ": corner outside; ";
    }
    if (area != rational(1, 2)) err << "patch " << p << ": areas sum to " << area << "; ";
    for (std::size_t i = 0; i < ts.size(); ++i)
      for (std::size_t j = i + 1; j < ts.size(); ++j)
        if (!interiors_disjoint(ts[i], ts[j])) err << "patch " << p << ": overlap; ";
  }
  return err.str();
}

// Inside a patch: no corner strictly inside any triangle edge. On an input edge: no corner of
// any patch using it (by its parameter in the edge's canonical direction) strictly inside.
std::string hanging_vertices(const RefinablePatchMesh& r) {
  const PatchMesh& m0 = r.input_mesh();
  std::map<std::size_t, std::vector<ParamPoint>> corners;
  std::map<std::size_t, std::vector<Scalar>> on_edge;  // input edge -> canonical parameters
  const auto canonical = [&](std::size_t patch, int e, const Scalar& w) {
    for (const EdgeUse& u : m0.edges[m0.patch_edges[patch][static_cast<std::size_t>(e)]].uses)
      if (u.patch == patch && u.local_edge == e) return u.reversed ? Scalar(1 - w) : w;
    return Scalar(-1);
  };
  for (const SubPatch& s : r.triangles())
    for (const ParamPoint& c : s.domain) {
      corners[s.parent].push_back(c);
      for (int e = 0; e < 3; ++e)
        if (on_unit_edge(c, e))
          on_edge[m0.patch_edges[s.parent][static_cast<std::size_t>(e)]].push_back(
              canonical(s.parent, e, position_on(c, e)));
    }
  std::ostringstream err;
  for (std::size_t t = 0; t < r.triangles().size(); ++t) {
    const SubPatch& s = r.triangles()[t];
    for (std::size_t k = 0; k < 3; ++k) {
      const ParamPoint &a = s.domain[k], &b = s.domain[(k + 1) % 3];
      for (const ParamPoint& c : corners[s.parent])
        if (strictly_inside(a, b, c)) err << "triangle " << t << ": hanging vertex " << c << "; ";
      const int e = unit_edge_of(a, b);
      if (e < 0) continue;
      Scalar t0 = canonical(s.parent, e, position_on(a, e)),
             t1 = canonical(s.parent, e, position_on(b, e));
      if (t1 < t0) std::swap(t0, t1);
      for (const Scalar& x : on_edge[m0.patch_edges[s.parent][static_cast<std::size_t>(e)]])
        if (t0 < x && x < t1) err << "triangle " << t << ": hanging vertex across an input edge; ";
    }
  }
  return err.str();
}

// Every edge of mesh() inside a patch has 2 uses, run both ways; every edge on an input edge
// as many uses as that input edge; the Euler characteristic is the input's.
std::string conformity(const RefinablePatchMesh& r) {
  const PatchMesh& m0 = r.input_mesh();
  const PatchMesh& m = r.mesh();
  std::ostringstream err;
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const MeshEdge& edge = m.edges[i];
    std::set<std::pair<int, std::size_t>> where;
    for (const EdgeUse& u : edge.uses) {
      const SubPatch& s = r.triangles()[u.patch];
      const int e = unit_edge_of(s.domain[static_cast<std::size_t>(u.local_edge)],
                                 s.domain[static_cast<std::size_t>((u.local_edge + 1) % 3)]);
      where.insert(e < 0 ? std::pair{0, s.parent}
                         : std::pair{1, m0.patch_edges[s.parent][static_cast<std::size_t>(e)]});
    }
    if (where.size() != 1) {
      err << "edge " << i << " joins different input edges or patches; ";
      continue;
    }
    const auto [kind, id] = *where.begin();
    const std::size_t expected = kind == 0 ? 2 : m0.edges[id].uses.size();
    if (edge.uses.size() != expected)
      err << "edge " << i << " has " << edge.uses.size() << " uses, not " << expected << "; ";
    else if (kind == 0 && edge.uses[0].reversed == edge.uses[1].reversed)
      err << "edge " << i << " inside a patch is run the same way twice; ";
  }
  if (euler_characteristic(m) != euler_characteristic(m0)) err << "Euler characteristic changed; ";
  if (m.patch_vertices.size() != r.triangles().size()) err << "mesh() is not of triangles(); ";
  return err.str();
}

// Every 1:4 split adds three red leaves; a green leaf is shown as two halves.
std::string bookkeeping(const RefinablePatchMesh& r, std::size_t green) {
  const std::size_t red = r.triangles().size() - green;
  if (green % 2 != 0) return "odd number of green halves";
  if (red + green / 2 != r.input_patch_count() + 3 * r.red_splits()) return "leaf count";
  return "";
}

std::string check_all(const RefinablePatchMesh& r, const std::vector<BezierTriangle>& in,
                      Observed& seen) {
  const std::size_t green_before = seen.green;
  std::string err = nets_and_angles(r, in, seen);
  err +=
      tiling(r) + hanging_vertices(r) + conformity(r) + bookkeeping(r, seen.green - green_before);
  return err;
}

std::size_t count_colour(const RefinablePatchMesh& r, TriangleColour c) {
  std::size_t k = 0;
  for (std::size_t t = 0; t < r.triangles().size(); ++t) k += r.colour(t) == c;
  return k;
}

std::size_t first_of(const RefinablePatchMesh& r, TriangleColour c) {
  for (std::size_t t = 0; t < r.triangles().size(); ++t)
    if (r.colour(t) == c) return t;
  FAIL("no triangle of that colour");
  return 0;
}

}  // namespace

TEST_CASE(
    "Fig. 11: a red split makes the neighbour green; splitting a green half splits its parent") {
  const auto in = fixture_nets("two_quadratic.bv");
  RefinablePatchMesh r(in);
  Observed seen;
  REQUIRE(r.triangles().size() == 2);
  CHECK(check_all(r, in, seen) == "");
  r.subdivide({0});
  // Patch 0 in four red quarters; patch 1 sees one hanging midpoint: two green halves.
  CHECK(r.triangles().size() == 6);
  CHECK(count_colour(r, TriangleColour::Green) == 2);
  CHECK(r.counts().asked_red == 1);
  CHECK(r.counts().green_pairs == 1);
  CHECK(check_all(r, in, seen) == "");
  r.subdivide({first_of(r, TriangleColour::Green)});
  // The hanging edge goes: patch 1 in four red quarters too, nothing green.
  CHECK(r.triangles().size() == 8);
  CHECK(count_colour(r, TriangleColour::Green) == 0);
  CHECK(r.counts().green_parent == 1);
  CHECK(r.counts().closure_red == 0);
  CHECK(r.red_splits() == 2);
  CHECK(check_all(r, in, seen) == "");
}

TEST_CASE("octahedron: one split gives 4 red + 3 green pairs + 4 untouched faces") {
  const auto in = fixture_nets("octahedron_quadratic.bv");
  RefinablePatchMesh r(in);
  Observed seen;
  r.subdivide({0});
  CHECK(r.triangles().size() == 4 + 3 * 2 + 4);
  CHECK(r.counts().green_pairs == 3);
  CHECK(check_all(r, in, seen) == "");
  // V = 6 + 3 midpoints, F = 14, chi = 2, so E = 21.
  CHECK(r.mesh().vertices.size() == 9);
  CHECK(r.mesh().edges.size() == 21);
}

TEST_CASE("splitting a subdivided face's corner quarter forces its two neighbours (1-irregular)") {
  const auto in = fixture_nets("octahedron_quadratic.bv");
  RefinablePatchMesh r(in);
  Observed seen;
  r.subdivide({0});
  // The quarter at corner c0 of patch 0: its two outer edges are halves of patch 0's edges,
  // each of which is the hanging edge of a green neighbour, which must now split.
  std::size_t corner = r.triangles().size();
  for (std::size_t t = 0; t < r.triangles().size(); ++t)
    if (r.triangles()[t].parent == 0 && r.triangles()[t].domain[0] == ParamPoint{0, 0}) corner = t;
  REQUIRE(corner < r.triangles().size());
  r.subdivide({corner});
  CHECK(r.counts().closure_red >= 2);
  CHECK(check_all(r, in, seen) == "");
}

TEST_CASE("unchanged triangles keep their exact SubPatch; the subdivided ones are gone") {
  const auto in = fixture_nets("three_on_an_edge.bv");
  RefinablePatchMesh r(in);
  r.subdivide({0});
  std::map<TriangleKey, BezierTriangle> before;
  for (const SubPatch& s : r.triangles()) before.emplace(key_of(s), s.net);
  const TriangleKey asked = key_of(r.triangles()[1]);
  r.subdivide({1});
  std::size_t kept = 0;
  for (const SubPatch& s : r.triangles()) {
    auto it = before.find(key_of(s));
    if (it == before.end()) continue;
    ++kept;
    CHECK(it->second == s.net);
  }
  CHECK(kept > 0);
  for (const SubPatch& s : r.triangles()) CHECK_FALSE(key_of(s) == asked);
  CHECK_THROWS_AS(r.subdivide({r.triangles().size()}), std::out_of_range);
}

TEST_CASE("the teapot's lenses: two different curves between the same corners refine apart") {
  const auto in = fixture_nets("teapot.bpt");
  RefinablePatchMesh r(in);
  const auto lenses = lens_edges(r.input_mesh());
  REQUIRE_FALSE(lenses.empty());
  // Split one patch on each side of the first lens: its two curves get different midpoints.
  std::vector<std::size_t> ts;
  for (std::size_t e : lenses.front()) ts.push_back(r.input_mesh().edges[e].uses.front().patch);
  r.subdivide(ts);
  Observed seen;
  CHECK(check_all(r, in, seen) == "");
  // Both curves' midpoints (de Casteljau at t = 1/2 of the edge's own control points) are
  // vertices now, and they differ: the two arcs were not merged.
  std::vector<Vec3> mids;
  for (std::size_t e : lenses.front()) {
    std::vector<Vec3> b = r.input_mesh().edges[e].control_points;
    for (std::size_t n = b.size(); n > 1; --n)
      for (std::size_t i = 0; i + 1 < n; ++i) b[i] = rational(1, 2) * (b[i] + b[i + 1]);
    mids.push_back(b.front());
    CHECK(std::count(r.mesh().vertices.begin(), r.mesh().vertices.end(), b.front()) == 1);
  }
  CHECK_FALSE(mids[0] == mids[1]);
  CHECK(lens_edges(r.mesh()).size() < lenses.size());
}

TEST_CASE("the teapot: four rounds around a lens stay conforming and exact; the closure reaches the tube") {
  const auto in = fixture_nets("teapot.bpt");
  RefinablePatchMesh r(in);
  const auto lenses = lens_edges(r.input_mesh());
  REQUIRE_FALSE(lenses.empty());
  std::set<std::size_t> near;  // the patches on the first lens's two arcs
  for (std::size_t e : lenses.front())
    for (const EdgeUse& u : r.input_mesh().edges[e].uses) near.insert(u.patch);
  Observed seen;
  for (int round = 0; round < 4; ++round) {
    // Every finest triangle of those patches, red or green: the closure reaches the tube.
    int top = 0;
    for (std::size_t t = 0; t < r.triangles().size(); ++t)
      if (near.count(r.triangles()[t].parent)) top = std::max(top, r.level(t));
    std::vector<std::size_t> ts;  // every other one of them
    for (std::size_t t = 0, k = 0; t < r.triangles().size(); ++t)
      if (near.count(r.triangles()[t].parent) && r.level(t) == top && k++ % 2 == 0) ts.push_back(t);
    REQUIRE_FALSE(ts.empty());
    r.subdivide(ts);
    CAPTURE(round);
    CHECK(check_all(r, in, seen) == "");
  }
  std::cout << "teapot around a lens: " << r.triangles().size() << " triangles, asked "
            << r.counts().asked_red << ", green -> parent " << r.counts().green_parent
            << ", closure " << r.counts().closure_red << ", green pairs " << r.counts().green_pairs
            << '\n';
  CHECK(r.counts().closure_red > 0);
  CHECK(seen.green > 0);
}

namespace {

void print(const std::string& what, const std::map<std::string, std::size_t>& count) {
  std::cout << what << ':';
  for (const auto& [k, v] : count) std::cout << ' ' << k << ' ' << v << ';';
  std::cout << '\n';
}

std::vector<BezierTriangle> draw_input(std::map<std::string, std::size_t>& count) {
  static const auto octahedron = fixture_nets("octahedron_quadratic.bv");
  static const auto three = fixture_nets("three_on_an_edge.bv");
  switch (*rc::gen::resize(100, rc::gen::inRange(0, 4))) {
    case 0:
      ++count["octahedron"];
      return octahedron;
    case 1:
      ++count["three on an edge"];
      return three;
    case 2: {
      const int k = *rc::gen::resize(100, rc::gen::inRange(2, 5));
      ++count["fan k=" + std::to_string(k)];
      return (*gen::edge_fan_case(k, 2)).patches;
    }
    default:
      ++count["curved sheet"];
      return (*gen::curved_sheet()).patches;
  }
}

// The triangles a round of picks names (generators/refinement_generators.h).
std::vector<std::size_t> resolve(const RefinablePatchMesh& r,
                                 const std::vector<gen::RefinementPick>& picks) {
  std::vector<std::size_t> all, green, finest;
  int top = 0;
  for (std::size_t t = 0; t < r.triangles().size(); ++t) top = std::max(top, r.level(t));
  for (std::size_t t = 0; t < r.triangles().size(); ++t) {
    all.push_back(t);
    if (r.colour(t) == TriangleColour::Green) green.push_back(t);
    if (r.level(t) == top) finest.push_back(t);
  }
  std::vector<std::size_t> ts;
  for (const gen::RefinementPick& p : picks) {
    const std::vector<std::size_t>* from = &all;
    if (p.from == gen::PickFrom::Green && !green.empty()) from = &green;
    if (p.from == gen::PickFrom::Finest) from = &finest;
    ts.push_back((*from)[p.index % from->size()]);
  }
  return ts;
}

}  // namespace

TEST_CASE(
    "red-green: after any sequence of subdivide() calls the mesh conforms, angles stay >= "
    "atan(1/3)") {
  std::map<std::string, std::size_t> count;
  Observed seen;
  RefinementCounts total;
  CHECK(rc::check("conforming, exact nets, tiled domains, bounded angles", [&] {
    const std::vector<BezierTriangle> in = draw_input(count);
    const gen::RefinementScript script = *gen::refinement_script(8, 4);
    RefinablePatchMesh r(in);
    RC_ASSERT(check_all(r, in, seen) == std::string());
    for (const auto& picks : script) {
      if (r.triangles().size() > 250) break;
      const std::vector<std::size_t> ts = resolve(r, picks);
      std::map<TriangleKey, BezierTriangle> before;
      for (const SubPatch& s : r.triangles()) before.emplace(key_of(s), s.net);
      std::set<TriangleKey> asked;
      for (std::size_t t : ts) asked.insert(key_of(r.triangles()[t]));
      r.subdivide(ts);
      RC_ASSERT(check_all(r, in, seen) == std::string());
      for (const SubPatch& s : r.triangles()) {
        RC_ASSERT(asked.count(key_of(s)) == 0u);
        auto it = before.find(key_of(s));
        if (it != before.end()) RC_ASSERT(it->second == s.net);
      }
      ++count["rounds"];
    }
    total.asked_red += r.counts().asked_red;
    total.green_parent += r.counts().green_parent;
    total.closure_red += r.counts().closure_red;
    total.green_pairs += r.counts().green_pairs;
  }));
  count["red split asked"] = total.asked_red;
  count["green -> parent split"] = total.green_parent;
  count["closure red"] = total.closure_red;
  count["green pairs made"] = total.green_pairs;
  print("red-green branches", count);
  const double min_angle = std::acos(std::sqrt(seen.max_cos2.get_d())) * 180 / M_PI;
  std::cout << "red-green: smallest parameter-space angle " << min_angle << " degrees (cos^2 "
            << seen.max_cos2 << "; bound atan(1/3) = 18.43, cos^2 9/10) over " << seen.triangles
            << " triangles, " << seen.green << " green\n";
  CHECK(seen.max_cos2 * 10 <= 9);
  CHECK(total.asked_red > 0);
  CHECK(total.green_parent > 0);
  CHECK(total.closure_red > 0);
  CHECK(total.green_pairs > 0);
}
