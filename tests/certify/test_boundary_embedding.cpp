// SPDX-License-Identifier: AGPL-3.0-or-later
// The boundary-embedding check (certify/checks/boundary_embedding.h) on pairs of Bezier
// triangles whose relation is known by construction: graphs z = f over plane triangles that
// meet only in a shared edge or corner (or not at all) are embedded; a patch whose points lie
// below and above a graph inside its footprint, or a shared-edge pair whose difference changes
// sign, cross. Every pair is then moved by a random invertible linear map (general position).
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <array>
#include <map>
#include <optional>
#include <random>

#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/boundary_check.h"
#include "certify/checks/boundary_embedding.h"
#include "certify/checks/enclosed_volume.h"
#include "certify/checks/facets.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/mesh_view.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;
using gen::rational;

namespace {

using Matrix = std::array<RawPoint, 3>;

// A random rational matrix with det != 0 (diagonally dominant: |a_ii| >= 2, |a_ij| <= 1/2).
rc::Gen<Matrix> invertible_matrix() {
  return rc::gen::exec([] {
    Matrix m;
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c)
        m[r][c] = r == c ? rational(*rc::gen::element(-3L, -2L, 2L, 3L), 1)
                         : rational(*rc::gen::inRange(-4, 5), 8);
    return m;
  });
}

TrianglePatch mapped(const TrianglePatch& t, const Matrix& m) {
  TrianglePatch out{t.degree, {}};
  for (const RawPoint& p : t.net) {
    RawPoint q;
    for (std::size_t r = 0; r < 3; ++r) q[r] = m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2];
    out.net.push_back(q);
  }
  return out;
}

// The graph of z over the plane triangle (c0, c1, c2) (xy, z = 0 at the corners unless
// given): control points at the affine lattice in xy, z from `z_at(i, j)`.
template <class Z>
TrianglePatch graph(int n, const std::array<std::array<mpq_class, 2>, 3>& c, Z&& z_at) {
  TrianglePatch t{n, std::vector<RawPoint>(simplex2_count(n))};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      RawPoint& p = t.net[simplex2_index(n, i, j)];
      for (std::size_t k = 0; k < 2; ++k)
        p[k] = ((n - i - j) * c[0][k] + i * c[1][k] + j * c[2][k]) / n;
      p[2] = z_at(i, j);
    }
  return t;
}

rc::Gen<mpq_class> small(int range, int den) {
  return rc::gen::map(rc::gen::inRange(-range, range + 1),
                      [den](int k) { return rational(k, den); });
}

// z on the net of degree n, the edge j = 0 shared (values given there by `edge`), others random.
std::map<std::pair<int, int>, mpq_class> random_z(int n, int range, int den) {
  std::map<std::pair<int, int>, mpq_class> z;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) z[{i, j}] = *small(range, den);
  return z;
}

}  // namespace

TEST_CASE(
    "boundary embedding: graphs over plane triangles meeting in an edge or a corner are separate") {
  std::map<std::string, int> branch;
  CHECK(rc::check("graphs over adjacent or corner-sharing triangles: Separate", [&] {
    const int n = *rc::gen::inRange(1, 4);
    const bool share_edge = *rc::gen::arbitrary<bool>();
    // Triangle 1 above the x-axis, triangle 2 below it (sharing the edge (0,0)-(1,0)) or
    // mirrored through the origin (sharing the corner (0,0) only).
    const mpq_class ax = rational(*rc::gen::inRange(-4, 9), 4),
                    ay = rational(*rc::gen::inRange(1, 9), 4);
    const mpq_class bx = rational(*rc::gen::inRange(-4, 9), 4),
                    by = -rational(*rc::gen::inRange(1, 9), 4);
    const std::array<std::array<mpq_class, 2>, 3> t1{{{0, 0}, {1, 0}, {ax, ay}}};
    const std::array<std::array<mpq_class, 2>, 3> t2 =
        share_edge ? std::array<std::array<mpq_class, 2>, 3>{{{0, 0}, {1, 0}, {bx, by}}}
                   : std::array<std::array<mpq_class, 2>, 3>{{{0, 0}, {-1, 0}, {-ax, -ay}}};
    auto z1 = random_z(n, 4, 8), z2 = random_z(n, 4, 8);
    if (share_edge)
      for (int i = 0; i <= n; ++i) z2[{i, 0}] = z1[{i, 0}];
    else
      z2[{0, 0}] = z1[{0, 0}];
    const TrianglePatch a = graph(n, t1, [&](int i, int j) { return z1[{i, j}]; });
    const TrianglePatch b = graph(n, t2, [&](int i, int j) { return z2[{i, j}]; });
    const Matrix m = *invertible_matrix();
    const PairEmbedding r = check_facet_pair(mapped(a, m), mapped(b, m));
    ++branch[std::string(share_edge ? "edge" : "corner") + (n == 1 ? ", flat" : ", curved")];
    RC_ASSERT(r.verdict == EmbeddingVerdict::Separate);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
}

TEST_CASE(
    "boundary embedding: a patch through a graph inside its footprint is never called separate") {
  std::map<std::string, int> branch;
  CHECK(rc::check("crossing pairs: not Separate (Crossing when both are flat)", [&] {
    const int n = *rc::gen::inRange(1, 4);
    // A: the graph of |z| <= 1/8 over a big triangle around the origin.
    const std::array<std::array<mpq_class, 2>, 3> big{{{-2, -2}, {3, -2}, {-2, 3}}};
    auto za = random_z(n, 1, 8);
    const TrianglePatch a = graph(n, big, [&](int i, int j) { return za[{i, j}]; });
    // B: x = g(y, z) with |g| <= 1/8 over the triangle (y, z) in {(-1/2, -1), (1/2, -1), (0, 1)}:
    // its points at z = -1 lie below A, its corner at z = 1 above, all inside A's footprint.
    TrianglePatch b{n, std::vector<RawPoint>(simplex2_count(n))};
    const std::array<std::array<mpq_class, 2>, 3> yz{
        {{rational(-1, 2), -1}, {rational(1, 2), -1}, {0, 1}}};
    const mpq_class shift = *small(1, 8);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) {
        RawPoint& p = b.net[simplex2_index(n, i, j)];
        p[0] = n == 1 ? shift : *small(1, 8);
        for (std::size_t k = 0; k < 2; ++k)
          p[k + 1] = ((n - i - j) * yz[0][k] + i * yz[1][k] + j * yz[2][k]) / n;
      }
    const Matrix m = *invertible_matrix();
    const PairEmbedding r = check_facet_pair(mapped(a, m), mapped(b, m));
    ++branch[r.verdict == EmbeddingVerdict::Crossing ? "crossing (proven)" : "undecided"];
    RC_ASSERT(r.verdict != EmbeddingVerdict::Separate);
    if (n == 1) RC_ASSERT(r.verdict == EmbeddingVerdict::Crossing);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
}

TEST_CASE(
    "boundary embedding: a shared-edge pair folded through each other is never called separate") {
  CHECK(rc::check("B = A's plane plus c l_apex (l_1 - l_2) over an overlapping triangle", [] {
    // A: the flat triangle with corners e0 = (1/2, 2, 0) (apex), e1 = (0,0,0), e2 = (1,0,0);
    // B: degree 2 over (bx, by), (0,0), (1,0), its apex over A, with z = c l_0 (l_1 - l_2):
    // zero on the shared edge e1-e2 (l_0 = 0) and on the median l_1 = l_2, which lies over A,
    // so the two meet along that median: a crossing curve.
    const mpq_class c = rational(*rc::gen::element(-4L, -1L, 1L, 4L), 2);
    const mpq_class bx = rational(*rc::gen::inRange(3, 6), 10),
                    by = rational(*rc::gen::inRange(2, 5), 10);
    TrianglePatch a{2, {}}, b{2, {}};
    const std::array<RawPoint, 3> ca{RawPoint{rational(1, 2), 2, 0}, RawPoint{0, 0, 0},
                                     RawPoint{1, 0, 0}};
    const std::array<RawPoint, 3> cb{RawPoint{bx, by, 0}, RawPoint{0, 0, 0}, RawPoint{1, 0, 0}};
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i + j <= 2; ++i) {
        RawPoint pa, pb;
        for (std::size_t k = 0; k < 3; ++k) {
          pa[k] = ((2 - i - j) * ca[0][k] + i * ca[1][k] + j * ca[2][k]) / 2;
          pb[k] = ((2 - i - j) * cb[0][k] + i * cb[1][k] + j * cb[2][k]) / 2;
        }
        // l_0 l_1 = B_(1,1,0) / 2 and l_0 l_2 = B_(1,0,1) / 2.
        if (i == 1 && j == 0) pb[2] = c / 2;
        if (i == 0 && j == 1) pb[2] = -c / 2;
        a.net.push_back(pa);
        b.net.push_back(pb);
      }
    const Matrix m = *invertible_matrix();
    RC_ASSERT(check_facet_pair(mapped(a, m), mapped(b, m)).verdict != EmbeddingVerdict::Separate);
  }));
}

TEST_CASE("boundary embedding: flat pairs are decided exactly both ways") {
  const TrianglePatch a{1, {RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0}}};
  const TrianglePatch through{1,
                              {RawPoint{rational(1, 4), rational(1, 4), -1},
                               RawPoint{rational(1, 4), rational(1, 4), 1}, RawPoint{2, 2, 0}}};
  const TrianglePatch touching_edge{1, {RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, -1, 0}}};
  CHECK(check_facet_pair(a, through).verdict == EmbeddingVerdict::Crossing);
  CHECK(check_facet_pair(a, touching_edge).verdict == EmbeddingVerdict::Separate);
  CHECK(is_flat(a));
}

namespace {

// The signed volume the four facets of an element enclose (outward for a positive element).
mpq_class boundary_volume(const ElementNet& e) {
  mpq_class v = 0;
  for (int f = 0; f < 4; ++f)
    v += outward_sign(f) * facet_volume_term(TrianglePatch{e.degree, element_facet(e, f)});
  return v;
}

}  // namespace

TEST_CASE("enclosed volume: an affine tetrahedron of any degree encloses det / 6") {
  CHECK(rc::check("sum over facets = det(c1 - c0, c2 - c0, c3 - c0) / 6", [] {
    const int n = *rc::gen::inRange(1, 5);
    std::array<RawPoint, 4> c;
    for (RawPoint& p : c) p = *gen::small_point(8, 4);
    const ElementNet e = gen::affine_element(n, c);
    RawPoint a, b, d;
    for (std::size_t k = 0; k < 3; ++k)
      a[k] = c[1][k] - c[0][k], b[k] = c[2][k] - c[0][k], d[k] = c[3][k] - c[0][k];
    const mpq_class det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                          a[2] * (b[0] * d[1] - b[1] * d[0]);
    RC_ASSERT(boundary_volume(e) == det / 6);
  }));
}

TEST_CASE("enclosed volume: a curved element encloses the integral of det J") {
  // H(u, v, w) = (x(u), v, w), x' = (1 - 2u)^2 + 1/20: volume = int x'(u) (1 - u)^2 / 2 du
  // = 3/40 (by hand: the slice at u is a right triangle of legs 1 - u).
  std::vector<double> coords;
  std::vector<RawPoint> nodes;
  const mpq_class e = rational(1, 20);
  for_each_index4(3, [&](const Index4& a) {
    const mpq_class u = rational(a[0], 3), v = rational(a[1], 3), w = rational(a[2], 3);
    for (std::size_t k = 0; k < 3; ++k) coords.push_back(a[k] / 3.0);
    nodes.push_back(RawPoint{(1 + e) * u - 2 * u * u + rational(4, 3) * u * u * u, v, w});
  });
  const ElementNet bump = LagrangeToBernstein(3, coords).convert(nodes);
  CHECK(boundary_volume(bump) == rational(3, 40));
}

TEST_CASE("the volume filter encloses the exact volume term, degrees 1 to 7") {
  // facet_volume_filtered (bounded doubles, its product weights from per-degree tables) against
  // facet_volume_term (mpq, weights from factorials): the exact value lies in the enclosure.
  CHECK(rc::check("exact term in the filter's enclosure", [] {
    const int n = *rc::gen::element(1, 2, 3, 4, 5, 6, 7);
    TrianglePatch f{n, {}};
    for (std::size_t k = 0; k < simplex2_count(n); ++k) f.net.push_back(*gen::small_point(64, 7));
    const auto filtered = facet_volume_filtered(f);
    RC_ASSERT(filtered.has_value());
    const auto [lo, hi] = filtered->enclosure();
    const mpq_class exact = facet_volume_term(f);
    RC_ASSERT(mpq_class(lo) <= exact);
    RC_ASSERT(exact <= mpq_class(hi));
    RC_CLASSIFY(true, "degree " + std::to_string(n));
  }));
}

TEST_CASE(
    "tetrahedra lying on one another: the boundary check stops at the crossing witness limit") {
  // 150 tetrahedra, each with corners of its own, at pseudo-random points of a 1/1009 lattice
  // in the unit cube: every tetrahedron's four facets close up on their own (closed, 150
  // components), and facets of different tetrahedra cross far more than 1,000 times (the
  // pieces lie on one another).
  std::mt19937 random(20261222);
  std::uniform_int_distribution<long> coordinate(0, 1008);
  std::vector<ElementNet> nets;
  std::vector<std::size_t> tags;
  for (std::size_t t = 0; t < 150; ++t) {
    std::array<RawPoint, 4> c;
    for (RawPoint& p : c)
      for (auto& x : p) x = rational(coordinate(random), 1009);
    nets.push_back(gen::affine_element(1, c));
    tags.push_back(t + 1);
  }
  const std::vector<bool> pairwise(nets.size(), false);
  const NetsView view(nets, tags, pairwise);
  const FacetCheck facets = check_facets(view);
  REQUIRE(facets.failures.empty());
  REQUIRE(facets.boundary.size() == 4 * nets.size());
  // The pairs of boundary facets whose exact boxes meet: at most the pairs the check's
  // outward-rounded boxes give, all of which a pass without the limit would test.
  std::vector<Box> boxes;
  for (const BoundaryFacet& f : facets.boundary) {
    const auto points = element_facet(nets[f.element_index], f.facet);
    Box box{points[0], points[0]};
    for (const RawPoint& p : points)
      for (std::size_t c = 0; c < 3; ++c) {
        box.lo[c] = std::min(box.lo[c], p[c]);
        box.hi[c] = std::max(box.hi[c], p[c]);
      }
    boxes.push_back(box);
  }
  const std::size_t all_pairs = AabbTree(boxes).meeting_pairs().size();
  std::vector<std::pair<std::size_t, std::size_t>> first;
  std::optional<BoundaryCheck> one;
  for (unsigned threads : {1u, 2u, 3u}) {
    CAPTURE(threads);
    const BoundaryCheck b = check_boundary(view, facets.boundary, threads);
    CHECK(b.closed);
    CHECK(b.components == nets.size());
    CHECK(b.stopped);
    CHECK(b.checked);
    CHECK_FALSE(b.embedded);
    REQUIRE(b.crossing.size() == kCrossingWitnessLimit);
    for (const auto& [i, j] : b.crossing)
      CHECK(facets.boundary[i].element_index != facets.boundary[j].element_index);
    if (first.empty()) first = b.crossing;
    CHECK(b.crossing == first);
    // The counts of one serial pass that stops at the limit-th crossing pair, on any threads:
    // fewer pairs tested than the boxes give.
    if (!one) one = b;
    CHECK(b.pairs_tested == one->pairs_tested);
    CHECK(b.pairs_by_filter == one->pairs_by_filter);
    CHECK(b.undecided == one->undecided);
    CHECK(b.pairs_tested < all_pairs);
  }
}
