// SPDX-License-Identifier: AGPL-3.0-or-later
// A floating-point filter for the sign of an exact dot product m . v > 0 (Shewchuk-style: the
// fast path and its error bound here, the exact path is `dot` itself; a filter that cannot
// decide answers "unknown" and the caller computes exactly).
//
// Error bound (u = 2^-53). Coordinates are converted by mpq_get_d, which truncates: every
// x_d = x (1 + a) with |a| < 2u, as long as x_d is 0 only for x = 0 and is not subnormal
// (checked). Then |m_d,i v_d,i - m_i v_i| <= (4u + 4u^2) |m_i v_i|, and the 3-term sum in
// doubles adds at most gamma_3 = 3u / (1 - 3u) times A = sum |m_d,i v_d,i|. With
// sum |m_i v_i| <= A / (1 - 2u)^2 and A <= fl(A) / (1 - gamma_3), the computed s = fl(m_d . v_d)
// is within 7.1 u fl(A) of m . v (products falling below the normal range add at most
// 3 * 2^-1074, covered below). So s > 8 u fl(A) with fl(A) >= 2^-900 proves m . v > 0, and
// s < -8 u fl(A) proves m . v < 0. tests/guard/test_dot_filter.cpp checks the filter against
// the exact sign on random and nearly orthogonal rational vectors.
#pragma once

#include <array>
#include <optional>

#include "reference/core/vec3.h"

namespace bzg {

// The doubles of a vector for the filter, or nothing when a coordinate would break the bound
// (infinite, subnormal, or 0 for a non-zero rational).
std::optional<std::array<double, 3>> filter_doubles(const Vec3& v);

// +1 or -1 when the filter proves the sign of m . v, 0 when it cannot decide.
int filtered_dot_sign(const std::array<double, 3>& m, const std::array<double, 3>& v);

// m . v > 0, exactly: the filter first (md: filter_doubles(m)), then exact arithmetic.
bool dot_positive(const Vec3& m, const std::optional<std::array<double, 3>>& md, const Vec3& v);

}  // namespace bzg
