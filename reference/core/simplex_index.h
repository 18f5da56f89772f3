// SPDX-License-Identifier: AGPL-3.0-or-later
// Linear storage of simplicial control nets (Def. 1 and Def. 2).
//
// Triangle of degree n: p_ij, i, j >= 0, i + j <= n, stored row by row, j outer, i inner, as
// in BezierView's "row-ascending" order: p_00 .. p_n0, then p_01 .. p_(n-1)1, ..., last p_0n.
// Tetrahedron of degree n: p_ijk stored layer by layer (k outer); layer k is a triangle of
// degree n - k stored as above. Layer k = 0 is the base (Def. 2).
#pragma once

#include <cstddef>

namespace bzg {

constexpr std::size_t triangle_size(int n) {
  return n < 0 ? 0 : static_cast<std::size_t>((n + 1) * (n + 2) / 2);
}

constexpr std::size_t triangle_index(int n, int i, int j) {
  return static_cast<std::size_t>(j * (n + 1) - j * (j - 1) / 2 + i);
}

constexpr std::size_t tet_size(int n) {
  return n < 0 ? 0 : static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6);
}

constexpr std::size_t tet_index(int n, int i, int j, int k) {
  return tet_size(n) - tet_size(n - k) + triangle_index(n - k, i, j);
}

}  // namespace bzg
