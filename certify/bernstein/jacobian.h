// SPDX-License-Identifier: AGPL-3.0-or-later
// The Jacobian determinant of a Bezier tetrahedron of degree n as a polynomial of degree
// N = 3(n - 1) on the reference tetrahedron (paper, Appendix A; Sec. 3.1.1, eq. 3).
//
// Input: the control points' coordinates x, y, z, each a vector in storage order (simplex.h)
// of an exact integer type (Integer) or of BoundedDouble (the filter). The same template
// computes both, line by line.
//
// Output basis. Write the derivative nets D^a_alpha = p_(alpha + e_a) - p_alpha (a = u, v, w;
// the blue, red, green vectors, degree n - 1) and, for a polynomial f = sum f_alpha B_alpha of
// degree m, its *scaled* coefficients f~_alpha = m!/alpha! f_alpha. In that basis the product
// rule is a plain convolution: (f g)~_gamma = sum_{alpha + beta = gamma} f~_alpha g~_beta.
// jacobian_scaled returns S with S_gamma = N!/gamma! * d_gamma / n^3, where d are the Bernstein
// coefficients of det J: every S_gamma has the sign of d_gamma. jacobian_bernstein returns
// E_gamma = gamma! S_gamma = N! d_gamma / n^3, proportional to the Bernstein coefficients.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "certify/bernstein/simplex.h"
#include "certify/bernstein/tet_poly.h"

namespace bzg::certify {

// Highest element degree: N = 3(n - 1) = 18 keeps every factorial weight below 2^53, exact in
// a double as well as in a long.
constexpr int kMaxCertifyDegree = 7;

template <class Num>
using Coords = std::array<std::vector<Num>, 3>;

template <class Num>
using Vec = std::array<Num, 3>;

namespace detail {

// Scaled coefficients of the derivative net along axis a (0: u, 1: v, 2: w), degree n - 1:
// (n-1)!/alpha! * (p_(alpha + e_a) - p_alpha).
template <class Num>
std::vector<Vec<Num>> scaled_derivative(const Coords<Num>& p, int n, int axis) {
  std::vector<Vec<Num>> out;
  out.reserve(simplex3_count(n - 1));
  for_each_index4(n - 1, [&](const Index4& a) {
    Index4 next = a;
    next[static_cast<std::size_t>(axis)] += 1;
    const std::size_t hi = simplex3_index(n, next), lo = simplex3_index(n, a);
    const Num weight(multinomial4(a));
    Vec<Num> d;
    for (std::size_t c = 0; c < 3; ++c) {
      d[c] = p[c][hi];
      d[c] -= p[c][lo];
      d[c] *= weight;
    }
    out.push_back(std::move(d));
  });
  return out;
}

// The convolution pattern of two polynomials of degrees p and q: for every pair (alpha, beta)
// in storage order (alpha outer), their storage indices and that of alpha + beta in degree
// p + q. Computed once per (p, q) (thread-safe static initialization), so the hot loops of
// jacobian_scaled index tables instead of recomputing simplex3_index; the order of the terms,
// and so every rounding of the filter, is the same as the nested loops'.
using ProductTable = std::vector<std::array<std::uint32_t, 3>>;

inline ProductTable make_product_table(int p, int q) {
  ProductTable t;
  t.reserve(simplex3_count(p) * simplex3_count(q));
  std::uint32_t a = 0;
  for_each_index4(p, [&](const Index4& alpha) {
    std::uint32_t b = 0;
    for_each_index4(q, [&](const Index4& beta) {
      t.push_back({a, b, static_cast<std::uint32_t>(simplex3_index(p + q, add(alpha, beta)))});
      ++b;
    });
    ++a;
  });
  return t;
}

// Tables for (m, m) and (m, 2m), m = n - 1 < kMaxCertifyDegree, each pair built on first use
// (issue 14: building every degree's, some 700 KB, cost a quadratic mesh's check about 2 ms).
inline const ProductTable& product_table(int m, bool twice) {
  struct Tables {
    std::array<std::once_flag, kMaxCertifyDegree> built;
    std::array<std::array<ProductTable, 2>, kMaxCertifyDegree> table;
  };
  static Tables tables;
  const auto k = static_cast<std::size_t>(m);
  std::call_once(tables.built[k], [&] {
    tables.table[k][0] = make_product_table(m, m);
    tables.table[k][1] = make_product_table(m, 2 * m);
  });
  return tables.table[k][twice ? 1 : 0];
}

template <class Num>
void add_cross(Vec<Num>& acc, const Vec<Num>& a, const Vec<Num>& b) {
  acc[0].add_product(a[1], b[2]);
  acc[0].sub_product(a[2], b[1]);
  acc[1].add_product(a[2], b[0]);
  acc[1].sub_product(a[0], b[2]);
  acc[2].add_product(a[0], b[1]);
  acc[2].sub_product(a[1], b[0]);
}

}  // namespace detail

// S (see above), by the product rule: C = D^v x D^w (degree 2(n-1)), then S = D^u . C.
// Precondition: n >= 1 and each coordinate vector has simplex3_count(n) entries.
template <class Num>
TetPoly<Num> jacobian_scaled(const Coords<Num>& p, int n) {
  for (const auto& c : p)
    if (n < 1 || n > kMaxCertifyDegree || c.size() != simplex3_count(n))
      throw std::invalid_argument("jacobian_scaled: control net does not match the degree");
  const int m = n - 1;
  const auto du = detail::scaled_derivative(p, n, 0);
  const auto dv = detail::scaled_derivative(p, n, 1);
  const auto dw = detail::scaled_derivative(p, n, 2);
  std::vector<Vec<Num>> cross(simplex3_count(2 * m), Vec<Num>{Num(0), Num(0), Num(0)});
  for (const auto& [b, d, out] : detail::product_table(m, false))
    detail::add_cross(cross[out], dv[b], dw[d]);
  TetPoly<Num> s = TetPoly<Num>::zeros(3 * m);
  for (const auto& [a, e, out] : detail::product_table(m, true))
    for (std::size_t c = 0; c < 3; ++c) s.coeffs[out].add_product(du[a][c], cross[e][c]);
  return s;
}

// E = gamma! S: proportional (by N!/n^3 > 0) to the Bernstein coefficients of det J.
template <class Num>
TetPoly<Num> jacobian_bernstein(const Coords<Num>& p, int n) {
  TetPoly<Num> s = jacobian_scaled(p, n);
  std::size_t g = 0;
  for_each_index4(s.degree, [&](const Index4& gamma) { s.coeffs[g++] *= factorial4(gamma); });
  return s;
}

// Appendix A, literally: for each gamma = (i, j, k, l) of degree N,
//   A_gamma = sum over quadruples r, s, t of degree n - 1 with r + s + t = gamma of
//             gamma!/(r! s! t!) det [ D^u_r.x  D^v_r.x  D^w_r.x ]
//                                   [ D^u_s.y  D^v_s.y  D^w_s.y ]
//                                   [ D^u_t.z  D^v_t.z  D^w_t.z ].
// Slow (all pairs r, s); kept as the reference the product rule is tested against:
// E_gamma = ((n-1)!)^3 A_gamma. The paper's constant c_n is left out (it is positive).
template <class Num>
TetPoly<Num> jacobian_appendix_a(const Coords<Num>& p, int n) {
  const int m = n - 1;
  auto diff = [&](const Index4& r, int axis, std::size_t coord) {
    Index4 next = r;
    next[static_cast<std::size_t>(axis)] += 1;
    Num d = p[coord][simplex3_index(n, next)];
    d -= p[coord][simplex3_index(n, r)];
    return d;
  };
  TetPoly<Num> out = TetPoly<Num>::zeros(3 * m);
  for_each_index4(m, [&](const Index4& r) {
    for_each_index4(m, [&](const Index4& s) {
      for_each_index4(m, [&](const Index4& t) {
        const Index4 gamma = add(add(r, s), t);
        const Num weight(factorial4(gamma) / (factorial4(r) * factorial4(s) * factorial4(t)));
        const Num a = diff(r, 0, 0), b = diff(r, 1, 0), c = diff(r, 2, 0);
        const Num d = diff(s, 0, 1), e = diff(s, 1, 1), f = diff(s, 2, 1);
        const Num g = diff(t, 0, 2), h = diff(t, 1, 2), i = diff(t, 2, 2);
        Num det = a * (e * i - f * h);
        det -= b * (d * i - f * g);
        det += c * (d * h - e * g);
        out.at(gamma).add_product(weight, det);
      });
    });
  });
  return out;
}

}  // namespace bzg::certify
