// SPDX-License-Identifier: AGPL-3.0-or-later
// TetPoly<Num>: coefficients of a polynomial of degree N on a tetrahedron, in storage order
// (simplex.h). Which basis they refer to (Bernstein, or Bernstein scaled by multinomials) is
// said where each is produced.
#pragma once

#include <vector>

#include "certify/bernstein/simplex.h"

namespace bzg::certify {

template <class Num>
struct TetPoly {
  int degree = 0;
  std::vector<Num> coeffs;

  static TetPoly zeros(int n) { return TetPoly{n, std::vector<Num>(simplex3_count(n), Num(0))}; }
  Num& at(const Index4& a) { return coeffs[simplex3_index(degree, a)]; }
  const Num& at(const Index4& a) const { return coeffs[simplex3_index(degree, a)]; }
  // The coefficient at corner p, the vertex where barycentric coordinate p is 1 (simplex.h:
  // 0 the u-vertex, 1 the v-vertex, 2 the w-vertex, 3 the origin). It is the polynomial's value
  // there (corner interpolation of the Bernstein basis).
  const Num& corner(int p) const {
    Index4 a{0, 0, 0, 0};
    a[static_cast<std::size_t>(p)] = degree;
    return at(a);
  }
};

}  // namespace bzg::certify
