// SPDX-License-Identifier: AGPL-3.0-or-later
// Proposals of separating directions, in doubles: a direction is only ever a candidate; every
// caller verifies it exactly (mpq) or with a bounded floating-point filter (bounded_double.h).
// Shared by the boundary embedding's exact tests and their filter (embedding_filter.h).
#pragma once

#include <array>
#include <optional>
#include <span>

namespace bzg::certify::direction {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b);
V3 add(const V3& a, const V3& b);
V3 scale(const V3& a, double s);
double dot(const V3& a, const V3& b);
V3 cross(const V3& a, const V3& b);
V3 unit(const V3& a);  // 0 for a zero or non-finite vector
bool finite_nonzero(const V3& v);

// A direction m with m.x > 0 for every x (a strictly positive functional on their cone), in
// doubles: only a proposal. First the perceptron rule on unit vectors; with thin_cones, for
// thin cones (small margins) the extreme rays of the closed dual cone, which are among the
// +-(x_i cross x_j), summed: the sum of all extreme rays lies in the interior when the interior
// is not empty (O(k^2) for k vectors).
std::optional<V3> positive_direction(std::span<const V3> xs, bool thin_cones = true);

}  // namespace bzg::certify::direction
