// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/bernstein/evaluate.h"

#include "certify/bernstein/simplex.h"

namespace bzg::certify {

namespace {

// De Casteljau on a net of degree n at b: n steps of q_a = sum_p b_p c_(a + e_p).
RawPoint de_casteljau(std::vector<RawPoint> net, int n, const Barycentric& b) {
  for (int m = n - 1; m >= 0; --m) {
    std::vector<RawPoint> next;
    for_each_index4(m, [&](const Index4& a) {
      RawPoint q{0, 0, 0};
      for (std::size_t p = 0; p < 4; ++p) {
        Index4 up = a;
        up[p] += 1;
        const RawPoint& c = net[simplex3_index(m + 1, up)];
        for (std::size_t k = 0; k < 3; ++k) q[k] += b[p] * c[k];
      }
      next.push_back(q);
    });
    net = std::move(next);
  }
  return net.front();
}

}  // namespace

RawPoint evaluate_tet(const std::vector<RawPoint>& points, int n, const Barycentric& b) {
  return de_casteljau(points, n, b);
}

mpq_class jacobian_determinant_at(const std::vector<RawPoint>& points, int n, const Barycentric& b) {
  std::array<RawPoint, 3> col;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<RawPoint> d;
    for_each_index4(n - 1, [&](const Index4& a) {
      Index4 next = a;
      next[static_cast<std::size_t>(axis)] += 1;
      const RawPoint& hi = points[simplex3_index(n, next)];
      const RawPoint& lo = points[simplex3_index(n, a)];
      d.push_back(RawPoint{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    });
    col[static_cast<std::size_t>(axis)] = de_casteljau(d, n - 1, b);
  }
  const auto& [a, bb, c] = col;
  const mpq_class det = a[0] * (bb[1] * c[2] - bb[2] * c[1]) - a[1] * (bb[0] * c[2] - bb[2] * c[0]) +
                        a[2] * (bb[0] * c[1] - bb[1] * c[0]);
  return det * n * n * n;
}

}  // namespace bzg::certify
