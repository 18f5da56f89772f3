// SPDX-License-Identifier: AGPL-3.0-or-later
// BezierTet: a Bezier tetrahedron of degree n >= 1 (Def. 2) with blue, red and green vectors
// Delta^0, Delta^1, Delta^2, its base (layer k = 0), and the Jacobian of Sec. 3.1.1.
#pragma once

#include <array>

#include "reference/core/bezier_triangle.h"
#include "reference/core/tet_net.h"
#include "reference/core/vec3.h"

namespace bzg {

using BezierTet = TetNet<Vec3>;

// Delta^0_ijk = p_(i+1)jk - p_ijk, Delta^1 along j, Delta^2 along k (Def. 2), degree n - 1.
TetNet<Vec3> blue_vectors(const BezierTet& h);
TetNet<Vec3> red_vectors(const BezierTet& h);
TetNet<Vec3> green_vectors(const BezierTet& h);

// The base of H: the Bezier triangle of its control points p_ij0 (Def. 2).
BezierTriangle base(const BezierTet& h);

// The columns dH/du, dH/dv, dH/dw at (u, v, w) (eq. 1).
std::array<Vec3, 3> jacobian_columns(const BezierTet& h, const Scalar& u, const Scalar& v,
                                     const Scalar& w);
// det J_H at (u, v, w) (eq. 2); positive everywhere on the closed tetrahedron iff regular.
Scalar jacobian_determinant(const BezierTet& h, const Scalar& u, const Scalar& v,
                            const Scalar& w);

}  // namespace bzg
