// SPDX-License-Identifier: AGPL-3.0-or-later
// De Casteljau's algorithm and blossoming on triangle nets (Sec. 3.1, Sec. 4.5; Prautzsch et
// al. 2013, 10.4). One step, written once, serves evaluation, blossoms and sub-patches.
#pragma once

#include <array>
#include <vector>

#include "reference/core/param_domain.h"
#include "reference/core/triangle_net.h"

namespace bzg {

// One de Casteljau step at barycentric weights b = (b0, b1, b2) on (p_00, p_n0, p_0n):
// q_ij = b0 p_ij + b1 p_(i+1)j + b2 p_i(j+1). Degree n -> n - 1; precondition n >= 1.
template <class T>
TriangleNet<T> casteljau_step(const TriangleNet<T>& net, const std::array<Scalar, 3>& b) {
  // Zero weights are skipped and unit weights add without a product: the sum is the same
  // exact rational (the splits and sub-triangles have many 0 and 1 weights).
  const std::array<bool, 3> zero{b[0] == 0, b[1] == 0, b[2] == 0};
  const std::array<bool, 3> one{b[0] == 1, b[1] == 1, b[2] == 1};
  auto out = TriangleNet<T>::filled(net.degree() - 1, T{});
  for_each_triangle_index(net.degree() - 1, [&](int i, int j) {
    const std::array<const T*, 3> p{&net.at(i, j), &net.at(i + 1, j), &net.at(i, j + 1)};
    T& q = out.at(i, j);
    for (std::size_t k = 0; k < 3; ++k) {
      if (zero[k]) continue;
      if (one[k])
        q += *p[k];
      else
        q += b[k] * *p[k];
    }
  });
  return out;
}

// The blossom b(x_1, ..., x_n) of the net: n de Casteljau steps, one at each argument.
// Precondition: args.size() == degree.
template <class T>
T blossom(TriangleNet<T> net, const std::vector<ParamPoint>& args) {
  for (const ParamPoint& x : args) net = casteljau_step(net, barycentric(x));
  return net.at(0, 0);
}

// P(u, v) by de Casteljau.
template <class T>
T evaluate(const TriangleNet<T>& net, const ParamPoint& p) {
  return blossom(net, std::vector<ParamPoint>(static_cast<std::size_t>(net.degree()), p));
}

// The control net of P restricted to the parameter triangle t = (t0, t1, t2), i.e. of
// Q(u, v) = P(map_to(t, (u, v))): q_ij = b(t0^(n-i-j), t1^i, t2^j) (blossoming). The
// sub-patch over any rational sub-triangle, of which the 1:4 and 1:2 splits are instances.
// The blossom is symmetric, so the j steps at t2 and then i steps at t1 are shared between
// control points; only the last n - i - j steps at t0 are per point.
template <class T>
TriangleNet<T> sub_triangle(const TriangleNet<T>& net, const ParamTriangle& t) {
  const int n = net.degree();
  const auto b1 = barycentric(t[1]);
  const auto b2 = barycentric(t[2]);
  auto out = TriangleNet<T>::filled(n, T{});
  TriangleNet<T> after_t2 = net;  // j steps at t2
  for (int j = 0; j <= n; ++j) {
    if (j > 0) after_t2 = casteljau_step(after_t2, b2);
    TriangleNet<T> after_t1 = after_t2;  // then i steps at t1
    for (int i = 0; i + j <= n; ++i) {
      if (i > 0) after_t1 = casteljau_step(after_t1, b1);
      out.at(i, j) = evaluate(after_t1, t[0]);
    }
  }
  return out;
}

// The same net from one full blossom per control point: slow, kept as the line-by-line
// reference that sub_triangle is tested against.
template <class T>
TriangleNet<T> sub_triangle_by_blossoms(const TriangleNet<T>& net, const ParamTriangle& t) {
  const int n = net.degree();
  auto out = TriangleNet<T>::filled(n, T{});
  for_each_triangle_index(n, [&](int i, int j) {
    std::vector<ParamPoint> args;
    for (int s = 0; s < n - i - j; ++s) args.push_back(t[0]);
    for (int s = 0; s < i; ++s) args.push_back(t[1]);
    for (int s = 0; s < j; ++s) args.push_back(t[2]);
    out.at(i, j) = blossom(net, args);
  });
  return out;
}

}  // namespace bzg
