// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/enclosed_volume.h"

#include "certify/bernstein/simplex.h"

namespace bzg::certify {

namespace {

// A polynomial on the triangle in Bernstein form of degree n, coefficients simplex2_index order.
struct TriPoly {
  int degree = 0;
  std::vector<mpq_class> c;
};

mpq_class trinomial(int n, int i, int j) {  // n! / ((n-i-j)! i! j!)
  return mpq_class(factorial(n)) / (factorial(n - i - j) * factorial(i) * factorial(j));
}

// (sum a_al B^p_al)(sum b_be B^q_be) = sum a_al b_be C(p,al) C(q,be) / C(p+q,al+be)
// B^(p+q)_(al+be).
TriPoly multiply(const TriPoly& a, const TriPoly& b) {
  const int p = a.degree, q = b.degree, m = p + q;
  TriPoly out{m, std::vector<mpq_class>(simplex2_count(m))};
  for (int j = 0; j <= p; ++j)
    for (int i = 0; i + j <= p; ++i) {
      const mpq_class& x = a.c[simplex2_index(p, i, j)];
      if (x == 0) continue;
      for (int l = 0; l <= q; ++l)
        for (int k = 0; k + l <= q; ++k) {
          const mpq_class& y = b.c[simplex2_index(q, k, l)];
          if (y == 0) continue;
          out.c[simplex2_index(m, i + k, j + l)] +=
              x * y * trinomial(p, i, j) * trinomial(q, k, l) / trinomial(m, i + k, j + l);
        }
    }
  return out;
}

TriPoly subtract(TriPoly a, const TriPoly& b) {
  for (std::size_t k = 0; k < a.c.size(); ++k) a.c[k] -= b.c[k];
  return a;
}

// Coordinate `axis` of the facet, and its derivatives along u (corner 1) and v (corner 2):
// d/du F = n sum_(|be| = n-1) (p_(be+e1) - p_(be+e0)) B_be, likewise for v with e2.
TriPoly coordinate(const TrianglePatch& f, std::size_t axis, int direction) {
  const int n = f.degree;
  if (direction == 0) {
    TriPoly out{n, {}};
    for (const RawPoint& p : f.net) out.c.push_back(p[axis]);
    return out;
  }
  TriPoly out{n - 1, std::vector<mpq_class>(simplex2_count(n - 1))};
  for (int j = 0; j <= n - 1; ++j)
    for (int i = 0; i + j <= n - 1; ++i) {
      const mpq_class& base = f.net[simplex2_index(n, i, j)][axis];
      const mpq_class& step = direction == 1 ? f.net[simplex2_index(n, i + 1, j)][axis]
                                             : f.net[simplex2_index(n, i, j + 1)][axis];
      out.c[simplex2_index(n - 1, i, j)] = n * (step - base);
    }
  return out;
}

}  // namespace

mpq_class facet_volume_term(const TrianglePatch& f) {
  const TriPoly normal_z = subtract(multiply(coordinate(f, 0, 1), coordinate(f, 1, 2)),
                                    multiply(coordinate(f, 0, 2), coordinate(f, 1, 1)));
  const TriPoly g = multiply(coordinate(f, 2, 0), normal_z);
  mpq_class sum = 0;
  for (const mpq_class& x : g.c) sum += x;
  // Each B^m_ga integrates to 1 / ((m + 1)(m + 2)) over the parameter triangle (area 1/2).
  return sum / ((g.degree + 1) * (g.degree + 2));
}

}  // namespace bzg::certify
