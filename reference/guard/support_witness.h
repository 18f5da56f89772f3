// SPDX-License-Identifier: AGPL-3.0-or-later
// Fast exact yes-answers for "all these vectors lie in an open half-space" (Sec. 4.1,
// Def. 3 and 4): a candidate normal found in floating point (the perceptron on the rounded,
// 1-normalised vectors), then checked exactly, m . v > 0 for every v in rationals. The
// doubles only propose; a candidate that fails the exact check means nothing, and the caller
// then decides exactly (open_half_space_normal, open_half_plane_normal). The check m . v > 0
// goes through the filter of dot_filter.h (written error bound, exact when it cannot decide),
// so every returned witness is exact.
#pragma once

#include <optional>
#include <vector>

#include "reference/core/vec3.h"

namespace bzg {

// An exact m with m . v > 0 for every v, or nothing (not found; one may still exist). With a
// non-zero `plane_normal`, m is orthogonal to it (the candidate is projected exactly).
std::optional<Vec3> quick_support_witness(const std::vector<Vec3>& vs, const Vec3& plane_normal = Vec3{});

}  // namespace bzg
