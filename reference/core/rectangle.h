// SPDX-License-Identifier: AGPL-3.0-or-later
// Tensor-product Bezier rectangles of degree (m, n) and their exact conversion into two
// Bezier triangles of degree m + n (Sec. 3.2, Goldman and Filip 1987).
#pragma once

#include <array>
#include <iosfwd>
#include <vector>

#include "reference/core/bezier_triangle.h"
#include "reference/core/vec3.h"

namespace bzg {

struct BezierRectangle {
  int degree_u = 0;          // m
  int degree_v = 0;          // n
  std::vector<Vec3> points;  // p_ij, i <= m, j <= n, at points[i * (n + 1) + j] (row-major)

  const Vec3& at(int i, int j) const {
    return points[static_cast<std::size_t>(i * (degree_v + 1) + j)];
  }
};

std::ostream& operator<<(std::ostream& os, const BezierRectangle& r);

// T(u, v) = sum p_ij B^m_i(u) B^n_j(v), by de Casteljau along v then u.
Vec3 evaluate(const BezierRectangle& r, const Scalar& u, const Scalar& v);

// The two triangles of degree m + n covering T exactly:
//   first:  P1(u, v) = T(u, v) on u + v <= 1, from the Goldman-Filip formula of Sec. 3.2;
//   second: P2(u, v) = T(1 - u, 1 - v), the same formula on the reversed array p_(m-i)(n-j).
// Both keep T's orientation, and they share the diagonal from T(1, 0) to T(0, 1) exactly.
std::array<BezierTriangle, 2> rectangle_to_triangles(const BezierRectangle& r);

}  // namespace bzg
