// SPDX-License-Identifier: AGPL-3.0-or-later
// Multi-indices of tetrahedral Bernstein polynomials for the certifier (its own code; it never
// includes reference/). A coefficient of degree N is indexed by (i, j, k) with l = N - i - j - k;
// i, j, k weight the corners p_N00, p_0N0, p_00N (the u, v, w directions) and l the corner p_000.
// Storage: k outer, j, i inner (layer by layer, each layer row-ascending), the order of the
// exact mesh format and of .bv triangles.
#pragma once

#include <array>
#include <cstddef>

namespace bzg::certify {

// (i, j, k, l), i + j + k + l = N. Position p pairs with barycentric coordinate p of a point
// (u, v, w): b = (u, v, w, 1 - u - v - w), so B_a(b) = N!/a! * prod_p b_p^a_p.
using Index4 = std::array<int, 4>;

constexpr std::size_t simplex3_count(int n) {
  return n < 0 ? 0 : static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6);
}

constexpr std::size_t simplex2_count(int n) {
  return n < 0 ? 0 : static_cast<std::size_t>((n + 1) * (n + 2) / 2);
}

// Position of (i, j, k) in storage: layers k' < k hold simplex2_count(N - k') each.
constexpr std::size_t simplex3_index(int n, int i, int j, int k) {
  const std::size_t before_layer = simplex3_count(n) - simplex3_count(n - k);
  const int m = n - k;  // degree of layer k
  return before_layer + static_cast<std::size_t>(j * (m + 1) - j * (j - 1) / 2 + i);
}

// Position of (i, j) in a triangle net of degree n: j outer, i inner (row-ascending).
constexpr std::size_t simplex2_index(int n, int i, int j) {
  return static_cast<std::size_t>(j * (n + 1) - j * (j - 1) / 2 + i);
}

constexpr std::size_t simplex3_index(int n, const Index4& a) { return simplex3_index(n, a[0], a[1], a[2]); }

// Calls f(Index4{i, j, k, l}) for every multi-index of degree n, in storage order.
template <class F>
void for_each_index4(int n, F&& f) {
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j + k <= n; ++j)
      for (int i = 0; i + j + k <= n; ++i) f(Index4{i, j, k, n - i - j - k});
}

constexpr long factorial(int n) {
  long f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

// a! = i! j! k! l!
constexpr long factorial4(const Index4& a) {
  return factorial(a[0]) * factorial(a[1]) * factorial(a[2]) * factorial(a[3]);
}

// The multinomial n! / (i! j! k! l!) with n = |a|.
constexpr long multinomial4(const Index4& a) {
  return factorial(a[0] + a[1] + a[2] + a[3]) / factorial4(a);
}

constexpr Index4 add(const Index4& a, const Index4& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]};
}

}  // namespace bzg::certify
