// SPDX-License-Identifier: AGPL-3.0-or-later
// Points and sub-triangles of the unit parameter triangle {(u, v) | u, v >= 0, u + v <= 1}
// (Sec. 3.1). Sub-patches remember their parameter triangle in their parent's domain.
#pragma once

#include <array>
#include <iosfwd>

#include "reference/core/scalar.h"

namespace bzg {

struct ParamPoint {
  Scalar u, v;
  friend bool operator==(const ParamPoint& a, const ParamPoint& b) {
    return a.u == b.u && a.v == b.v;
  }
};

// Barycentric weights of (u, v) on the corners (p_00, p_n0, p_0n) = ((0,0), (1,0), (0,1)).
std::array<Scalar, 3> barycentric(const ParamPoint& p);

// Corners c0, c1, c2 of a triangle in the parameter plane, counter-clockwise when
// signed_area > 0. Local edge e runs from corner e to corner (e + 1) mod 3.
using ParamTriangle = std::array<ParamPoint, 3>;

ParamTriangle unit_param_triangle();
Scalar signed_area(const ParamTriangle& t);
// The point of t with local coordinates p (p in the unit triangle maps into t).
ParamPoint map_to(const ParamTriangle& t, const ParamPoint& p);
// t's corners mapped through outer: the domain of a sub-triangle of a sub-triangle.
// The inverse of map_to: p's local coordinates in t. Precondition: signed_area(t) != 0.
ParamPoint local_coordinates(const ParamTriangle& t, const ParamPoint& p);
ParamTriangle compose(const ParamTriangle& outer, const ParamTriangle& t);
ParamPoint midpoint(const ParamPoint& a, const ParamPoint& b);
// Closed containment test, exact.
bool contains(const ParamTriangle& t, const ParamPoint& p);

// Local edge e of the unit triangle runs from corner e to corner e + 1 (mod 3): v = 0,
// u + v = 1, u = 0. Is p on it (exact)? Its point at w in [0, 1] along that direction.
bool on_unit_edge(const ParamPoint& p, int e);
ParamPoint unit_edge_point(int e, const Scalar& w);

std::ostream& operator<<(std::ostream& os, const ParamPoint& p);
std::ostream& operator<<(std::ostream& os, const ParamTriangle& t);

}  // namespace bzg
