// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/lagrange_nodes.h"

#include <stdexcept>
#include <string>

namespace bzg {

namespace {

using IntPoint = std::array<mpz_class, 3>;

// The net on integers: coordinate c of every control point times D_c, the lcm of the
// denominators of coordinate c over the net.
struct IntegerNet {
  TetNet<IntPoint> net;
  IntPoint scale;  // D_x, D_y, D_z
};

// n^n must fit an unsigned long (scaled_basis): 15^15 < 2^64 <= 16^16.
constexpr int kMaxLagrangeDegree = 15;

IntegerNet integer_net(const BezierTet& h) {
  if (h.degree() > kMaxLagrangeDegree)
    throw std::invalid_argument("lagrange_nodes: degree " + std::to_string(h.degree()) + " is above " +
                                std::to_string(kMaxLagrangeDegree));
  IntegerNet out{TetNet<IntPoint>::filled(h.degree(), IntPoint{}), {1, 1, 1}};
  const auto coords = [](const Vec3& p) { return std::array<const Scalar*, 3>{&p.x, &p.y, &p.z}; };
  for (const Vec3& p : h.points())
    for (std::size_t c = 0; c < 3; ++c)
      mpz_lcm(out.scale[c].get_mpz_t(), out.scale[c].get_mpz_t(), coords(p)[c]->get_den_mpz_t());
  for_each_tet_index(h.degree(), [&](int i, int j, int k) {
    const auto q = coords(h.at(i, j, k));
    for (std::size_t c = 0; c < 3; ++c)
      out.net.at(i, j, k)[c] = q[c]->get_num() * (out.scale[c] / q[c]->get_den());
  });
  return out;
}

// n^n times the Bernstein basis of control point (i, j, k) at the lattice point a / n:
// multinomial(n; b) prod_t w_t^(b_t) with b = (n - i - j - k, i, j, k) and the integer weights
// w = (n - a0 - a1 - a2, a0, a1, a2) = n times a / n's barycentric coordinates. At most
// n^n (the basis sums to 1), so it fits an unsigned long up to kMaxLagrangeDegree.
unsigned long scaled_basis(int n, const std::array<int, 3>& a, int i, int j, int k) {
  const std::array<int, 4> b{n - i - j - k, i, j, k};
  const std::array<unsigned long, 4> w{static_cast<unsigned long>(n - a[0] - a[1] - a[2]),
                                       static_cast<unsigned long>(a[0]), static_cast<unsigned long>(a[1]),
                                       static_cast<unsigned long>(a[2])};
  unsigned long value = 1, multinomial = 1;
  int placed = 0;
  for (std::size_t t = 0; t < 4; ++t)
    for (int e = 1; e <= b[t]; ++e) {
      ++placed;
      multinomial = multinomial * static_cast<unsigned long>(placed) / static_cast<unsigned long>(e);
      value *= w[t];
    }
  return value * multinomial;
}

// n^n D_c H_c(a / n) at the lattice point a / n, exactly: the integer combination
// sum_b scaled_basis(a, b) D_c P_b,c of the integer net, one multiply-add per control point
// (de Casteljau at each node costs n^3 times more), no gcd.
IntPoint scaled_lattice_sum(const IntegerNet& g, const std::array<int, 3>& a) {
  const int n = g.net.degree();
  IntPoint sum{};
  for_each_tet_index(n, [&](int i, int j, int k) {
    const unsigned long weight = scaled_basis(n, a, i, j, k);
    if (weight == 0) return;
    const IntPoint& p = g.net.at(i, j, k);
    for (std::size_t c = 0; c < 3; ++c) mpz_addmul_ui(sum[c].get_mpz_t(), p[c].get_mpz_t(), weight);
  });
  return sum;
}

// The denominators n^n D_c of scaled_lattice_sum.
IntPoint lattice_denominators(const IntegerNet& g) {
  mpz_class power = 1;
  for (int d = 0; d < g.net.degree(); ++d) power *= g.net.degree();
  return {g.scale[0] * power, g.scale[1] * power, g.scale[2] * power};
}

// H at a / n: one exact division gives the same canonical rational as evaluate(h, a0/n,
// a1/n, a2/n).
Vec3 lattice_point(const IntegerNet& g, const IntPoint& denominators, const std::array<int, 3>& a) {
  const IntPoint sum = scaled_lattice_sum(g, a);
  std::array<Scalar, 3> out;
  for (std::size_t c = 0; c < 3; ++c) {
    out[c] = Scalar(sum[c], denominators[c]);
    out[c].canonicalize();
  }
  return Vec3(out[0], out[1], out[2]);
}

}  // namespace

std::vector<Vec3> lagrange_nodes(const BezierTet& h, const std::vector<std::array<int, 3>>& lattice) {
  if (h.degree() == 0) return std::vector<Vec3>(lattice.size(), h.at(0, 0, 0));
  const IntegerNet g = integer_net(h);
  const IntPoint denominators = lattice_denominators(g);
  std::vector<Vec3> out;
  for (const auto& a : lattice) out.push_back(lattice_point(g, denominators, a));
  return out;
}

std::vector<std::array<double, 3>> rounded_lagrange_nodes(const BezierTet& h,
                                                          const std::vector<std::array<int, 3>>& lattice) {
  if (h.degree() == 0) return rounded(std::vector<Vec3>(lattice.size(), h.at(0, 0, 0)));
  const IntegerNet g = integer_net(h);
  const IntPoint denominators = lattice_denominators(g);
  std::vector<std::array<double, 3>> out;
  out.reserve(lattice.size());
  for (const auto& a : lattice) {
    const IntPoint sum = scaled_lattice_sum(g, a);
    std::array<double, 3> x{};
    for (std::size_t c = 0; c < 3; ++c) x[c] = nearest_double(sum[c].get_mpz_t(), denominators[c].get_mpz_t());
    out.push_back(x);
  }
  return out;
}

std::vector<std::array<double, 3>> rounded(const std::vector<Vec3>& points) {
  std::vector<std::array<double, 3>> out;
  for (const Vec3& p : points) out.push_back({nearest_double(p.x), nearest_double(p.y), nearest_double(p.z)});
  return out;
}

}  // namespace bzg
