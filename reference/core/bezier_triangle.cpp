// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/bezier_triangle.h"

namespace bzg {

namespace {
TriangleNet<Vec3> scaled(TriangleNet<Vec3> net, const Scalar& s) {
  for_each_triangle_index(net.degree(), [&](int i, int j) { net.at(i, j) *= s; });
  return net;
}
}  // namespace

TriangleNet<Vec3> blue_vectors(const BezierTriangle& p) { return differences_u(p); }
TriangleNet<Vec3> red_vectors(const BezierTriangle& p) { return differences_v(p); }

TriangleNet<Vec3> partial_u(const BezierTriangle& p) {
  return scaled(blue_vectors(p), Scalar(p.degree()));
}

TriangleNet<Vec3> partial_v(const BezierTriangle& p) {
  return scaled(red_vectors(p), Scalar(p.degree()));
}

}  // namespace bzg
