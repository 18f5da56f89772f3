// SPDX-License-Identifier: AGPL-3.0-or-later
// The signed volume a closed oriented surface of Bezier triangles encloses, exactly:
// V = integral over S of z n_z dA (divergence theorem with the field (0, 0, z)), so per facet
// the integral of z (x_u y_v - x_v y_u) over the parameter triangle, a polynomial of degree
// 3n - 2 in Bernstein form whose integral is the mean of its coefficients times the area
// (proofs_notes/injectivity_certificate.md, several boundary components). For an embedded
// closed connected surface, V = +-vol(inside), + when the orientation points outward.
#pragma once

#include <gmpxx.h>

#include <array>
#include <optional>
#include <vector>

#include "certify/bernstein/bounded_double.h"

#include "certify/checks/boundary_embedding.h"

namespace bzg::certify {

// The integral of z (x_u y_v - x_v y_u) du dv over {u, v >= 0, u + v <= 1} for the facet
// F(u, v) = sum B_(1-u-v, u, v) p: its contribution to V with its corner order's orientation.
mpq_class facet_volume_term(const TrianglePatch& facet);

// The same computation in doubles with a forward-error bound (bounded_double.h), for the
// filter that decides a component's sign; nothing when a coordinate is outside its range.
std::optional<BoundedDouble> facet_volume_filtered(const TrianglePatch& facet);
// The same from control points that are already bounded doubles (filter inputs in range).
BoundedDouble facet_volume_bounded(const std::vector<std::array<BoundedDouble, 3>>& net, int n);

}  // namespace bzg::certify
