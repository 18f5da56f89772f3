// SPDX-License-Identifier: AGPL-3.0-or-later
// Degree elevation of triangle nets: patches of lower degree are raised to the file's
// highest degree (Sec. 3.1, "in the Bernstein basis of the desired polynomial order n").
#pragma once

#include "reference/core/triangle_net.h"

namespace bzg {

// Degree n -> n + 1 with the same polynomial:
// q_ijk = (i p_(i-1)jk + j p_i(j-1)k + k p_ij(k-1)) / (n + 1), k = n + 1 - i - j.
template <class T>
TriangleNet<T> elevate(const TriangleNet<T>& net) {
  const int n = net.degree();
  auto out = TriangleNet<T>::filled(n + 1, T{});
  for_each_triangle_index(n + 1, [&](int i, int j) {
    const int k = n + 1 - i - j;
    T q{};
    if (i > 0) q += Scalar(i) * net.at(i - 1, j);
    if (j > 0) q += Scalar(j) * net.at(i, j - 1);
    if (k > 0) q += Scalar(k) * net.at(i, j);
    out.at(i, j) = rational(1, n + 1) * q;
  });
  return out;
}

// Elevates repeatedly to `degree`; precondition degree >= net.degree().
template <class T>
TriangleNet<T> elevate_to(TriangleNet<T> net, int degree) {
  while (net.degree() < degree) net = elevate(net);
  return net;
}

}  // namespace bzg
