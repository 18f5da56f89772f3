// SPDX-License-Identifier: AGPL-3.0-or-later
// The floating-point filter in front of the exact separating-axis test (overlaps.h). The
// argument is in proofs_notes/disjointness_test.md, "The floating-point filter".
#include <algorithm>

#include "certify/bernstein/simplex.h"
#include "certify/checks/embedding_filter.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/overlaps.h"

namespace bzg::certify {

namespace {

using BVec = std::array<BoundedDouble, 3>;

BVec sub(const BoundedPoint& a, const BoundedPoint& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
BVec cross(const BVec& a, const BVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
BoundedDouble dot(const BVec& a, const BVec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Eight corners (a's 0..3, b's 4..7) in classes of points known to have one projection on the
// axis: equal ids (the same exact point), and the corners the axis is built from (a facet's
// three corners lie in a plane normal to it; an edge's two ends project to one value on
// cross(edge, anything)). Differences within a class are exactly zero.
struct Classes {
  std::array<int, 8> parent{0, 1, 2, 3, 4, 5, 6, 7};
  int find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  }
  void unite(int i, int j) { parent[static_cast<std::size_t>(find(i))] = find(j); }
};

// Axis k (separated_on_axis's numbering) computed in bounded doubles, with its classes.
BVec axis(const FilterTet& a, const FilterTet& b, int k, Classes& c) {
  const auto face = [&](const FilterTet& t, int skip, int offset) {
    std::array<int, 3> f{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != skip) f[static_cast<std::size_t>(n++)] = i;
    c.unite(offset + f[0], offset + f[1]);
    c.unite(offset + f[0], offset + f[2]);
    const auto& p = t.corners;
    return cross(sub(p[static_cast<std::size_t>(f[1])], p[static_cast<std::size_t>(f[0])]),
                 sub(p[static_cast<std::size_t>(f[2])], p[static_cast<std::size_t>(f[0])]));
  };
  if (k < 4) return face(a, k, 0);
  if (k < 8) return face(b, k - 4, 4);
  const auto& ea = kTetEdges[static_cast<std::size_t>(k - 8) / 6];
  const auto& eb = kTetEdges[static_cast<std::size_t>(k - 8) % 6];
  c.unite(static_cast<int>(ea[0]), static_cast<int>(ea[1]));
  c.unite(4 + static_cast<int>(eb[0]), 4 + static_cast<int>(eb[1]));
  return cross(sub(a.corners[ea[1]], a.corners[ea[0]]), sub(b.corners[eb[1]], b.corners[eb[0]]));
}

// The classes of equal ids between a's corners (0..3) and b's (4..7), and the sixteen
// differences b_j - a_i: the same on every axis of a pair, so made once per pair.
struct PairTerms {
  Classes shared;
  std::array<std::array<BVec, 4>, 4> diff;  // diff[i][j] = b_j - a_i
};

PairTerms pair_terms(const FilterTet& a, const FilterTet& b) {
  PairTerms t;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      if (a.ids[i] == b.ids[j]) t.shared.unite(static_cast<int>(i), 4 + static_cast<int>(j));
      t.diff[i][j] = sub(b.corners[j], a.corners[i]);
    }
  return t;
}

// The same edge in both (equal ids at its ends, either way round): m = e x (+-e) = 0, which
// the exact test never calls separating. Needs only ids.
bool same_edge_axis(const FilterTet& a, const FilterTet& b, int k) {
  if (k < 8) return false;
  const auto& ea = kTetEdges[static_cast<std::size_t>(k - 8) / 6];
  const auto& eb = kTetEdges[static_cast<std::size_t>(k - 8) % 6];
  const std::array<std::uint32_t, 2> ia{a.ids[ea[0]], a.ids[ea[1]]};
  const std::array<std::uint32_t, 2> ib{b.ids[eb[0]], b.ids[eb[1]]};
  return ia == ib || (ia[0] == ib[1] && ia[1] == ib[0]);
}

// Weakly separated on m iff max_i m.a_i <= min_j m.b_j or the other way round, i.e. iff the
// sixteen d_ij = m.(b_j - a_i) are all >= 0 (or all <= 0), with m != 0. The filter knows
// d_ij = 0 for a_i, b_j in one class and otherwise only a certain sign or nothing. Both signs
// certain decide "does not separate" whatever the other d_ij are, so the loop stops there.
AxisVerdict usable_axis_verdict(const FilterTet& a, const FilterTet& b, int k, const PairTerms& t) {
  Classes c = t.shared;
  const BVec m = axis(a, b, k, c);
  bool positive = false, negative = false, unknown = false;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (c.find(i) == c.find(4 + j)) continue;
      const auto s = dot(m, t.diff[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)])
                         .sign_if_certain();
      if (!s)
        unknown = true;
      else if (*s > 0)
        positive = true;
      else
        negative = true;
      // A certain nonzero d_ij also proves m != 0.
      if (positive && negative) return AxisVerdict::does_not_separate;
    }
  if (!unknown && (positive || negative)) return AxisVerdict::separates;
  return AxisVerdict::undecided;
}

AxisVerdict axis_verdict(const FilterTet& a, const FilterTet& b, int k, const PairTerms* t) {
  if (same_edge_axis(a, b, k)) return AxisVerdict::does_not_separate;
  if (t == nullptr) return AxisVerdict::undecided;
  return usable_axis_verdict(a, b, k, *t);
}

}  // namespace

AxisVerdict filter_axis(const FilterTet& a, const FilterTet& b, int k) {
  if (!a.usable || !b.usable) return axis_verdict(a, b, k, nullptr);
  const PairTerms t = pair_terms(a, b);
  return axis_verdict(a, b, k, &t);
}

std::optional<bool> disjoint_by_filter(const FilterTet& fa, const FilterTet& fb,
                                       std::array<bool, kAxes>& left, OverlapStats* stats) {
  left.fill(false);
  bool any_left = false;
  if (stats) ++stats->pairs;
  std::optional<PairTerms> terms;
  if (fa.usable && fb.usable) terms = pair_terms(fa, fb);
  for (int k = 0; k < kAxes; ++k) {
    const AxisVerdict v = axis_verdict(fa, fb, k, terms ? &*terms : nullptr);
    if (v == AxisVerdict::separates) {
      if (stats) ++stats->filter_decided;
      return true;
    }
    left[static_cast<std::size_t>(k)] = v == AxisVerdict::undecided;
    any_left = any_left || left[static_cast<std::size_t>(k)];
  }
  if (any_left) return std::nullopt;
  if (stats) ++stats->filter_decided;
  return false;
}

bool separated_on_axes(const Tet& a, const Tet& b, const std::array<bool, kAxes>& left,
                       OverlapStats* stats) {
  for (int k = 0; k < kAxes; ++k) {
    if (!left[static_cast<std::size_t>(k)]) continue;
    if (stats) ++stats->exact_axes;
    if (separated_on_axis(a, b, k)) return true;
  }
  return false;
}

bool interiors_disjoint(const Tet& a, const Tet& b, const FilterTet& fa, const FilterTet& fb,
                        OverlapStats* stats) {
  std::array<bool, kAxes> left{};
  const std::optional<bool> by_filter = disjoint_by_filter(fa, fb, left, stats);
  return by_filter ? *by_filter : separated_on_axes(a, b, left, stats);
}

namespace {

std::optional<BoundedPoint> bounded_point(const RawPoint& p) {
  BoundedPoint q;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto x = bounded_input(p[k]);
    if (!x) return std::nullopt;
    q[k] = *x;
  }
  return q;
}

FilterTet from_points(const Tet& t) {
  FilterTet f;
  f.usable = true;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto q = bounded_point(t[i]);
    if (!q) return FilterTet{};
    f.corners[i] = *q;
  }
  return f;
}

}  // namespace

std::pair<FilterTet, FilterTet> filter_tets(const Tet& a, const Tet& b) {
  FilterTet fa = from_points(a), fb = from_points(b);
  // Ids: the index of the first equal corner among a's then b's.
  std::array<const RawPoint*, 8> all{&a[0], &a[1], &a[2], &a[3], &b[0], &b[1], &b[2], &b[3]};
  std::array<std::uint32_t, 8> id{};
  for (std::uint32_t i = 0; i < 8; ++i) {
    id[i] = i;
    for (std::uint32_t j = 0; j < i; ++j)
      if (*all[i] == *all[j]) {
        id[i] = id[j];
        break;
      }
  }
  for (std::size_t i = 0; i < 4; ++i) {
    fa.ids[i] = id[i];
    fb.ids[i] = id[4 + i];
  }
  return {fa, fb};
}

FilterTet filter_tet(const MeshView& mesh, std::size_t e) {
  const int n = mesh.degree(e);
  const std::array<std::size_t, 4> corner{simplex3_index(n, 0, 0, 0), simplex3_index(n, n, 0, 0),
                                          simplex3_index(n, 0, n, 0), simplex3_index(n, 0, 0, n)};
  FilterTet f;
  for (std::size_t i = 0; i < 4; ++i) f.ids[i] = mesh.ids(e)[corner[i]];
  std::array<BoundedPoint, simplex3_count(kMaxCertifyDegree)> net;
  if (!mesh.bounded(e, net)) return f;
  for (std::size_t i = 0; i < 4; ++i) f.corners[i] = net[corner[i]];
  f.usable = true;
  return f;
}

}  // namespace bzg::certify
