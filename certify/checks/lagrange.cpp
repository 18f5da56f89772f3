// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/lagrange.h"

#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

namespace bzg::certify {

namespace {

// How far a reported reference coordinate may be from its lattice value i/order: generators
// compute it in doubles, e.g. Gmsh as i * (1.0 / order) (two roundings, each at most 2^-53
// relative, on values in [0, 1]), so 2^-50 leaves a margin of 4 and is still far below the
// lattice spacing 1/order >= 1/kMaxCertifyDegree. Anything farther is not a lattice point.
constexpr double kLatticeTolerance = 0x1p-50;

Index4 lattice_point(int order, const double* uvw, std::size_t node) {
  Index4 a{0, 0, 0, 0};
  for (std::size_t c = 0; c < 3; ++c) {
    const double scaled = uvw[c] * order;
    if (!std::isfinite(scaled) || scaled < -0.5 || scaled > order + 0.5)
      throw std::invalid_argument("reference node " + std::to_string(node) +
                                  " is outside the element");
    a[c] = static_cast<int>(std::lround(scaled));
    if (std::fabs(uvw[c] - static_cast<double>(a[c]) / order) > kLatticeTolerance)
      throw std::invalid_argument("reference node " + std::to_string(node) +
                                  " is not a lattice point (i, j, k)/" + std::to_string(order) +
                                  " (coordinate " + std::to_string(uvw[c]) + ")");
  }
  a[3] = order - a[0] - a[1] - a[2];
  if (a[3] < 0)
    throw std::invalid_argument("reference node " + std::to_string(node) +
                                " is outside the element");
  return a;
}

// B_alpha at the lattice point a/n: n!/alpha! prod (a_p/n)^alpha_p, as num/den with den n^n.
mpq_class bernstein_at(int n, const Index4& alpha, const Index4& a) {
  mpz_class num = multinomial4(alpha), den = 1;
  for (std::size_t p = 0; p < 4; ++p)
    for (int r = 0; r < alpha[p]; ++r) {
      num *= a[p];
      den *= n;
    }
  mpq_class out{num, den};
  out.canonicalize();
  return out;
}

// The inverse of the n by n rational matrix m (row-major), exactly, by Gauss-Jordan
// elimination on [m | I]; nothing when m is singular. Zero entries are skipped: M is sparse (a
// Bernstein polynomial vanishes on the facets its index avoids): 0.6 ms at order 4 and 30 ms
// at order 7, once per element type (FLINT's dense fmpq_mat_inv, used before: 1.7 and 8.9 ms).
std::optional<std::vector<mpq_class>> inverse_exactly(std::vector<mpq_class> m, std::size_t n) {
  std::vector<mpq_class> inv(n * n);
  for (std::size_t i = 0; i < n; ++i) inv[i * n + i] = 1;
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    while (pivot < n && sgn(m[pivot * n + col]) == 0) ++pivot;
    if (pivot == n) return std::nullopt;
    for (std::size_t c = 0; c < n && pivot != col; ++c) {
      std::swap(m[pivot * n + c], m[col * n + c]);
      std::swap(inv[pivot * n + c], inv[col * n + c]);
    }
    const mpq_class p = m[col * n + col];
    for (std::size_t c = 0; c < n; ++c) {
      if (sgn(m[col * n + c]) != 0) m[col * n + c] /= p;
      if (sgn(inv[col * n + c]) != 0) inv[col * n + c] /= p;
    }
    for (std::size_t r = 0; r < n; ++r) {
      const mpq_class f = m[r * n + col];
      if (r == col || sgn(f) == 0) continue;
      for (std::size_t c = 0; c < n; ++c) {
        if (sgn(m[col * n + c]) != 0) m[r * n + c] -= f * m[col * n + c];
        if (sgn(inv[col * n + c]) != 0) inv[r * n + c] -= f * inv[col * n + c];
      }
    }
  }
  return inv;
}

}  // namespace

LagrangeToBernstein::LagrangeToBernstein(int order, const std::vector<double>& local_coords)
    : order_(order) {
  const std::size_t count = simplex3_count(order);
  if (order < 1 || local_coords.size() != 3 * count)
    throw std::invalid_argument("a complete tetrahedron of order " + std::to_string(order) +
                                " has " + std::to_string(count) + " nodes, this type has " +
                                std::to_string(local_coords.size() / 3));
  std::set<std::size_t> seen;
  for (std::size_t k = 0; k < count; ++k) {
    lattice_.push_back(lattice_point(order, &local_coords[3 * k], k));
    if (!seen.insert(simplex3_index(order, lattice_.back())).second)
      throw std::invalid_argument("two reference nodes at the same lattice point");
  }
  std::vector<mpq_class> m(count * count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t col = 0;
    for_each_index4(order, [&](const Index4& alpha) {
      m[k * count + col++] = bernstein_at(order, alpha, lattice_[k]);
    });
  }
  const std::optional<std::vector<mpq_class>> inv = inverse_exactly(std::move(m), count);
  if (!inv) throw std::invalid_argument("the Lagrange-to-Bernstein matrix is singular");
  // M^-1 = inverse_numerators_ / inverse_denominator_, the least common denominator.
  inverse_denominator_ = 1;
  for (const mpq_class& q : *inv)
    mpz_lcm(inverse_denominator_.get_mpz_t(), inverse_denominator_.get_mpz_t(), q.get_den_mpz_t());
  nonzero_rows_.resize(count);
  inverse_numerators_.reserve(count * count);
  for (std::size_t r = 0; r < count; ++r)
    for (std::size_t c = 0; c < count; ++c) {
      const mpq_class& q = (*inv)[r * count + c];
      inverse_numerators_.push_back(q.get_num() * (inverse_denominator_ / q.get_den()));
      inverse_approx_.push_back(BoundedDouble::rounded(q.get_d()));
      if (sgn(q) != 0) nonzero_rows_[c].push_back(r);
    }
}

mpq_class LagrangeToBernstein::exact_inverse_entry(std::size_t row, std::size_t node) const {
  mpq_class out{inverse_numerators_[row * lattice_.size() + node], inverse_denominator_};
  out.canonicalize();
  return out;
}

ElementNet LagrangeToBernstein::convert(const std::vector<RawPoint>& nodes) const {
  const std::size_t n = lattice_.size();
  if (nodes.size() != n) throw std::invalid_argument("wrong number of nodes");
  // Scale the node coordinates to integers X (common denominator L), then c = K X / (D L),
  // K's zero entries skipped (nonzero_rows_).
  mpz_class lcm = 1;
  for (const RawPoint& p : nodes)
    for (const mpq_class& x : p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  std::vector<std::array<mpz_class, 3>> c(n);
  mpz_class scaled;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t d = 0; d < 3; ++d) {
      const mpq_class& x = nodes[k][d];
      scaled = x.get_num() * (lcm / x.get_den());
      for (std::size_t r : nonzero_rows_[k])
        mpz_addmul(c[r][d].get_mpz_t(), inverse_numerators_[r * n + k].get_mpz_t(),
                   scaled.get_mpz_t());
    }
  const mpz_class den = inverse_denominator_ * lcm;
  ElementNet out{order_, std::vector<RawPoint>(n)};
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t d = 0; d < 3; ++d) {
      mpq_class q{c[r][d], den};
      q.canonicalize();
      out.points[r][d] = q;
    }
  return out;
}

}  // namespace bzg::certify
