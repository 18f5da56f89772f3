// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact tests for "a plane through the origin supports all these vectors" (Sec. 4.1: n
// supports v iff n.v > 0), in 3D and in 2D, returning a witness normal.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "reference/core/vec3.h"

namespace bzg {

using Vec2 = std::array<Scalar, 2>;

// A normal m with m.v > 0 for every v, if one exists (all v in an open half-plane). Exact.
std::optional<Vec2> open_half_plane_normal(const std::vector<Vec2>& vs);

// A normal m with m.v > 0 for every v, if one exists (all v in an open half-space). Exact:
// if such normals exist, the closure {m : m.v >= 0} is a polyhedral cone whose extreme rays
// (or, when the vectors span only a plane or a line, the rays of its pointed part) are among
// +-(v_i x v_j), +-(m0 x v_k) with m0 normal to that plane, or the v_k; the sum of all
// candidates that lie in the closure is then interior, i.e. a witness. O(m^3).
std::optional<Vec3> open_half_space_normal(const std::vector<Vec3>& vs);

// A quick, one-sided version for certificates that subdivide when they fail: the perceptron
// (m <- m + v/|v|_1 for each violated v, starting from the sum) for a bounded number of
// rounds. A returned m strictly supports every v (checked exactly); nothing means "not
// found", not "none exists".
std::optional<Vec3> find_half_space_normal(const std::vector<Vec3>& vs, std::size_t rounds = 32);

// The same, then, for vectors that lie close to a plane with normal `hint` (where the
// perceptron needs many rounds because the margin is thin), the exact 2D test on their
// projections onto that plane: a normal found there, lifted, supports the vectors in 3D since
// m.v depends only on v's projection when m is orthogonal to hint.
std::optional<Vec3> find_half_space_normal(const std::vector<Vec3>& vs, const Vec3& hint);

}  // namespace bzg
