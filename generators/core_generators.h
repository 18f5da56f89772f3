// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators for the exact Bezier core: small rationals, points, parameter points
// and triangles, Bezier triangles, rectangles and tetrahedra of any degree. Values are built
// directly (no discarding), with small numerators and denominators so exact arithmetic stays
// fast; every value prints exactly through operator<<.
#pragma once

#include <rapidcheck.h>

#include "reference/core/bezier_tet.h"
#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"
#include "reference/core/rectangle.h"

namespace bzg::gen {

// p/q with |p| <= 64 and 1 <= q <= 8.
inline rc::Gen<Scalar> small_rational() {
  return rc::gen::exec([] {
    const int num = *rc::gen::inRange(-64, 65);
    return rational(num, *rc::gen::inRange(1, 9));
  });
}

inline rc::Gen<Vec3> small_vec3() {
  return rc::gen::exec([] {
    return Vec3(*small_rational(), *small_rational(), *small_rational());
  });
}

// A point of the closed unit parameter triangle, corners and edges included: (i/d, j/d).
inline rc::Gen<ParamPoint> param_point() {
  return rc::gen::exec([] {
    const int d = *rc::gen::inRange(1, 17);
    const int i = *rc::gen::inRange(0, d + 1);
    const int j = *rc::gen::inRange(0, d - i + 1);
    return ParamPoint{rational(i, d), rational(j, d)};
  });
}

// Three points of the unit triangle; possibly degenerate or clockwise.
inline rc::Gen<ParamTriangle> param_triangle() {
  return rc::gen::exec([] { return ParamTriangle{*param_point(), *param_point(), *param_point()}; });
}

inline rc::Gen<BezierTriangle> bezier_triangle(int min_degree, int max_degree) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_degree, max_degree + 1);
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < triangle_size(n); ++i) pts.push_back(*small_vec3());
    return BezierTriangle(n, std::move(pts));
  });
}

inline rc::Gen<BezierRectangle> bezier_rectangle(int max_degree) {
  return rc::gen::exec([=] {
    const int m = *rc::gen::inRange(1, max_degree + 1);
    const int n = *rc::gen::inRange(1, max_degree + 1);
    std::vector<Vec3> pts;
    for (int i = 0; i < (m + 1) * (n + 1); ++i) pts.push_back(*small_vec3());
    return BezierRectangle{m, n, std::move(pts)};
  });
}

inline rc::Gen<BezierTet> bezier_tet(int min_degree, int max_degree) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_degree, max_degree + 1);
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < tet_size(n); ++i) pts.push_back(*small_vec3());
    return BezierTet(n, std::move(pts));
  });
}

}  // namespace bzg::gen

namespace rc {

template <>
struct Arbitrary<bzg::ParamPoint> {
  static Gen<bzg::ParamPoint> arbitrary() { return bzg::gen::param_point(); }
};

template <>
struct Arbitrary<bzg::BezierTriangle> {
  static Gen<bzg::BezierTriangle> arbitrary() { return bzg::gen::bezier_triangle(1, 6); }
};

template <>
struct Arbitrary<bzg::BezierRectangle> {
  static Gen<bzg::BezierRectangle> arbitrary() { return bzg::gen::bezier_rectangle(3); }
};

}  // namespace rc
