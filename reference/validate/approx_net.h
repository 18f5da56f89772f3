// SPDX-License-Identifier: AGPL-3.0-or-later
// A control net rounded to doubles, for searches whose results are checked exactly afterwards
// (crossing_witness.h, common_point.h). Nothing is decided in doubles.
#pragma once

#include <array>
#include <vector>

#include "reference/core/triangle_net.h"
#include "reference/core/vec3.h"

namespace bzg {

using D3 = std::array<double, 3>;

struct ApproxNet {
  int degree = 0;
  std::vector<D3> points;  // triangle_index order, as TriangleNet
};

ApproxNet approximate(const TriangleNet<Vec3>& net);
// De Casteljau in doubles at (u, v).
D3 evaluate(const ApproxNet& net, double u, double v);
// det(a, b, c) in doubles.
double det3(const D3& a, const D3& b, const D3& c);

}  // namespace bzg
