// SPDX-License-Identifier: AGPL-3.0-or-later
// Flat pieces: a Bezier triangle whose control points are the affine lattice of its corners is
// a plane triangle, and for two of those intersection is decided exactly, with a witness point.
#pragma once

#include <array>
#include <optional>

#include "reference/core/bezier_triangle.h"

namespace bzg {

bool is_flat(const BezierTriangle& t);

// A point common to the two (closed) plane triangles, if any: b's part in a's plane clipped
// to a, or a's part in b's plane clipped to b (exact rationals).
std::optional<Vec3> common_point(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

}  // namespace bzg
