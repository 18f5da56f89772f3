// SPDX-License-Identifier: AGPL-3.0-or-later
// Cones, tangent planes, extreme planes and the guard region of a Bezier triangle (Sec. 4.1.1,
// Sec. 4.2.1, Fig. 5 and 6).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "reference/core/bezier_triangle.h"

namespace bzg {

// The closed half-space {x : normal . x >= offset}.
struct HalfSpace {
  Vec3 normal;
  Scalar offset;
  bool contains(const Vec3& x) const { return dot(normal, x) >= offset; }
};

// The four oriented planes through the origin tangent to both the blue cone C0 and the red
// cone C1, each spanned by a blue vector b and a red vector r with normal b x r, so that
// (T n C0, T n C1, normal) is right-handed. First sign: the side holding C0; second: C1.
struct TangentPlanes {
  Vec3 pp, mm, mp, pm;  // normals of T++, T--, T-+, T+-
  std::array<Vec3, 4> normals() const { return {pp, mm, mp, pm}; }
};

// Searches all pairs (b, r) in index order and keeps, for each of the four kinds, the first
// pair whose plane has the cones on the required sides (weakly). Pairs spanning the same plane
// give the same oriented normal up to a positive factor, so this tie-break does not change the
// guard region. Nothing if some kind has no pair (then the triangle is not guardable).
std::optional<TangentPlanes> tangent_planes(const BezierTriangle& p);

// The same search literally over all pairs with rational side tests: the slow version,
// kept for comparison tests (it must give the same normals, coordinate for coordinate).
std::optional<TangentPlanes> tangent_planes_all_pairs(const BezierTriangle& p);

// The extreme plane of the family with normal m: the translate through the control point
// with the largest m . p_ij, so no control point lies on its positive side (Sec. 4.2.2).
HalfSpace extreme_plane(const BezierTriangle& p, const Vec3& m);

// G_P as the intersection of the positive half-spaces of the extreme planes of the tangent
// planes of the given index rotations (triangle_net.h rotate): {0} for Algorithm 2 (4
// half-spaces), two rotations for the construction of Lemma 4 (8 half-spaces). Nothing if a
// rotation has no tangent planes.
std::optional<std::vector<HalfSpace>> guard_region(const BezierTriangle& p,
                                                   const std::vector<int>& rotations);

bool in_region(const std::vector<HalfSpace>& region, const Vec3& x);

}  // namespace bzg
