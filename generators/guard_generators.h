// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of regular Bezier triangles for the guardability and face element
// properties: graphs z = f(x, y) over a lattice triangle (always regular: the normal's
// z-component is the positive area element of the (x, y) map), of random degree and bump
// height, moved by a random rational rotation and translation.
#pragma once

#include <rapidcheck.h>

#include <array>

#include "generators/core_generators.h"

namespace bzg::gen {

// A rational rotation from the Cayley transform of a skew matrix: R = (I - S)^-1 (I + S).
inline std::array<Vec3, 3> rational_rotation(const Scalar& a, const Scalar& b, const Scalar& c) {
  // S = [[0, -c, b], [c, 0, -a], [-b, a, 0]]; closed form with d = 1 + a^2 + b^2 + c^2.
  const Scalar d = 1 + a * a + b * b + c * c;
  return {Vec3((1 + a * a - b * b - c * c) / d, 2 * (a * b + c) / d, 2 * (a * c - b) / d),
          Vec3(2 * (a * b - c) / d, (1 - a * a + b * b - c * c) / d, 2 * (b * c + a) / d),
          Vec3(2 * (a * c + b) / d, 2 * (b * c - a) / d, (1 - a * a - b * b + c * c) / d)};
}

inline Vec3 apply(const std::array<Vec3, 3>& columns, const Vec3& v) {
  return v.x * columns[0] + v.y * columns[1] + v.z * columns[2];
}

// Degree in [min_degree, max_degree]; heights z_ij = bump * k / 16 with |k| <= 16, where bump
// is drawn from `bumps`.
inline rc::Gen<BezierTriangle> graph_triangle(int min_degree, int max_degree,
                                              std::vector<Scalar> bumps) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_degree, max_degree + 1);
    const Scalar bump = *rc::gen::elementOf(bumps);
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4));
    const Vec3 shift = *small_vec3();
    auto p = BezierTriangle::filled(n, Vec3{});
    for_each_triangle_index(n, [&](int i, int j) {
      const Vec3 local(rational(i, n), rational(j, n), bump * rational(*rc::gen::inRange(-16, 17), 16));
      p.at(i, j) = apply(rot, local) + shift;
    });
    return p;
  });
}

// A genuinely curved triangle: every control point moved off the lattice in all three
// directions, p_ij = R((i/n, j/n, 0) + d_ij) + shift, drawn independently, so the blue and
// the red vectors span general 3-D cones (not two planes, as for graph_triangle). In-plane
// moves are at most bump / (2n) <= 1/(8n) for bump <= 1/4: every blue difference then has
// x-part >= 3/(4n) and |y-part| <= 1/(4n) (red likewise with x, y swapped), so the in-plane
// map is regular and the triangle, a graph over it, is regular too. Heights up to bump.
// Callers that need guardability take 1:4 pieces until it holds (Lemma 9).
inline rc::Gen<BezierTriangle> curved_triangle(int min_degree, int max_degree,
                                               std::vector<Scalar> bumps) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_degree, max_degree + 1);
    const Scalar bump = *rc::gen::elementOf(bumps);
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-6, 7), 5),
                                       rational(*rc::gen::inRange(-6, 7), 5),
                                       rational(*rc::gen::inRange(-6, 7), 5));
    const Vec3 shift = *small_vec3();
    const auto coordinate = [&](int den) -> Scalar { return bump * rational(*rc::gen::inRange(-16, 17), 16 * den); };
    auto p = BezierTriangle::filled(n, Vec3{});
    for_each_triangle_index(n, [&](int i, int j) {
      const Scalar dx = coordinate(2 * n), dy = coordinate(2 * n), dz = coordinate(1);
      p.at(i, j) = gen::apply(rot, Vec3(rational(i, n) + dx, rational(j, n) + dy, dz)) + shift;
    });
    return p;
  });
}

}  // namespace bzg::gen
