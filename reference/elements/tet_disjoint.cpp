// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/tet_disjoint.h"

#include <vector>

namespace bzg {

namespace {

constexpr std::array<std::array<int, 2>, 6> kEdges{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

// Facet {f0, f1, f2} (f0 < f1 < f2) as the pair of kEdges indices of (f0, f1) and (f0, f2):
// its normal (c[f1] - c[f0]) x (c[f2] - c[f0]).
constexpr std::array<std::array<std::size_t, 2>, 4> kFacetEdges{{{3, 4}, {1, 2}, {0, 2}, {0, 1}}};

std::array<Vec3, 6> edge_vectors(const StraightTet& t) {
  std::array<Vec3, 6> out;
  for (std::size_t k = 0; k < 6; ++k)
    out[k] = t[static_cast<std::size_t>(kEdges[k][1])] - t[static_cast<std::size_t>(kEdges[k][0])];
  return out;
}

// The projections of both onto m touch in at most one value.
bool separates(const StraightTet& a, const StraightTet& b, const Vec3& m) {
  const Projections p = project(a, b, m);
  return p.a_max <= p.b_min || p.b_max <= p.a_min;
}

}  // namespace

Projections project(const StraightTet& a, const StraightTet& b, const Vec3& m) {
  Scalar a_min = dot(m, a[0]), a_max = a_min, b_min = dot(m, b[0]), b_max = b_min;
  for (std::size_t i = 1; i < 4; ++i) {
    const Scalar da = dot(m, a[i]), db = dot(m, b[i]);
    if (da < a_min) a_min = da;
    if (da > a_max) a_max = da;
    if (db < b_min) b_min = db;
    if (db > b_max) b_max = db;
  }
  return {a_min, a_max, b_min, b_max};
}

StraightTet linear_version(const BezierTet& h) {
  const int n = h.degree();
  return {h.at(0, 0, 0), h.at(n, 0, 0), h.at(0, n, 0), h.at(0, 0, n)};
}

bool interiors_disjoint(const StraightTet& a, const StraightTet& b) {
  // The axes in the same order as before, each made only when the earlier ones failed (the
  // answer is "some axis separates", so stopping at the first one changes nothing).
  const std::array<Vec3, 6> ea = edge_vectors(a), eb = edge_vectors(b);
  const auto tried = [&](const Vec3& m) { return m != Vec3{} && separates(a, b, m); };
  for (const auto* e : {&ea, &eb})
    for (const auto& f : kFacetEdges)
      if (tried(cross((*e)[f[0]], (*e)[f[1]]))) return true;
  for (const Vec3& u : ea)
    for (const Vec3& w : eb)
      if (tried(cross(u, w))) return true;
  return false;
}

}  // namespace bzg
