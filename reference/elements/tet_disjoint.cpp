// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/tet_disjoint.h"

#include <vector>

namespace bzg {

namespace {

constexpr std::array<std::array<int, 2>, 6> kEdges{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
constexpr std::array<std::array<int, 3>, 4> kFacets{{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

Vec3 corner(const StraightTet& t, int i) { return t[static_cast<std::size_t>(i)]; }

// The projections of both onto m touch in at most one value.
bool separates(const StraightTet& a, const StraightTet& b, const Vec3& m) {
  Scalar a_min = dot(m, a[0]), a_max = a_min, b_min = dot(m, b[0]), b_max = b_min;
  for (std::size_t i = 1; i < 4; ++i) {
    const Scalar da = dot(m, a[i]), db = dot(m, b[i]);
    if (da < a_min) a_min = da;
    if (da > a_max) a_max = da;
    if (db < b_min) b_min = db;
    if (db > b_max) b_max = db;
  }
  return a_max <= b_min || b_max <= a_min;
}

}  // namespace

StraightTet linear_version(const BezierTet& h) {
  const int n = h.degree();
  return {h.at(0, 0, 0), h.at(n, 0, 0), h.at(0, n, 0), h.at(0, 0, n)};
}

bool interiors_disjoint(const StraightTet& a, const StraightTet& b) {
  std::vector<Vec3> axes;
  for (const StraightTet* t : {&a, &b})
    for (const auto& f : kFacets)
      axes.push_back(cross(corner(*t, f[1]) - corner(*t, f[0]), corner(*t, f[2]) - corner(*t, f[0])));
  for (const auto& ea : kEdges)
    for (const auto& eb : kEdges)
      axes.push_back(cross(corner(a, ea[1]) - corner(a, ea[0]), corner(b, eb[1]) - corner(b, eb[0])));
  for (const Vec3& m : axes)
    if (m != Vec3{} && separates(a, b, m)) return true;
  return false;
}

}  // namespace bzg
