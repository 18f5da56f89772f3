// SPDX-License-Identifier: AGPL-3.0-or-later
// BezierTriangle: a 3D Bezier triangle of degree n >= 1 (Def. 1) with exact control points,
// and its blue and red vectors Gamma^0, Gamma^1 and partial derivatives.
#pragma once

#include "reference/core/de_casteljau.h"
#include "reference/core/degree_elevation.h"
#include "reference/core/triangle_net.h"
#include "reference/core/vec3.h"

namespace bzg {

using BezierTriangle = TriangleNet<Vec3>;
using ScalarTriangleNet = TriangleNet<Scalar>;

// Gamma^0_ij = p_(i+1)j - p_ij, i + j <= n - 1 (Def. 1), as a net of degree n - 1.
TriangleNet<Vec3> blue_vectors(const BezierTriangle& p);
// Gamma^1_ij = p_i(j+1) - p_ij, i + j <= n - 1 (Def. 1).
TriangleNet<Vec3> red_vectors(const BezierTriangle& p);

// dP/du = n sum Gamma^0_ij B^(n-1)_ij and dP/dv = n sum Gamma^1_ij B^(n-1)_ij, as nets of
// degree n - 1 (the triangle analogue of Sec. 3.1.1, eq. 1).
TriangleNet<Vec3> partial_u(const BezierTriangle& p);
TriangleNet<Vec3> partial_v(const BezierTriangle& p);

}  // namespace bzg
