// SPDX-License-Identifier: AGPL-3.0-or-later
// The floating-point filters in front of the exact mesh checks (issue 14, speed): the
// enclosure of a bounded double contains the exact value; the embedding filter
// (embedding_filter.h) proves pairs the exact test also proves, cannot decide what lies below
// its error bound (the exact test then does), and never calls a crossing pair separate; the
// flatness filter only ever says "curved" for curved nets.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <cmath>
#include <map>

#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/boundary_embedding.h"
#include "certify/checks/embedding_filter.h"
#include "certify/checks/fixed_vector.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/overlaps.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;
using gen::rational;

namespace {

std::vector<BoundedPoint> bounded(const TrianglePatch& t) {
  std::vector<BoundedPoint> out;
  for (const RawPoint& p : t.net) {
    BoundedPoint q;
    for (std::size_t k = 0; k < 3; ++k) q[k] = *bounded_input(p[k]);
    out.push_back(q);
  }
  return out;
}

// A double m 2^e with a random 20-bit mantissa, e in [-30, 30], random sign (exact in mpq).
rc::Gen<double> scaled_double() {
  return rc::gen::exec([] {
    const double m = *rc::gen::inRange(1, 1 << 20);
    const int e = *rc::gen::inRange(-30, 31);
    return (*rc::gen::arbitrary<bool>() ? 1 : -1) * std::ldexp(m, e - 20);
  });
}

// The flat triangle (0,0,z) (1,0,z) (0,1,z) shifted by (dx, dy), as a net of degree n.
TrianglePatch flat_at(int n, double z, double dx) {
  TrianglePatch t{n, {}};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i)
      t.net.push_back(RawPoint{mpq_class(dx) + rational(i, n), rational(j, n), mpq_class(z)});
  return t;
}

// A curved graph z = sum c_ij B_ij over the triangle with the given xy corners.
TrianglePatch graph(int n, const std::array<std::array<mpq_class, 2>, 3>& c,
                    const std::function<mpq_class(int, int)>& z) {
  TrianglePatch t{n, {}};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      RawPoint p;
      for (std::size_t k = 0; k < 2; ++k)
        p[k] = ((n - i - j) * c[0][k] + i * c[1][k] + j * c[2][k]) / n;
      p[2] = z(i, j);
      t.net.push_back(p);
    }
  return t;
}

// Inside a property: s's enclosure contains `exact`, and a sign s claims is exact's sign
// (counted in `branch` as claimed or left to the exact path).
void check_enclosure(const BoundedDouble& s, const mpq_class& exact,
                     std::map<std::string, int>& branch) {
  const auto e = s.enclosure();
  RC_ASSERT(mpq_class(e[0]) <= exact);
  RC_ASSERT(exact <= mpq_class(e[1]));
  const auto sign = s.sign_if_certain();
  if (sign) RC_ASSERT(*sign == sgn(exact));
  ++branch[sign ? "sign certain" : "sign left to the exact path"];
}

}  // namespace

TEST_CASE(
    "bounded doubles: the enclosure contains the exact sum of products; claimed signs are right") {
  std::map<std::string, int> branch;
  CHECK(rc::check("lo <= sum a_i b_i <= hi, exactly, with cancellation", [&] {
    const int terms = *rc::gen::inRange(1, 12);
    BoundedDouble s(0);
    mpq_class exact = 0;
    for (int t = 0; t < terms; ++t) {
      const double a = *scaled_double(), b = *scaled_double();
      s.add_product(BoundedDouble::exact(a), BoundedDouble::exact(b));
      exact += mpq_class(a) * mpq_class(b);
      if (*rc::gen::inRange(0, 3) == 0) {  // a near-cancelling term: -a (b + one ulp)
        const double b2 = std::nextafter(b, INFINITY);
        s.add_product(BoundedDouble::exact(-a), BoundedDouble::exact(b2));
        exact -= mpq_class(a) * mpq_class(b2);
      }
    }
    check_enclosure(s, exact, branch);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
}

TEST_CASE("bounded doubles from inputs below the filter's range enclose the exact value") {
  // Inputs of every kind the filters make (bounded_double.h): exact doubles (exact_input),
  // doubles within one ulp of the quantity (rounded_input: a difference of two doubles rounded
  // once) and truncated rationals (bounded_input), each drawn in the range or below it (down
  // to subnormals, and rationals whose double is 0). Sums of products of them, against mpq.
  std::map<std::string, int> branch;
  const auto tiny = [] {
    return rc::gen::exec([] {
      const double m = *rc::gen::inRange(1, 1 << 20);
      // m 2^e below 2^-60: half of them above 2^-114, where near_zero's magnitude is 2^53 |x|
      // (Gmsh's -1.5e-32 is there), the others down to subnormals (magnitude 2^-60).
      const int e = *rc::gen::arbitrary<bool>() ? *rc::gen::inRange(-134, -80)
                                                : *rc::gen::inRange(-1094, -80);
      return (*rc::gen::arbitrary<bool>() ? 1 : -1) * std::ldexp(m, e);
    });
  };
  CHECK(rc::check("lo <= sum a_i b_i <= hi with inputs below the range", [&] {
    const int terms = *rc::gen::inRange(1, 8);
    BoundedDouble s(0);
    mpq_class exact = 0;
    for (int t = 0; t < terms; ++t) {
      std::array<BoundedDouble, 2> in;
      std::array<mpq_class, 2> q;
      for (std::size_t k = 0; k < 2; ++k) {
        const bool below = *rc::gen::arbitrary<bool>();
        const double x = below ? *tiny() : *scaled_double();
        switch (*rc::gen::inRange(0, 3)) {
          case 0:  // exactly x
            in[k] = *exact_input(x);
            q[k] = mpq_class(x);
            ++branch[below ? "exact input below the range" : "exact input"];
            break;
          case 1: {  // the difference of y and z = y - x, rounded once (both small if x is)
            const double y = below ? *tiny() : *scaled_double(), z = y - x, d = y - z;
            in[k] = *rounded_input(d);
            q[k] = mpq_class(y) - mpq_class(z);
            ++branch[below_filter_range(d) ? "difference below the range" : "difference"];
            break;
          }
          default: {  // a rational: x plus a little, down to below the smallest subnormal
            const mpq_class r = mpq_class(x) + mpq_class(x) / 1000 / *rc::gen::inRange(1, 1000);
            const mpq_class value =
                *rc::gen::inRange(0, 5) == 0 ? r / mpq_class(mpz_class(1) << 1200) : r;
            in[k] = *bounded_input(value);
            q[k] = value;
            ++branch[value.get_d() == 0 ? "rational under every double" : "rational"];
          }
        }
      }
      for (std::size_t k = 0; k < 2; ++k) {  // each input alone encloses its quantity
        const auto one = in[k].enclosure();
        RC_ASSERT(mpq_class(one[0]) <= q[k]);
        RC_ASSERT(q[k] <= mpq_class(one[1]));
      }
      s.add_product(in[0], in[1]);
      exact += q[0] * q[1];
    }
    check_enclosure(s, exact, branch);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
  CHECK(branch["difference below the range"] > 0);
  CHECK(branch["rational under every double"] > 0);
  // A value above the range is still refused.
  CHECK_FALSE(exact_input(0x1p61).has_value());
  CHECK_FALSE(rounded_input(-0x1p61).has_value());
  CHECK_FALSE(bounded_input(mpq_class(mpz_class(1) << 70)).has_value());
}

TEST_CASE("embedding filter: decides separate curved facets, as the exact test does") {
  // Two curved graphs over triangles sharing the edge (0,0)-(1,0), one above and one below it.
  const auto za = [](int i, int j) { return rational(i * j + 1, 8); };
  const auto zb = [](int i, int j) { return j == 0 ? rational(1, 8) : rational(-i - j, 8); };
  const TrianglePatch a = graph(2, {{{0, 0}, {1, 0}, {rational(1, 2), 1}}}, za);
  const TrianglePatch b = graph(2, {{{0, 0}, {1, 0}, {rational(1, 2), -1}}}, zb);
  REQUIRE(facet_contact(a, b).edge.has_value());
  CHECK(separate_by_filter(bounded(a), bounded(b), 2, facet_contact(a, b)));
  CHECK(check_facet_pair(a, b).verdict == EmbeddingVerdict::Separate);
  // Far apart: no contact, a separating plane.
  const TrianglePatch far = flat_at(2, 5, 0);
  CHECK(facet_contact(a, far).vertices.empty());
  CHECK(separate_by_filter(bounded(a), bounded(far), 2, facet_contact(a, far)));
  CHECK(flat_by_filter(bounded(a), 2) == std::optional<bool>(false));
  CHECK(!is_flat(a));
}

TEST_CASE("embedding filter: a one-ulp gap is below its bound; the exact test decides") {
  const double z = 1, above = std::nextafter(1.0, 2.0);
  const TrianglePatch low = flat_at(1, z, 0), high = flat_at(1, above, 0.25);
  CHECK(facet_contact(low, high).vertices.empty());
  CHECK_FALSE(separate_by_filter(bounded(low), bounded(high), 1, facet_contact(low, high)));
  CHECK(check_facet_pair(low, high).verdict == EmbeddingVerdict::Separate);
  // The same at degree 3 (curved code path of the exact check, flat nets).
  const TrianglePatch low3 = flat_at(3, z, 0), high3 = flat_at(3, above, 0.25);
  CHECK_FALSE(separate_by_filter(bounded(low3), bounded(high3), 3, facet_contact(low3, high3)));
  CHECK(check_facet_pair(low3, high3).verdict == EmbeddingVerdict::Separate);
  // Flat nets: the flatness filter cannot call them flat, the exact test does.
  CHECK_FALSE(flat_by_filter(bounded(low3), 3).has_value());
  CHECK(is_flat(low3));
}

TEST_CASE("embedding filter against the exact test on random pairs") {
  std::map<std::string, int> branch;
  CHECK(rc::check("filter Separate => exact Separate; crossing pairs never filtered", [&] {
    const int n = *rc::gen::inRange(1, 5);
    const int kind = *rc::gen::inRange(0, 4);  // 0 edge, 1 corner, 2 apart, 3 crossing
    const auto random_z = [&](int range, int den) {
      std::map<std::pair<int, int>, mpq_class> z;
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i + j <= n; ++i)
          z[{i, j}] = rational(*rc::gen::inRange(-range, range + 1), den);
      return z;
    };
    auto z1 = random_z(4, 8), z2 = random_z(4, 8);
    const mpq_class ax = rational(*rc::gen::inRange(-4, 9), 4),
                    ay = rational(*rc::gen::inRange(1, 9), 4);
    const mpq_class bx = rational(*rc::gen::inRange(-4, 9), 4),
                    by = -rational(*rc::gen::inRange(1, 9), 4);
    std::array<std::array<mpq_class, 2>, 3> t1{{{0, 0}, {1, 0}, {ax, ay}}};
    std::array<std::array<mpq_class, 2>, 3> t2{{{0, 0}, {1, 0}, {bx, by}}};
    if (kind == 0)
      for (int i = 0; i <= n; ++i) z2[{i, 0}] = z1[{i, 0}];
    if (kind == 1) {
      t2 = {{{0, 0}, {-1, 0}, {-ax, -ay}}};
      z2[{0, 0}] = z1[{0, 0}];
    }
    if (kind == 2) t2 = {{{3, 3}, {4, 3}, {3, 4}}};
    if (kind == 3) {  // b's corners below and above a, inside a's footprint (no shared corner)
      t1 = {{{-2, -2}, {3, -2}, {-2, 3}}};
      z1 = random_z(1, 8);
      t2 = {{{0, 0}, {rational(1, 2), 0}, {0, rational(1, 2)}}};
      z2 = random_z(1, 8);
      z2[{0, 0}] = 1;
      z2[{n, 0}] = -1;
    }
    const TrianglePatch a = graph(n, t1, [&](int i, int j) { return z1[{i, j}]; });
    const TrianglePatch b = graph(n, t2, [&](int i, int j) { return z2[{i, j}]; });
    const bool filtered = separate_by_filter(bounded(a), bounded(b), n, facet_contact(a, b));
    const EmbeddingVerdict exact = check_facet_pair(a, b).verdict;
    static const char* const kinds[] = {"edge", "corner", "apart", "crossing"};
    ++branch[std::string(kinds[kind]) +
             (filtered ? ": filter proved it" : ": left to the exact test")];
    if (filtered) RC_ASSERT(exact == EmbeddingVerdict::Separate);
    if (kind == 3) RC_ASSERT(!filtered);
    if (kind == 3) RC_ASSERT(exact != EmbeddingVerdict::Separate);
  }));
  for (const auto& [what, count] : branch) MESSAGE(what << ": " << count);
}

TEST_CASE("filter inputs: an underflowing rational is not zero, exact boxes are rounded outward") {
  // A rational whose double is 0 enters as near_zero: value 0 with a bound, never an exact 0.
  mpq_class tiny(1);
  tiny /= mpq_class(mpz_class(1) << 1100);  // 2^-1100: its double is 0
  CHECK(tiny.get_d() == 0);
  for (const mpq_class& q : {tiny, mpq_class(-tiny), mpq_class(mpq_class(1, 3) * tiny)}) {
    const auto b = bounded_input(q);
    REQUIRE(b.has_value());
    CHECK(b->value == 0);
    CHECK_FALSE(b->sign_if_certain().has_value());
    const auto e = b->enclosure();
    CHECK(mpq_class(e[0]) < q);
    CHECK(q < mpq_class(e[1]));
  }
  const auto zero = bounded_input(mpq_class(0));
  REQUIRE(zero.has_value());
  CHECK(zero->magnitude == 0);
  const auto third = bounded_input(mpq_class(1, 3));
  REQUIRE(third.has_value());
  const auto e = third->enclosure();
  CHECK(mpq_class(e[0]) < mpq_class(1, 3));
  CHECK(mpq_class(1, 3) < mpq_class(e[1]));
  const Box exact{RawPoint{mpq_class(1, 3), mpq_class(-2, 7), 0},
                  RawPoint{mpq_class(2, 3), 5, mpq_class(1, 10)}};
  const DoubleBox d = enclosing(exact);
  for (std::size_t c = 0; c < 3; ++c) {
    CHECK(mpq_class(d.lo[c]) <= exact.lo[c]);
    CHECK(exact.hi[c] <= mpq_class(d.hi[c]));
  }
}

namespace {

// One order-2 tetrahedron whose nodes are the affine images of the reference lattice, each
// rounded to a double: x = c0 + u (c1 - c0) + v (c2 - c0) + w (c3 - c0).
bzg::MshFile affine_order2(const std::array<std::array<double, 3>, 4>& c) {
  const std::vector<std::array<double, 3>> reference{
      {0, 0, 0},  {1, 0, 0},  {0, 1, 0},   {0, 0, 1},   {.5, 0, 0},
      {0, .5, 0}, {0, 0, .5}, {.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}};
  bzg::MshFile m;
  bzg::MshTetrahedra block;
  block.type = bzg::MshElementType{11, "Tetrahedron 10", 2, 10, {}};
  for (std::size_t k = 0; k < reference.size(); ++k) {
    const auto& r = reference[k];
    block.type.local_coords.insert(block.type.local_coords.end(), r.begin(), r.end());
    std::array<double, 3> x{};
    for (std::size_t d = 0; d < 3; ++d)
      x[d] = c[0][d] + r[0] * (c[1][d] - c[0][d]) + r[1] * (c[2][d] - c[0][d]) +
             r[2] * (c[3][d] - c[0][d]);
    m.coordinates.push_back(x);
    block.nodes.push_back(k);
  }
  block.tags = {1};
  m.tetrahedra.push_back(block);
  return m;
}

}  // namespace

TEST_CASE("straightness on the nodes, exactly, as on the exact net") {
  // Dyadic corners: every node is exactly its lattice point, and the test on the nodes finds
  // it straight.
  const bzg::MshFile dyadic = affine_order2({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.5, 1}}});
  const MshView a(dyadic);
  CHECK(a.pairwise(0));
  CHECK(is_straight(a.exact(0)));
  // Corners 0.1, 0.7, ...: the midpoints are rounded (off the lattice by less than an ulp):
  // not straight, as on the exact net.
  const bzg::MshFile rounded =
      affine_order2({{{0.1, 0.2, 0.3}, {0.7, 0.2, 0.3}, {0.1, 0.9, 0.3}, {0.1, 0.2, 1.3}}});
  const MshView b(rounded);
  CHECK_FALSE(b.pairwise(0));
  CHECK_FALSE(is_straight(b.exact(0)));
  // A node moved by a visible amount.
  bzg::MshFile moved = dyadic;
  moved.coordinates[4][2] += 0.125;
  const MshView c(moved);
  CHECK_FALSE(c.pairwise(0));
  CHECK_FALSE(is_straight(c.exact(0)));
}

TEST_CASE("straightness on the nodes across the subnormal boundary (from review)") {
  // Coordinates on both sides of 2^-1022 within one axis: a subnormal's exponent read one off
  // (split_double) would halve it against its normal neighbours and call this element curved.
  const double a = std::ldexp(1, -1020), b = std::ldexp(1, -1024), c = std::ldexp(1, -1025);
  const bzg::MshFile straight = affine_order2({{{0, 0, 0}, {a, 0, 0}, {0, a, 0}, {b, c, a}}});
  REQUIRE(std::fpclassify(straight.coordinates[3][0]) == FP_SUBNORMAL);
  const MshView s(straight);
  CHECK(s.pairwise(0));
  CHECK(is_straight(s.exact(0)));
  bzg::MshFile nudged = straight;  // a mid-edge node one ulp off
  nudged.coordinates[9][0] = std::nextafter(nudged.coordinates[9][0], 1.0);
  const MshView t(nudged);
  CHECK_FALSE(t.pairwise(0));
  CHECK_FALSE(is_straight(t.exact(0)));
}

TEST_CASE("straightness on the nodes agrees with the exact net at every magnitude") {
  // The test on the nodes (mesh_view.cpp: a 128-bit sum while the nodes' exponents span at
  // most 64, GMP beyond) against is_straight on the exact Bernstein net (mpq). Corners
  // are random integers scaled by 2^e: midpoints are exact (straight) unless the sum rounds,
  // and wide exponent ranges within an element reach the GMP path.
  CHECK(rc::check("MshView straightness == is_straight(exact net)", [] {
    // Down to subnormals (below 2^-1022) and underflow to zero, up to 2^1000 and more.
    const int base = *rc::gen::element(-1090, -1060, -1030, -1000, -60, 0, 60, 900);
    const int spread = *rc::gen::element(0, 8, 60, 200);
    const int bits = *rc::gen::element(4, 20, 53);  // mantissas: short ones add exactly
    std::array<std::array<double, 3>, 4> c{};
    for (auto& corner : c)
      for (double& x : corner) {
        const long m = *rc::gen::inRange(-(1L << bits) + 1, 1L << bits);
        x = std::ldexp(static_cast<double>(m), base + *rc::gen::element(0, spread / 2, spread));
      }
    RC_PRE(std::all_of(c.begin(), c.end(), [](const auto& p) {
      return std::all_of(p.begin(), p.end(), [](double x) { return std::isfinite(x); });
    }));
    bzg::MshFile mesh = affine_order2(c);
    const bool moved = *rc::gen::element(false, false, false, true);
    if (moved) {  // one mid-edge node one ulp off
      auto& x = mesh.coordinates[*rc::gen::inRange<std::size_t>(4, 10)][0];
      x = std::nextafter(x, INFINITY);
    }
    const MshView view(mesh);
    const bool straight = is_straight(view.exact(0));
    RC_ASSERT(view.pairwise(0) == straight);
    RC_CLASSIFY(straight, "straight");
    RC_CLASSIFY(spread > 64, "exponents spread over more than 64");
    RC_CLASSIFY(std::any_of(mesh.coordinates.begin(), mesh.coordinates.end(),
                            [](const auto& p) {
                              return std::any_of(p.begin(), p.end(), [](double x) {
                                return x != 0 && std::fpclassify(x) == FP_SUBNORMAL;
                              });
                            }),
                "a subnormal coordinate");
    RC_CLASSIFY(moved, "a node moved by an ulp");
  }));
}

TEST_CASE("FixedVector holds what a std::vector would, and refuses to grow past its capacity") {
  CHECK(rc::check("pushes, resizes, copies and comparisons as std::vector's",
                  [](const std::vector<int>& a, const std::vector<int>& b, std::uint8_t cut) {
    constexpr std::size_t kCapacity = 12;
    const auto fill = [](const std::vector<int>& v, FixedVector<int, kCapacity>& f) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i < kCapacity) {
          f.push_back(v[i]);
        } else {
          RC_ASSERT_THROWS_AS(f.push_back(v[i]), std::length_error);
          return std::vector<int>(v.begin(), v.begin() + static_cast<long>(kCapacity));
        }
      }
      return v;
    };
    FixedVector<int, kCapacity> fa, fb;
    const std::vector<int> va = fill(a, fa), vb = fill(b, fb);
    RC_ASSERT(std::vector<int>(fa.begin(), fa.end()) == va);
    RC_ASSERT((fa == fb) == (va == vb));
    RC_ASSERT((fa < fb) == (va < vb));
    const FixedVector<int, kCapacity> copy = fa;
    RC_ASSERT(copy == fa);
    FixedVector<int, kCapacity> assigned = fb;  // over a larger or a smaller one, and itself
    assigned = fa;
    RC_ASSERT(assigned == fa);
    assigned = *&assigned;
    RC_ASSERT(assigned == fa);
    const std::span<const int> view = fa;
    RC_ASSERT(view.size() == va.size());
    const std::size_t size = cut % (kCapacity + 2);
    if (size > kCapacity) {
      RC_ASSERT_THROWS_AS(fa.resize(size), std::length_error);
    } else {
      std::vector<int> grown = va;
      grown.resize(size);
      fa.resize(size);
      RC_ASSERT(std::vector<int>(fa.begin(), fa.end()) == grown);
    }
    RC_CLASSIFY(a.size() > kCapacity, "past the capacity");
  }));
}
