// SPDX-License-Identifier: AGPL-3.0-or-later
// Guardability of a Bezier triangle (Sec. 4.1): Def. 3 (a plane supporting all blue and red
// vectors, and a plane separating blue from red), Def. 4 (both planes orthogonal to the base
// plane, tested in the 2D projection onto it), Def. 5 (orthogonally guardable in at least two
// of the three index rotations). Exact.
#pragma once

#include <array>
#include <optional>

#include "reference/core/bezier_triangle.h"

namespace bzg {

// The base normal n = (p_n0 - p_00) x (p_0n - p_00): not unit (Sec. 4.7 never needs one).
Vec3 base_normal(const BezierTriangle& p);

struct GuardPlanes {
  Vec3 supporting;  // n1 with n1.v > 0 for all blue and red v
  Vec3 separating;  // n2 with n2.b > 0 for blue b and n2.r < 0 for red r
};

// Def. 3: the two planes, if both exist.
std::optional<GuardPlanes> guard_planes(const BezierTriangle& p);
bool is_guardable(const BezierTriangle& p);

// Def. 4: the two planes orthogonal to the base plane (n1.n = n2.n = 0), if both exist.
// Precondition for a "yes": the corners are not collinear (n != 0).
std::optional<GuardPlanes> orthogonal_guard_planes(const BezierTriangle& p);
bool is_orthogonally_guardable(const BezierTriangle& p);

// Def. 5: which of the rotations rotate^r(p), r = 0, 1, 2 (triangle_net.h), are orthogonally
// guardable; strongly guardable when at least two are.
std::array<bool, 3> orthogonally_guardable_rotations(const BezierTriangle& p);
bool is_strongly_guardable(const BezierTriangle& p);

// rotate applied r times.
BezierTriangle rotated(const BezierTriangle& p, int r);

}  // namespace bzg
