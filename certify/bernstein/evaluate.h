// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact pointwise evaluation for the certifier: det J of a Bezier tetrahedron at a rational
// point, by de Casteljau on the derivative nets (eq. 1 and 2). Used for the witness values of
// Irregular verdicts, independently of the coefficient computation.
#pragma once

#include <gmpxx.h>

#include <vector>

#include "certify/bernstein/subdivision.h"
#include "certify/io/patch_file.h"

namespace bzg::certify {

// det J_H(u, v, w) with b = (u, v, w, 1 - u - v - w); points in storage order, degree n.
mpq_class jacobian_determinant_at(const std::vector<RawPoint>& points, int n, const Barycentric& b);

// H(u, v, w) itself.
RawPoint evaluate_tet(const std::vector<RawPoint>& points, int n, const Barycentric& b);

}  // namespace bzg::certify
