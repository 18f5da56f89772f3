// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <random>

#include "certify/bernstein/evaluate.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/lagrange_filter.h"
#include "certify/checks/regularity.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;

namespace {

// Reference coordinates (u, v, w) = (i, j, k)/n of the lattice, in storage order, then
// permuted by `order_of_nodes` (a node order as some tool might use).
std::vector<double> lattice_coords(int n, const std::vector<std::size_t>& order_of_nodes) {
  std::vector<Index4> lattice;
  for_each_index4(n, [&](const Index4& a) { lattice.push_back(a); });
  std::vector<double> out;
  for (std::size_t k : order_of_nodes)
    for (std::size_t c = 0; c < 3; ++c) out.push_back(static_cast<double>(lattice[k][c]) / n);
  return out;
}

std::vector<std::size_t> shuffled(std::size_t count, unsigned seed) {
  std::vector<std::size_t> p(count);
  for (std::size_t i = 0; i < count; ++i) p[i] = i;
  std::shuffle(p.begin(), p.end(), std::mt19937(seed));
  return p;
}

}  // namespace

TEST_CASE("Lagrange nodes of any node order give the Bezier net that interpolates them") {
  CHECK(rc::check("convert(nodes) evaluated at node k's lattice point = node k, orders 1-6", [] {
    const ElementNet h = *gen::perturbed_element(1, 6);
    const int n = h.degree;
    const auto perm = shuffled(simplex3_count(n), *rc::gen::inRange(0u, 1000u));
    const LagrangeToBernstein conversion(n, lattice_coords(n, perm));
    std::vector<RawPoint> nodes;
    for (std::size_t k = 0; k < perm.size(); ++k) {
      const Index4& a = conversion.lattice(k);
      nodes.push_back(evaluate_tet(h.points, n,
                                   {gen::rational(a[0], n), gen::rational(a[1], n),
                                    gen::rational(a[2], n), gen::rational(a[3], n)}));
    }
    const ElementNet net = conversion.convert(nodes);
    RC_ASSERT(net.points == h.points);  // interpolation at the lattice is unique
  }));
}

TEST_CASE("the filter's conversion brackets the exact control points") {
  CHECK(rc::check("|bounded - exact| <= 1.25 d u magnitude", [] {
    const int n = *rc::gen::inRange(1, 6);
    const auto perm = shuffled(simplex3_count(n), 7);
    const LagrangeToBernstein conversion(n, lattice_coords(n, perm));
    std::vector<std::array<double, 3>> doubles;
    std::vector<RawPoint> exact;
    for (std::size_t k = 0; k < perm.size(); ++k) {
      const RawPoint p = *gen::small_point(64, 16);
      doubles.push_back({p[0].get_d(), p[1].get_d(), p[2].get_d()});
      exact.push_back(p);  // p/16 is exactly representable, so the doubles are exact
    }
    const auto bounded = conversion.convert_bounded([&](std::size_t k) -> const std::array<double, 3>& {
      return doubles[k];
    });
    RC_ASSERT(bounded.has_value());
    const ElementNet net = conversion.convert(exact);
    for (std::size_t r = 0; r < net.points.size(); ++r)
      for (std::size_t d = 0; d < 3; ++d) {
        const BoundedDouble& b = (*bounded)[d][r];
        const mpq_class err = abs(mpq_class(b.value) - net.points[r][d]);
        RC_ASSERT(err <= mpq_class(1.25 * b.depth * 0x1p-53 * b.magnitude));
      }
  }));
}

TEST_CASE("reference nodes that are not a complete lattice are rejected") {
  std::vector<double> coords = lattice_coords(2, shuffled(10, 1));
  CHECK_THROWS_AS(LagrangeToBernstein(2, std::vector<double>(coords.begin(), coords.end() - 3)),
                  std::invalid_argument);
  std::copy(coords.begin(), coords.begin() + 3, coords.begin() + 3);  // a node twice
  CHECK_THROWS_AS(LagrangeToBernstein(2, coords), std::invalid_argument);
  CHECK_THROWS_AS(LagrangeToBernstein(1, {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 2, 2}), std::invalid_argument);
}

TEST_CASE(
    "the exact inverse times M is the identity on every order, with zeros where it has none") {
  // M[k][alpha] = B_alpha(a_k / n) = n!/alpha! prod (a_kp / n)^alpha_p, built here from
  // factorials (not the library's multinomial), for each supported order in a shuffled node
  // order; the inverse's exact entries (lagrange.cpp's Gauss-Jordan) must give M M^-1 = I,
  // and nonzero_rows(node) must list exactly the rows where column `node` is nonzero.
  const auto factorial = [](int m) {
    mpz_class f = 1;
    for (int i = 2; i <= m; ++i) f *= i;
    return f;
  };
  for (int n = 1; n <= kMaxCertifyDegree; ++n) {
    CAPTURE(n);
    const std::size_t count = simplex3_count(n);
    const LagrangeToBernstein conversion(n, lattice_coords(n, shuffled(count, 100 + n)));
    std::vector<Index4> alphas;
    for_each_index4(n, [&](const Index4& a) { alphas.push_back(a); });
    std::vector<mpq_class> m(count * count), inverse(count * count);
    for (std::size_t k = 0; k < count; ++k)
      for (std::size_t c = 0; c < count; ++c) {
        const Index4& a = conversion.lattice(k);
        const Index4& alpha = alphas[c];
        mpq_class b = factorial(n);
        for (std::size_t p = 0; p < 4; ++p) {
          b /= factorial(alpha[p]);
          for (int r = 0; r < alpha[p]; ++r) b *= mpq_class(a[p]) / n;
        }
        m[k * count + c] = b;
        inverse[c * count + k] = conversion.exact_inverse_entry(c, k);
      }
    bool identity = true, pattern = true;
    for (std::size_t r = 0; r < count; ++r)
      for (std::size_t c = 0; c < count; ++c) {
        mpq_class sum = 0;
        for (std::size_t i = 0; i < count; ++i) sum += m[r * count + i] * inverse[i * count + c];
        identity = identity && sum == (r == c ? 1 : 0);
      }
    for (std::size_t node = 0; node < count; ++node) {
      const std::vector<std::size_t>& rows = conversion.nonzero_rows(node);
      for (std::size_t r = 0; r < count; ++r)
        pattern = pattern && (sgn(inverse[r * count + node]) != 0) ==
                                 (std::find(rows.begin(), rows.end(), r) != rows.end());
    }
    CHECK(identity);
    CHECK(pattern);
  }
}

TEST_CASE("the translated conversion brackets the exact control points minus node 0") {
  // Nodes far from the origin (offsets up to 2^20) with non-dyadic coordinates rounded to
  // doubles: the differences to node 0 are themselves rounded, the case the bound must cover.
  CHECK(rc::check("|bounded - (exact - node 0)| <= 1.25 d u magnitude", [] {
    const int n = *rc::gen::inRange(1, 7);
    const auto perm = shuffled(simplex3_count(n), 11);
    const LagrangeToBernstein conversion(n, lattice_coords(n, perm));
    const long offset = *rc::gen::inRange(-(1L << 20), 1L << 20);
    std::vector<std::array<double, 3>> doubles;
    std::vector<RawPoint> exact;
    for (std::size_t k = 0; k < perm.size(); ++k) {
      const RawPoint p = *gen::small_point(64, 1000);
      const std::array<double, 3> x{offset + p[0].get_d(), p[1].get_d() - offset, p[2].get_d()};
      doubles.push_back(x);
      exact.push_back({mpq_class(x[0]), mpq_class(x[1]), mpq_class(x[2])});  // the doubles, exactly
    }
    const auto bounded = conversion.convert_bounded_translated(
        [&](std::size_t k) -> const std::array<double, 3>& { return doubles[k]; });
    RC_ASSERT(bounded.has_value());
    const ElementNet net = conversion.convert(exact);
    for (std::size_t r = 0; r < net.points.size(); ++r)
      for (std::size_t d = 0; d < 3; ++d) {
        const BoundedDouble& b = (*bounded)[d][r];
        const mpq_class err = abs(mpq_class(b.value) - (net.points[r][d] - exact[0][d]));
        RC_ASSERT(err <= mpq_class(1.25 * b.depth * 0x1p-53 * b.magnitude));
      }
  }));
}

TEST_CASE("translated, the filter decides small elements far from the origin") {
  // A straight order-4 element of size about 1/100 at distance up to 2^10 from the origin, its
  // nodes rounded to doubles: det J is the constant 6 |volume| > 0, so Regular is the exact
  // verdict. Untranslated, the bound grows with (distance / size)^3 and the filter rarely
  // decides; translated it decides (both counts printed).
  int translated_decided = 0, plain_decided = 0;
  CHECK(rc::check("translated decides Regular; the plain conversion decides no more often", [&] {
    const int n = 4;
    const LagrangeToBernstein conversion(n, lattice_coords(n, shuffled(simplex3_count(n), 3)));
    const long offset = *rc::gen::inRange(1L, 1L << 10);
    const mpq_class size(1, 100);
    const std::array<RawPoint, 4> corners{RawPoint{mpq_class(offset), mpq_class(offset), mpq_class(0)},
                                          RawPoint{offset + size, mpq_class(offset), mpq_class(0)},
                                          RawPoint{mpq_class(offset), offset + size, mpq_class(0)},
                                          RawPoint{mpq_class(offset), mpq_class(offset), size}};
    std::vector<std::array<double, 3>> doubles;
    for (std::size_t k = 0; k < conversion.num_nodes(); ++k) {
      const Index4& a = conversion.lattice(k);  // a[3] weighs corner 0 (storage convention)
      std::array<double, 3> x{};
      for (std::size_t d = 0; d < 3; ++d) {
        const mpq_class v = (a[3] * corners[0][d] + a[0] * corners[1][d] + a[1] * corners[2][d] +
                             a[2] * corners[3][d]) / n;
        x[d] = v.get_d();
      }
      doubles.push_back(x);
    }
    const auto node = [&](std::size_t k) -> const std::array<double, 3>& { return doubles[k]; };
    const auto decided = [&](const std::optional<Coords<BoundedDouble>>& c) {
      return c && classify_filtered(jacobian_scaled(*c, n)) == FilterOutcome::Regular;
    };
    const bool t = decided(conversion.convert_bounded_translated(node));
    const bool p = decided(conversion.convert_bounded(node));
    translated_decided += t;
    plain_decided += p;
    RC_ASSERT(t);
    RC_ASSERT(t || !p);
  }));
  MESSAGE("decided by the filter: translated " << translated_decided << ", untranslated " << plain_decided);
}

TEST_CASE("the fast Lagrange filter is the BoundedDouble filter, value for value") {
  // Curved elements of orders 1-7 (lattice nodes moved by up to `bend` of the element's size;
  // unmoved, nodes share coordinates with node 0), in a random node order, up to 2^20 from the
  // origin, some with node coordinates set equal to node 0's: a zero difference is a skipped
  // term, where D_gamma may exceed the running depth; some at the origin with coordinates
  // below the filter's range where the lattice has 0 (as Gmsh writes points on a symmetry
  // plane: -1.5e-32; also subnormals and values just below 2^-60), which enter as near_zero
  // (bounded_double.h). Checked: the same
  // values and magnitudes bit for bit, D_gamma >= the running depth (equal when nothing is
  // skipped), "regular" only where the BoundedDouble filter says Regular (the same verdict when
  // nothing is skipped), and, up to order 4, the exact certificate agrees (use_filter off).
  int regular = 0, not_proven = 0, skipped_terms = 0, exact_checked = 0, tiny_elements = 0;
  CHECK(rc::check("fast filter == BoundedDouble filter", [&] {
    const int n = *rc::gen::inRange(1, kMaxCertifyDegree + 1);
    const LagrangeToBernstein conversion(n, lattice_coords(n, shuffled(simplex3_count(n), *rc::gen::inRange(0u, 1000u))));
    const LagrangeJacobianFilter filter(conversion);
    const bool tiny = *rc::gen::inRange(0, 4) == 0;
    const double offset = tiny ? 0.0 : *rc::gen::inRange(-(1 << 20), 1 << 20) + 0.3;
    const double bend = *rc::gen::element(0.0, 0.02, 0.2, 0.6);
    const bool equal_coordinates = *rc::gen::arbitrary<bool>();
    std::vector<std::array<double, 3>> nodes;
    bool skipped = false;
    for (std::size_t k = 0; k < conversion.num_nodes(); ++k) {
      const Index4& a = conversion.lattice(k);
      std::array<double, 3> x{};
      for (std::size_t d = 0; d < 3; ++d) {
        const double jiggle = bend * (*rc::gen::inRange(-1000, 1001)) / 1000.0;
        x[d] = offset + (static_cast<double>(a[d]) / n + jiggle / n) * 0.37;
        if (tiny && a[d] == 0 && *rc::gen::arbitrary<bool>())
          x[d] = *rc::gen::element(-1.499759782661858e-32, 1e-32, 0x1p-1074, -0x1p-1060,
                                   0x1.fffp-61, -1e-300);
      }
      if (k > 0 && equal_coordinates && *rc::gen::inRange(0, 4) == 0) x[1] = nodes[0][1];
      nodes.push_back(x);
    }
    for (std::size_t k = 1; k < nodes.size(); ++k)  // a zero difference: a term skipped
      for (std::size_t d = 0; d < 3; ++d) skipped = skipped || nodes[k][d] == nodes[0][d];
    const auto bounded = conversion.convert_bounded_translated(
        [&](std::size_t k) -> const std::array<double, 3>& { return nodes[k]; });
    std::vector<const std::array<double, 3>*> pointers;
    for (const auto& x : nodes) pointers.push_back(&x);
    std::vector<double> values(filter.coefficients()), magnitudes(filter.coefficients());
    RC_ASSERT(filter.evaluate(pointers.data(), values.data(), magnitudes.data()) == bounded.has_value());
    RC_ASSERT(bounded.has_value());
    const TetPoly<BoundedDouble> s = jacobian_scaled(*bounded, n);
    RC_ASSERT(s.coeffs.size() == filter.coefficients());
    bool depths_equal = true;
    for (std::size_t g = 0; g < s.coeffs.size(); ++g) {
      RC_ASSERT(values[g] == s.coeffs[g].value);
      RC_ASSERT(magnitudes[g] == s.coeffs[g].magnitude);
      RC_ASSERT(filter.depth(g) >= s.coeffs[g].depth);
      depths_equal = depths_equal && filter.depth(g) == s.coeffs[g].depth;
    }
    RC_ASSERT(skipped || depths_equal);
    const bool fast = filter.proves_regular(pointers.data());
    const bool slow = classify_filtered(s) == FilterOutcome::Regular;
    RC_ASSERT(!fast || slow);
    RC_ASSERT(!depths_equal || fast == slow);
    regular += fast;
    not_proven += !fast;
    skipped_terms += skipped;
    tiny_elements += tiny;
    if (n <= 4) {
      std::vector<RawPoint> exact;
      for (const auto& x : nodes) exact.push_back({mpq_class(x[0]), mpq_class(x[1]), mpq_class(x[2])});
      RegularityOptions options;
      options.use_filter = false;
      const RegularityResult r = certify_regularity(conversion.convert(exact), options);
      RC_ASSERT(!fast || r.verdict == Verdict::Regular);
      ++exact_checked;
    }
  }));
  MESSAGE("fast filter: proved regular "
          << regular << ", not proven " << not_proven << "; with skipped terms " << skipped_terms
          << "; checked exactly " << exact_checked << "; with coordinates below the range "
          << tiny_elements);
  CHECK(tiny_elements > 0);
  CHECK(regular > 0);
  CHECK(not_proven > 0);
  CHECK(skipped_terms > 0);
}
