// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/rectangle.h"

#include <algorithm>
#include <ostream>
#include <stdexcept>

namespace bzg {

namespace {

Scalar binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  mpz_class out;
  mpz_bin_uiui(out.get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(k));
  return Scalar(out);
}

// Sec. 3.2: p'_ab = 1 / C(m+n, n) * sum_{j=0}^{a} sum_{k=max(0, b-m+j)}^{min(b, n-a+j)}
//                    p_jk C(a, j) C(b, k) C(m+n-a-b, m+k-j-b).
BezierTriangle goldman_filip(const BezierRectangle& r) {
  const int m = r.degree_u, n = r.degree_v, d = m + n;
  const Scalar scale = 1 / binomial(d, n);
  auto out = BezierTriangle::filled(d, Vec3{});
  for_each_triangle_index(d, [&](int a, int b) {
    Vec3 sum;
    for (int j = 0; j <= std::min(a, m); ++j) {
      for (int k = std::max(0, b - m + j); k <= std::min({b, n - a + j, n}); ++k) {
        const Scalar w = binomial(a, j) * binomial(b, k) * binomial(d - a - b, m + k - j - b);
        sum += w * r.at(j, k);
      }
    }
    out.at(a, b) = scale * sum;
  });
  return out;
}

}  // namespace

std::ostream& operator<<(std::ostream& os, const BezierRectangle& r) {
  os << "BezierRectangle(degree " << r.degree_u << " x " << r.degree_v << ":";
  for (const Vec3& p : r.points) os << ' ' << p;
  return os << ')';
}

Vec3 evaluate(const BezierRectangle& r, const Scalar& u, const Scalar& v) {
  std::vector<Vec3> column;
  for (int i = 0; i <= r.degree_u; ++i) {
    std::vector<Vec3> row(r.points.begin() + i * (r.degree_v + 1),
                          r.points.begin() + (i + 1) * (r.degree_v + 1));
    for (int s = r.degree_v; s > 0; --s)
      for (int j = 0; j < s; ++j) row[j] = (1 - v) * row[j] + v * row[j + 1];
    column.push_back(row[0]);
  }
  for (int s = r.degree_u; s > 0; --s)
    for (int i = 0; i < s; ++i) column[i] = (1 - u) * column[i] + u * column[i + 1];
  return column[0];
}

std::array<BezierTriangle, 2> rectangle_to_triangles(const BezierRectangle& r) {
  if (r.degree_u < 0 || r.degree_v < 0 || r.degree_u + r.degree_v < 1 ||
      r.points.size() != static_cast<std::size_t>((r.degree_u + 1) * (r.degree_v + 1)))
    throw std::invalid_argument("rectangle_to_triangles: control net does not match the degree");
  BezierRectangle reversed = r;
  std::reverse(reversed.points.begin(), reversed.points.end());
  return {goldman_filip(r), goldman_filip(reversed)};
}

}  // namespace bzg
