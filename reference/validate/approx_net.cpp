// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/approx_net.h"

namespace bzg {

ApproxNet approximate(const TriangleNet<Vec3>& net) {
  ApproxNet out{net.degree(), {}};
  out.points.reserve(net.points().size());
  for (const Vec3& p : net.points()) out.points.push_back({p.x.get_d(), p.y.get_d(), p.z.get_d()});
  return out;
}

D3 evaluate(const ApproxNet& net, double u, double v) {
  std::vector<D3> c = net.points;
  for (int m = net.degree; m > 0; --m)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i + j < m; ++i)
        for (std::size_t k = 0; k < 3; ++k)
          // In place: entry (i, j) of degree m - 1 only reads entries of degree m at or after it.
          c[triangle_index(m - 1, i, j)][k] = (1 - u - v) * c[triangle_index(m, i, j)][k] +
                                              u * c[triangle_index(m, i + 1, j)][k] +
                                              v * c[triangle_index(m, i, j + 1)][k];
  return c.front();
}

double det3(const D3& a, const D3& b, const D3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

}  // namespace bzg
