// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/enclosed_volume.h"

#include <array>
#include <mutex>
#include <type_traits>

#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/simplex.h"
#include "certify/checks/fixed_vector.h"

namespace bzg::certify {

namespace {

// A polynomial on the triangle in Bernstein form of degree n, coefficients simplex2_index order.
// The largest product here: a coordinate (degree n) times a normal (2n - 2).
constexpr int kMaxPolyDegree = 3 * kMaxCertifyDegree - 2;
// Coefficients in place for the filter's doubles (an allocation per polynomial made the
// volumes scale 1.4x on two threads); mpq_class, which is not trivially copyable, in a vector.
template <class Num>
using Coefficients =
    std::conditional_t<std::is_trivially_copyable_v<Num>,
                       FixedVector<Num, simplex2_count(kMaxPolyDegree)>, std::vector<Num>>;

template <class Num>
struct TriPoly {
  int degree = 0;
  Coefficients<Num> c;
};

template <class Num>
TriPoly<Num> zero_poly(int degree) {
  TriPoly<Num> out{degree, {}};
  out.c.resize(simplex2_count(degree));
  for (Num& x : out.c) x = Num(0);
  return out;
}

// The weight num / den (0 < num, den < 2^53, so exact as doubles; one rounding to divide).
template <class Num>
Num weight(long num, long den);
template <>
mpq_class weight(long num, long den) {
  mpq_class q(num, den);
  q.canonicalize();  // gmpxx does not reduce a fraction built from two integers
  return q;
}
template <>
BoundedDouble weight(long num, long den) {
  return BoundedDouble::rounded(static_cast<double>(num) / static_cast<double>(den));
}

long trinomial(int n, int i, int j) {  // n! / ((n-i-j)! i! j!), exact for n <= 19
  return factorial(n) / (factorial(n - i - j) * factorial(i) * factorial(j));
}

// multiply()'s weight C(p,al) C(q,be) / C(p+q,al+be) for al = (i, j), be = (k, l).
template <class Num>
Num computed_weight(int p, int q, int i, int j, int k, int l) {
  return weight<Num>(trinomial(p, i, j) * trinomial(q, k, l), trinomial(p + q, i + k, j + l));
}
template <class Num>
Num product_weight(int p, int q, int i, int j, int k, int l) {
  return computed_weight<Num>(p, q, i, j, k, l);
}

// The filter's weights: the same rounded quotients, made once per pair of degrees rather than
// from factorials on every term, which was most of the volume filter's time (the order-4
// sphere's volumes: about 30 -> 18 ms). The facets' degrees are at most kMaxCertifyDegree, so
// p, q <= 2 kMaxCertifyDegree - 2 here; other degrees are computed as before. Entry
// simplex2_index(p, i, j) * simplex2_count(q) + simplex2_index(q, k, l); thread-safe.
constexpr int kMaxProductDegree = 2 * kMaxCertifyDegree - 2;
template <>
BoundedDouble product_weight(int p, int q, int i, int j, int k, int l) {
  if (p > kMaxProductDegree || q > kMaxProductDegree)
    return computed_weight<BoundedDouble>(p, q, i, j, k, l);
  using Table = std::vector<BoundedDouble>;
  static std::array<std::array<std::once_flag, kMaxProductDegree + 1>, kMaxProductDegree + 1> once;
  static std::array<std::array<Table, kMaxProductDegree + 1>, kMaxProductDegree + 1> tables;
  const auto up = static_cast<std::size_t>(p), uq = static_cast<std::size_t>(q);
  std::call_once(once[up][uq], [&] {
    Table& t = tables[up][uq];
    t.resize(simplex2_count(p) * simplex2_count(q));
    for (int b = 0; b <= p; ++b)
      for (int a = 0; a + b <= p; ++a)
        for (int d = 0; d <= q; ++d)
          for (int c = 0; c + d <= q; ++c)
            t[simplex2_index(p, a, b) * simplex2_count(q) + simplex2_index(q, c, d)] =
                computed_weight<BoundedDouble>(p, q, a, b, c, d);
  });
  return tables[up][uq][simplex2_index(p, i, j) * simplex2_count(q) + simplex2_index(q, k, l)];
}

// (sum a_al B^p_al)(sum b_be B^q_be) = sum a_al b_be C(p,al) C(q,be) / C(p+q,al+be)
// B^(p+q)_(al+be).
template <class Num>
TriPoly<Num> multiply(const TriPoly<Num>& a, const TriPoly<Num>& b) {
  const int p = a.degree, q = b.degree, m = p + q;
  TriPoly<Num> out = zero_poly<Num>(m);
  for (int j = 0; j <= p; ++j)
    for (int i = 0; i + j <= p; ++i) {
      const Num& x = a.c[simplex2_index(p, i, j)];
      for (int l = 0; l <= q; ++l)
        for (int k = 0; k + l <= q; ++k) {
          const Num& y = b.c[simplex2_index(q, k, l)];
          out.c[simplex2_index(m, i + k, j + l)] += x * y * product_weight<Num>(p, q, i, j, k, l);
        }
    }
  return out;
}

template <class Num>
TriPoly<Num> subtract(TriPoly<Num> a, const TriPoly<Num>& b) {
  for (std::size_t k = 0; k < a.c.size(); ++k) a.c[k] -= b.c[k];
  return a;
}

// Coordinate `axis` of the facet, and its derivatives along u (corner 1) and v (corner 2):
// d/du F = n sum_(|be| = n-1) (p_(be+e1) - p_(be+e0)) B_be, likewise for v with e2.
template <class Num>
TriPoly<Num> coordinate(const std::vector<std::array<Num, 3>>& net, int n, std::size_t axis,
                        int direction) {
  if (direction == 0) {
    TriPoly<Num> out{n, {}};
    for (const auto& p : net) out.c.push_back(p[axis]);
    return out;
  }
  TriPoly<Num> out = zero_poly<Num>(n - 1);
  for (int j = 0; j <= n - 1; ++j)
    for (int i = 0; i + j <= n - 1; ++i) {
      const Num& base = net[simplex2_index(n, i, j)][axis];
      const Num& step = direction == 1 ? net[simplex2_index(n, i + 1, j)][axis]
                                       : net[simplex2_index(n, i, j + 1)][axis];
      out.c[simplex2_index(n - 1, i, j)] = Num(static_cast<long>(n)) * (step - base);
    }
  return out;
}

template <class Num>
Num volume_term(const std::vector<std::array<Num, 3>>& net, int n) {
  const TriPoly<Num> normal_z =
      subtract(multiply(coordinate(net, n, 0, 1), coordinate(net, n, 1, 2)),
               multiply(coordinate(net, n, 0, 2), coordinate(net, n, 1, 1)));
  const TriPoly<Num> g = multiply(coordinate(net, n, 2, 0), normal_z);
  Num sum(0);
  for (const Num& x : g.c) sum += x;
  // Each B^m_ga integrates to 1 / ((m + 1)(m + 2)) over the parameter triangle (area 1/2).
  return sum * weight<Num>(1, (g.degree + 1) * (g.degree + 2));
}

}  // namespace

mpq_class facet_volume_term(const TrianglePatch& f) {
  std::vector<std::array<mpq_class, 3>> net(f.net.begin(), f.net.end());
  return volume_term(net, f.degree);
}

std::optional<BoundedDouble> facet_volume_filtered(const TrianglePatch& f) {
  std::vector<std::array<BoundedDouble, 3>> net;
  for (const RawPoint& p : f.net) {
    std::array<BoundedDouble, 3> q;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto x = bounded_input(p[k]);
      if (!x) return std::nullopt;
      q[k] = *x;
    }
    net.push_back(q);
  }
  return volume_term(net, f.degree);
}

BoundedDouble facet_volume_bounded(const std::vector<std::array<BoundedDouble, 3>>& net, int n) {
  return volume_term(net, n);
}

}  // namespace bzg::certify
