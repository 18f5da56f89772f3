// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/lagrange_nodes.h"

namespace bzg {

namespace {

using IntPoint = std::array<mpz_class, 3>;

// The net on integers: coordinate c of every control point times D_c, the lcm of the
// denominators of coordinate c over the net.
struct IntegerNet {
  TetNet<IntPoint> net;
  IntPoint scale;  // D_x, D_y, D_z
};

IntegerNet integer_net(const BezierTet& h) {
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

// H at the lattice point a / n, exactly: de Casteljau with the integer weights
// w = (n - a0 - a1 - a2, a0, a1, a2) = n b on the integer net gives n^n D_c H_c(a / n), one
// exact division then gives the same canonical rational as evaluate(h, a0/n, a1/n, a2/n)
// (every step is linear), without a gcd per operation.
Vec3 lattice_point(const IntegerNet& g, const std::array<int, 3>& a) {
  const int n = g.net.degree();
  const std::array<long, 4> w{n - a[0] - a[1] - a[2], a[0], a[1], a[2]};
  TetNet<IntPoint> net = g.net;
  mpz_class power = 1;
  for (int d = n - 1; d >= 0; --d) {
    auto next = TetNet<IntPoint>::filled(d, IntPoint{});
    for_each_tet_index(d, [&](int i, int j, int k) {
      const std::array<const IntPoint*, 4> p{&net.at(i, j, k), &net.at(i + 1, j, k), &net.at(i, j + 1, k),
                                             &net.at(i, j, k + 1)};
      IntPoint& q = next.at(i, j, k);
      for (std::size_t t = 0; t < 4; ++t) {
        if (w[t] == 0) continue;
        for (std::size_t c = 0; c < 3; ++c) q[c] += w[t] * (*p[t])[c];
      }
    });
    net = std::move(next);
    power *= n;
  }
  std::array<Scalar, 3> out;
  for (std::size_t c = 0; c < 3; ++c) {
    out[c] = Scalar(net.at(0, 0, 0)[c], g.scale[c] * power);
    out[c].canonicalize();
  }
  return Vec3(out[0], out[1], out[2]);
}

}  // namespace

std::vector<Vec3> lagrange_nodes(const BezierTet& h, const std::vector<std::array<int, 3>>& lattice) {
  if (h.degree() == 0) return std::vector<Vec3>(lattice.size(), h.at(0, 0, 0));
  const IntegerNet g = integer_net(h);
  std::vector<Vec3> out;
  for (const auto& a : lattice) out.push_back(lattice_point(g, a));
  return out;
}

std::vector<std::array<double, 3>> rounded(const std::vector<Vec3>& points) {
  std::vector<std::array<double, 3>> out;
  for (const Vec3& p : points) out.push_back({nearest_double(p.x), nearest_double(p.y), nearest_double(p.z)});
  return out;
}

}  // namespace bzg
