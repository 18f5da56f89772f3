// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/lagrange_nodes.h"

namespace bzg {

std::vector<Vec3> lagrange_nodes(const BezierTet& h, const std::vector<std::array<int, 3>>& lattice) {
  const int n = h.degree();
  std::vector<Vec3> out;
  for (const auto& a : lattice) out.push_back(evaluate(h, rational(a[0], n), rational(a[1], n), rational(a[2], n)));
  return out;
}

std::vector<std::array<double, 3>> rounded(const std::vector<Vec3>& points) {
  std::vector<std::array<double, 3>> out;
  for (const Vec3& p : points) out.push_back({nearest_double(p.x), nearest_double(p.y), nearest_double(p.z)});
  return out;
}

}  // namespace bzg
