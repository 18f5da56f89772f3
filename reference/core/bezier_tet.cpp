// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/bezier_tet.h"

namespace bzg {

TetNet<Vec3> blue_vectors(const BezierTet& h) { return differences(h, 0); }
TetNet<Vec3> red_vectors(const BezierTet& h) { return differences(h, 1); }
TetNet<Vec3> green_vectors(const BezierTet& h) { return differences(h, 2); }

BezierTriangle base(const BezierTet& h) { return layer(h, 0); }

std::array<Vec3, 3> jacobian_columns(const BezierTet& h, const Scalar& u, const Scalar& v,
                                     const Scalar& w) {
  const Scalar n(h.degree());
  return {n * evaluate(blue_vectors(h), u, v, w), n * evaluate(red_vectors(h), u, v, w),
          n * evaluate(green_vectors(h), u, v, w)};
}

Scalar jacobian_determinant(const BezierTet& h, const Scalar& u, const Scalar& v,
                            const Scalar& w) {
  const auto c = jacobian_columns(h, u, v, w);
  return det(c[0], c[1], c[2]);
}

}  // namespace bzg
