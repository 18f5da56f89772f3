// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/lagrange.h"

#include <flint/fmpq_mat.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "certify/bernstein/integer.h"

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
void bernstein_at(fmpq_t out, int n, const Index4& alpha, const Index4& a) {
  fmpz_t num, den;
  fmpz_init_set_si(num, multinomial4(alpha));
  fmpz_init_set_ui(den, 1);
  for (std::size_t p = 0; p < 4; ++p)
    for (int r = 0; r < alpha[p]; ++r) {
      fmpz_mul_si(num, num, a[p]);
      fmpz_mul_si(den, den, n);
    }
  fmpq_set_fmpz_frac(out, num, den);
  fmpz_clear(num);
  fmpz_clear(den);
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
  const auto rows = static_cast<slong>(count);
  fmpq_mat_t m, inv;
  fmpq_mat_init(m, rows, rows);
  fmpq_mat_init(inv, rows, rows);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t col = 0;
    for_each_index4(order, [&](const Index4& alpha) {
      bernstein_at(fmpq_mat_entry(m, static_cast<slong>(k), static_cast<slong>(col++)), order,
                   alpha, lattice_[k]);
    });
  }
  const int invertible = fmpq_mat_inv(inv, m);
  fmpz_mat_init(inverse_numerators_, rows, rows);
  fmpz_init(inverse_denominator_);
  if (invertible) {
    fmpq_mat_get_fmpz_mat_matwise(inverse_numerators_, inverse_denominator_, inv);
    nonzero_rows_.resize(count);
    for (slong r = 0; r < rows; ++r)
      for (slong c = 0; c < rows; ++c) {
        inverse_approx_.push_back(BoundedDouble::rounded(fmpq_get_d(fmpq_mat_entry(inv, r, c))));
        if (!fmpq_is_zero(fmpq_mat_entry(inv, r, c)))
          nonzero_rows_[static_cast<std::size_t>(c)].push_back(static_cast<std::size_t>(r));
      }
  }
  fmpq_mat_clear(m);
  fmpq_mat_clear(inv);
  if (!invertible) {
    fmpz_mat_clear(inverse_numerators_);
    fmpz_clear(inverse_denominator_);
    throw std::invalid_argument("the Lagrange-to-Bernstein matrix is singular");
  }
}

LagrangeToBernstein::~LagrangeToBernstein() {
  fmpz_mat_clear(inverse_numerators_);
  fmpz_clear(inverse_denominator_);
}

ElementNet LagrangeToBernstein::convert(const std::vector<RawPoint>& nodes) const {
  const auto rows = static_cast<slong>(lattice_.size());
  if (nodes.size() != lattice_.size()) throw std::invalid_argument("wrong number of nodes");
  // Scale the node coordinates to integers X (common denominator L), then c = K X / (D L).
  mpz_class lcm = 1;
  for (const RawPoint& p : nodes)
    for (const mpq_class& x : p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  fmpz_mat_t x, c;
  fmpz_mat_init(x, rows, 3);
  fmpz_mat_init(c, rows, 3);
  for (slong k = 0; k < rows; ++k)
    for (slong d = 0; d < 3; ++d) {
      const mpz_class v =
          nodes[static_cast<std::size_t>(k)][static_cast<std::size_t>(d)].get_num() *
          (lcm / nodes[static_cast<std::size_t>(k)][static_cast<std::size_t>(d)].get_den());
      fmpz_set_mpz(fmpz_mat_entry(x, k, d), v.get_mpz_t());
    }
  fmpz_mat_mul(c, inverse_numerators_, x);
  mpz_class den;
  fmpz_get_mpz(den.get_mpz_t(), inverse_denominator_);
  den *= lcm;
  ElementNet out{order_, std::vector<RawPoint>(lattice_.size())};
  for (slong r = 0; r < rows; ++r)
    for (slong d = 0; d < 3; ++d) {
      mpz_class num;
      fmpz_get_mpz(num.get_mpz_t(), fmpz_mat_entry(c, r, d));
      mpq_class q{num, den};
      q.canonicalize();
      out.points[static_cast<std::size_t>(r)][static_cast<std::size_t>(d)] = q;
    }
  fmpz_mat_clear(x);
  fmpz_mat_clear(c);
  return out;
}

}  // namespace bzg::certify
