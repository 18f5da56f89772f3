// SPDX-License-Identifier: AGPL-3.0-or-later
// Certifier II: facet conformity, overlaps and the injectivity certificate, on TetGen meshes
// of a box and their mutations.
#include <doctest/doctest.h>
#include <tetgen.h>

#include <rapidcheck.h>

#include <algorithm>
#include <optional>
#include <set>

#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/facets.h"
#include "certify/checks/overlaps.h"
#include "certify/checks/workers.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;

namespace {

mpq_class det3(const RawPoint& a, const RawPoint& b, const RawPoint& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
RawPoint minus(const RawPoint& a, const RawPoint& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

struct Mesh {
  std::vector<ElementNet> nets;
  std::vector<std::size_t> tags;
};

// The Delaunay tetrahedralization (TetGen) of the unit box's corners and a few dyadic interior
// points, each tetrahedron as an affine Bezier net of the given degree, positively oriented.
Mesh box_mesh(int degree) {
  tetgenio in, out;
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  for (const auto& p : std::vector<std::array<double, 3>>{{0.25, 0.375, 0.5}, {0.625, 0.5, 0.3125},
                                                          {0.5, 0.75, 0.6875}, {0.375, 0.25, 0.8125}})
    pts.push_back(p);
  in.numberofpoints = static_cast<int>(pts.size());
  in.pointlist = new REAL[3 * pts.size()];
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) in.pointlist[3 * i + c] = pts[i][c];
  char switches[] = "Q";
  tetrahedralize(switches, &in, &out);
  Mesh m;
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    std::array<RawPoint, 4> c;
    for (int k = 0; k < 4; ++k) {
      const int v = out.tetrahedronlist[4 * t + k] - out.firstnumber;
      c[static_cast<std::size_t>(k)] = RawPoint{mpq_class(out.pointlist[3 * v]), mpq_class(out.pointlist[3 * v + 1]),
                                                mpq_class(out.pointlist[3 * v + 2])};
    }
    if (det3(minus(c[1], c[0]), minus(c[2], c[0]), minus(c[3], c[0])) < 0) std::swap(c[1], c[2]);
    m.nets.push_back(gen::affine_element(degree, c));
    m.tags.push_back(static_cast<std::size_t>(t + 1));
  }
  return m;
}

MeshCheckResult checks(const Mesh& m) {
  const auto reg = certify_nets(m.nets, m.tags, {});
  return check_mesh(m.nets, m.tags, std::vector<bool>(m.nets.size(), true), reg.regular == reg.elements);
}

}  // namespace

TEST_CASE("a TetGen Delaunay mesh of a box certifies, with an exact and complete boundary check") {
  for (int degree : {1, 2}) {
    const Mesh m = box_mesh(degree);
    REQUIRE(m.nets.size() > 8);
    const MeshCheckResult r = checks(m);
    CHECK(r.facets.failures.empty());
    CHECK(r.overlaps.empty());
    CHECK(r.boundary.closed);
    CHECK(r.boundary.planar);
    CHECK(r.boundary.embedded);
    CHECK(r.injectivity == "certified");
    CHECK(r.ok());
    CHECK(2 * r.facets.interior + r.facets.boundary.size() == 4 * m.nets.size());
  }
}

TEST_CASE("mutation: a duplicated element shares its facets three ways and overlaps its copy") {
  Mesh m = box_mesh(2);
  m.nets.push_back(m.nets[3]);
  m.tags.push_back(999);
  const MeshCheckResult r = checks(m);
  CHECK_FALSE(r.facets.failures.empty());
  CHECK_FALSE(r.overlaps.empty());
  CHECK_FALSE(r.ok());
}

TEST_CASE("mutation: a shared facet control point nudged on one side only breaks C0") {
  Mesh m = box_mesh(2);
  // p_110 lies on facet 2 (the base) of element 0 and on no other facet of it.
  m.nets[0].points[simplex3_index(2, 1, 1, 0)][0] += mpq_class(1, 1000);
  const MeshCheckResult r = checks(m);
  bool c0 = false;
  for (const FacetFailure& f : r.facets.failures) c0 = c0 || f.what.find("not C0") != std::string::npos;
  const bool base_is_boundary = std::any_of(r.facets.boundary.begin(), r.facets.boundary.end(),
                                            [](const BoundaryFacet& b) { return b.element_index == 0 && b.facet == 2; });
  // The nudged base is either shared (then not C0) or on the box surface (then no longer flat).
  CHECK((c0 || (base_is_boundary && !r.boundary.planar)));
}

TEST_CASE("mutation: two elements overlapping without inverting") {
  Mesh m = box_mesh(1);
  // A small positive tetrahedron inside the box overlaps whichever element contains it.
  const mpq_class a(1, 2), d(1, 16);
  m.nets.push_back(gen::affine_element(1, {RawPoint{a, a, a}, RawPoint{a + d, a, a}, RawPoint{a, a + d, a},
                                           RawPoint{a, a, a + d}}));
  m.tags.push_back(500);
  const MeshCheckResult r = checks(m);
  CHECK_FALSE(r.overlaps.empty());
  CHECK(r.overlaps.front().second == 500);
}

TEST_CASE("two elements on the same side of a shared facet") {
  const RawPoint o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  const Mesh m{{gen::affine_element(1, {o, x, y, RawPoint{0, 0, 1}}), gen::affine_element(1, {o, x, y, RawPoint{1, 1, 1}})},
               {1, 2}};
  const MeshCheckResult r = checks(m);
  REQUIRE(r.facets.failures.size() == 1);
  CHECK(r.facets.failures[0].what.find("same side") != std::string::npos);
  CHECK_FALSE(r.overlaps.empty());
}

TEST_CASE("triangles meeting only in their common corners, exactly") {
  const RawPoint o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  CHECK(meet_only_in_shared_corners({o, x, y}, {o, x, z}));  // a shared edge, different planes
  CHECK(meet_only_in_shared_corners({o, x, y}, {o, RawPoint{-1, 0, 0}, RawPoint{0, -1, 1}}));  // a shared vertex
  CHECK_FALSE(meet_only_in_shared_corners({o, x, y}, {RawPoint{mpq_class(1, 4), mpq_class(1, 4), -1},
                                                      RawPoint{mpq_class(1, 4), mpq_class(1, 4), 1},
                                                      RawPoint{2, 2, 0}}));  // crossing
  CHECK_FALSE(meet_only_in_shared_corners({o, x, y}, {o, x, RawPoint{mpq_class(1, 2), mpq_class(1, 2), 0}}));  // folded
  CHECK_FALSE(meet_only_in_shared_corners({o, x, y}, {o, RawPoint{1, 1, 0}, RawPoint{1, 1, 1}}));  // a vertex and more
}

TEST_CASE("the AABB tree finds exactly the pairs of boxes that meet") {
  CHECK(rc::check("meeting_pairs = brute force over all pairs", [] {
    const int count = *rc::gen::inRange(0, 60);
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
      const RawPoint lo = *gen::small_point(16, 4);
      RawPoint hi = lo;
      for (auto& x : hi) x += gen::rational(*rc::gen::inRange(0, 8), 4);
      boxes.push_back(Box{lo, hi});
    }
    auto found = AabbTree(boxes).meeting_pairs();
    std::sort(found.begin(), found.end());
    std::vector<std::pair<std::size_t, std::size_t>> expected;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j)
        if (boxes_meet(boxes[i], boxes[j])) expected.emplace_back(i, j);
    RC_ASSERT(found == expected);
  }));
}

TEST_CASE("the AABB tree's parts give meeting_pairs' pairs in its order") {
  CHECK(rc::check("concatenated part_pairs(parts(k)) == meeting_pairs, exact and double boxes", [] {
    // Up to 400 boxes (a tree of depth 6), often clustered so that many boxes meet, and k
    // from 1 (one part: the whole traversal) to more parts than the tree has.
    const int count = *rc::gen::inRange(0, 400);
    const int spread = *rc::gen::element(4, 16, 64);
    std::vector<Box> boxes;
    std::vector<DoubleBox> doubles;
    for (int i = 0; i < count; ++i) {
      const RawPoint lo = *gen::small_point(spread, 4);
      RawPoint hi = lo;
      for (auto& x : hi) x += gen::rational(*rc::gen::inRange(0, 8), 4);
      boxes.push_back(Box{lo, hi});
      doubles.push_back(enclosing(boxes.back()));
    }
    const std::size_t k = *rc::gen::inRange<std::size_t>(1, 200);
    const AabbTree exact(boxes), rounded(doubles);
    for (const AabbTree* tree : {&exact, &rounded}) {
      std::vector<std::pair<std::size_t, std::size_t>> joined;
      const auto parts = tree->parts(k);
      for (const AabbTree::Part& part : parts) {
        const auto some = tree->part_pairs(part);
        joined.insert(joined.end(), some.begin(), some.end());
      }
      RC_ASSERT(joined == tree->meeting_pairs());
      RC_TAG(parts.size() >= k ? "k parts or more" : "fewer than k parts (small tree)");
    }
  }));
}

TEST_CASE("the AABB tree's visitor gives meeting_pairs' pairs in its order and stops when asked") {
  CHECK(rc::check("for_each_meeting_pair == meeting_pairs; a visit returning false stops it", [] {
    const int count = *rc::gen::inRange(0, 200);
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
      const RawPoint lo = *gen::small_point(*rc::gen::element(4, 32), 4);
      RawPoint hi = lo;
      for (auto& x : hi) x += gen::rational(*rc::gen::inRange(0, 8), 4);
      boxes.push_back(Box{lo, hi});
    }
    const AabbTree tree(boxes);
    const auto all = tree.meeting_pairs();
    const std::size_t stop_after = *rc::gen::inRange<std::size_t>(1, all.size() + 2);
    std::vector<std::pair<std::size_t, std::size_t>> seen;
    const bool finished = tree.for_each_meeting_pair([&](std::size_t i, std::size_t j) {
      seen.emplace_back(i, j);
      return seen.size() < stop_after;
    });
    RC_ASSERT(finished == (stop_after > all.size()));
    RC_ASSERT(seen.size() == std::min(stop_after, all.size()));
    RC_ASSERT(std::equal(seen.begin(), seen.end(), all.begin()));
    RC_TAG(finished ? "ran to the end" : "stopped");
  }));
}

namespace {

// Random straight tetrahedra, clustered so that many overlap: fresh corners (on a lattice of
// step 1/3, so the filter rounds), copies of an earlier one (all its pairs overlap), ones that
// share a corner or a facet with an earlier one, and now and then one far above the filter's
// range (exact boxes and tests only).
std::vector<std::array<RawPoint, 4>> random_tets() {
  const int count = *rc::gen::inRange(1, 48);
  std::vector<std::array<RawPoint, 4>> tets;
  for (int i = 0; i < count; ++i) {
    std::array<RawPoint, 4> t;
    for (auto& c : t) c = *gen::small_point(6, 3);
    const int kind = *rc::gen::inRange(0, 8);
    if (!tets.empty() && kind < 2) {
      t = tets[*rc::gen::inRange<std::size_t>(0, tets.size())];
    } else if (!tets.empty() && kind < 4) {
      const auto& other = tets[*rc::gen::inRange<std::size_t>(0, tets.size())];
      const int shared = kind == 2 ? 1 : 3;
      for (int k = 0; k < shared; ++k) t[static_cast<std::size_t>(k)] = other[static_cast<std::size_t>(k)];
    } else if (kind == 4) {
      const mpz_class huge = mpz_class(1) << 70;
      for (auto& c : t)
        for (auto& x : c) x *= huge;
    }
    tets.push_back(t);
  }
  return tets;
}

}  // namespace

TEST_CASE("overlapping_pairs finds every overlapping pair (exact brute force) and with a limit the first ones on any threads") {
  CHECK(rc::check("overlapping_pairs == exact test over all pairs; a limit keeps a prefix", [] {
    const auto corners = random_tets();
    std::vector<ElementNet> nets;
    std::vector<std::size_t> tags;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      nets.push_back(gen::affine_element(*rc::gen::inRange(1, 3), corners[i]));
      tags.push_back(10 * i + 7);
    }
    const std::vector<bool> pairwise(nets.size(), true);
    const NetsView view(nets, tags, pairwise);
    std::set<std::pair<std::size_t, std::size_t>> expected;
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (std::size_t j = i + 1; j < corners.size(); ++j)
        if (!interiors_disjoint(corners[i], corners[j])) expected.emplace(tags[i], tags[j]);
    const auto as_pairs = [](const std::vector<OverlapPair>& v) {
      std::vector<std::pair<std::size_t, std::size_t>> out;
      for (const OverlapPair& p : v) out.emplace_back(p.first, p.second);
      return out;
    };
    Workers one(1);
    OverlapStats stats;
    const auto all = as_pairs(overlapping_pairs(view, one, &stats, expected.size() + 1));
    RC_ASSERT(std::set(all.begin(), all.end()) == expected);
    RC_ASSERT(all.size() == expected.size());
    RC_ASSERT(!stats.stopped);
    // The counts too are those of one serial run that stops at the limit-th pair, whatever
    // the cut into parts: the same on any number of threads.
    const std::size_t limit = *rc::gen::inRange<std::size_t>(1, expected.size() + 3);
    std::optional<OverlapStats> serial;
    for (unsigned threads : {1u, 2u, 3u}) {
      Workers workers(threads);
      OverlapStats limited_stats;
      const auto limited = as_pairs(overlapping_pairs(view, workers, &limited_stats, limit));
      RC_ASSERT(limited.size() == std::min(limit, all.size()));
      RC_ASSERT(std::equal(limited.begin(), limited.end(), all.begin()));
      RC_ASSERT(limited_stats.stopped == (limit <= all.size()));
      if (!serial) serial = limited_stats;
      RC_ASSERT(limited_stats.pairs == serial->pairs);
      RC_ASSERT(limited_stats.filter_decided == serial->filter_decided);
      RC_ASSERT(limited_stats.exact_axes == serial->exact_axes);
    }
    if (limit > all.size()) RC_ASSERT(serial->pairs == stats.pairs);
    // A serial run stopped at the limit-th pair tests fewer pairs than one stopped at the next.
    if (limit < all.size()) {
      OverlapStats next;
      overlapping_pairs(view, one, &next, limit + 1);
      RC_ASSERT(serial->pairs < next.pairs);
    }
    RC_TAG(limit <= all.size() ? "limit reached" : "all pairs tested");
    RC_TAG(stats.exact_axes > 0 ? "some axes exact" : "filter only");
    RC_TAG(std::any_of(corners.begin(), corners.end(),
                       [](const auto& t) { return abs(t[0][0]) > (mpz_class(1) << 64); })
               ? "a tetrahedron above the filter's range"
               : "all in the filter's range");
  }));
}

TEST_CASE("3,000 copies of one element: the overlap test stops at the witness limit") {
  // Every pair of copies overlaps: 4,498,500 pairs. The first kOverlapWitnessLimit candidates
  // tested are all overlapping, so on one thread exactly that many are tested, then it stops.
  const ElementNet copy = gen::affine_element(
      2, {RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0}, RawPoint{0, 0, 1}});
  const std::vector<ElementNet> nets(3000, copy);
  std::vector<std::size_t> tags(nets.size());
  for (std::size_t i = 0; i < tags.size(); ++i) tags[i] = i + 1;
  const std::vector<bool> pairwise(nets.size(), true);
  const NetsView view(nets, tags, pairwise);
  for (unsigned threads : {1u, 2u}) {
    CAPTURE(threads);
    Workers workers(threads);
    OverlapStats stats;
    const auto pairs = overlapping_pairs(view, workers, &stats);
    CHECK(pairs.size() == kOverlapWitnessLimit);
    CHECK(stats.stopped);
    if (threads == 1) CHECK(stats.pairs == kOverlapWitnessLimit);
    for (const OverlapPair& p : pairs) CHECK(p.first < p.second);
  }
}

namespace {
// Two linear tetrahedra sharing only the edge (0, 1), their other corners' ids at an offset: a
// MeshView of more than 2^30 distinct points (ids are 32-bit) must group facets as a small one.
struct OffsetIdsView final : MeshView {
  std::uint32_t id[2][4];
  explicit OffsetIdsView(std::uint32_t offset) : id{{0, 1, 2, 3}, {0, 1, 2 + offset, 3 + offset}} {}
  std::size_t size() const override { return 2; }
  int degree(std::size_t) const override { return 1; }
  std::size_t tag(std::size_t e) const override { return e + 1; }
  const std::uint32_t* ids(std::size_t e) const override { return id[e]; }
  ElementNet exact(std::size_t) const override { throw std::logic_error("not needed"); }
  bool bounded(std::size_t, std::span<BoundedPoint>) const override { return false; }
  bool pairwise(std::size_t) const override { return false; }
};
}  // namespace

TEST_CASE("facets are grouped by their full corner ids, up to 2^32 - 1") {
  // From review: a packing that dropped the top bits of the third corner grouped facets of
  // different corners once ids reached 2^30. Eight facets, none shared, none failing.
  for (std::uint32_t offset : {1u << 29, 1u << 30, 3u << 30, 0xfffffff0u})
    for (unsigned threads : {1u, 2u}) {
      CAPTURE(offset);
      CAPTURE(threads);
      const FacetCheck c = check_facets(OffsetIdsView(offset), threads);
      CHECK(c.interior == 0);
      CHECK(c.boundary.size() == 8);
      CHECK(c.failures.empty());
    }
}

namespace {
// An IdMesh as a view whose exact points are (id, 0, 0). The check on control points
// (check_facets on nets: facets keyed by their sorted corner points, nets compared after
// rotating and reversing them, written apart from the check on ids) then sees the same groups
// in the same order, as points sort by x first.
struct IdMeshView final : MeshView {
  const IdMesh& m;
  explicit IdMeshView(const IdMesh& mesh) : m(mesh) {}
  std::size_t size() const override { return m.ids.size(); }
  int degree(std::size_t) const override { return m.degree; }
  std::size_t tag(std::size_t e) const override { return e + 1; }
  const std::uint32_t* ids(std::size_t e) const override { return m.ids[e].data(); }
  ElementNet exact(std::size_t e) const override {
    ElementNet net{m.degree, {}};
    for (std::uint32_t id : m.ids[e]) net.points.push_back(RawPoint{mpq_class(id), 0, 0});
    return net;
  }
  bool bounded(std::size_t, std::span<BoundedPoint>) const override { return false; }
  bool pairwise(std::size_t) const override { return false; }
};
}  // namespace

TEST_CASE("the facet check on ids gives the groups, order and verdicts of the check on points") {
  // The ids' radix sort and the re-indexing tables (facets.cpp) against the exact version.
  CHECK(rc::check("check_facets(view) == check_facets(nets)", [](const IdMesh& m) {
    const IdMeshView view(m);
    std::vector<ElementNet> nets;
    std::vector<std::size_t> tags;
    for (std::size_t e = 0; e < view.size(); ++e) {
      nets.push_back(view.exact(e));
      tags.push_back(view.tag(e));
    }
    const FacetCheck expected = check_facets(nets, tags);
    for (unsigned threads : {1u, 2u}) {
      const FacetCheck c = check_facets(view, threads);
      RC_ASSERT(c.interior == expected.interior);
      RC_ASSERT(c.boundary.size() == expected.boundary.size());
      for (std::size_t i = 0; i < c.boundary.size(); ++i) {
        RC_ASSERT(c.boundary[i].element_index == expected.boundary[i].element_index);
        RC_ASSERT(c.boundary[i].facet == expected.boundary[i].facet);
      }
      RC_ASSERT(c.failures.size() == expected.failures.size());
      for (std::size_t i = 0; i < c.failures.size(); ++i) {
        RC_ASSERT(c.failures[i].element == expected.failures[i].element);
        RC_ASSERT(c.failures[i].other == expected.failures[i].other);
        RC_ASSERT(c.failures[i].facet == expected.failures[i].facet);
        RC_ASSERT(c.failures[i].what == expected.failures[i].what);
      }
    }
    std::uint32_t most = 0;
    for (const auto& e : m.ids) most = std::max(most, *std::max_element(e.begin(), e.end()));
    RC_CLASSIFY(most >= (simplex3_count(kMaxCertifyDegree) / 4 + 2) * 4 * m.ids.size(),
                "sparse ids (comparison sort)");
    RC_CLASSIFY(expected.interior > 0, "interior facets");
    const int n = m.degree;
    RC_CLASSIFY(std::any_of(m.ids.begin(), m.ids.end(), [&](const auto& e) {
                  return e[0] == e[simplex3_index(n, {n, 0, 0, 0})];
                }),
                "a collapsed facet");
    for (const char* what : {"not C0", "same side", "shared by"}) {
      const bool seen = std::any_of(expected.failures.begin(), expected.failures.end(),
                                    [&](const FacetFailure& f) { return f.what.find(what) != std::string::npos; });
      RC_CLASSIFY(seen, what);
    }
  }));
}
