// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/overlaps.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <optional>
#include <stdexcept>

#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/embedding_filter.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/parallel_jobs.h"

namespace bzg::certify {

namespace {

RawPoint sub(const RawPoint& a, const RawPoint& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
RawPoint cross(const RawPoint& a, const RawPoint& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
mpq_class dot(const RawPoint& a, const RawPoint& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
bool is_zero(const RawPoint& a) {
  return a[0] == 0 && a[1] == 0 && a[2] == 0;
}

template <std::size_t N, std::size_t M>
bool weakly_separated(const std::array<RawPoint, N>& a, const std::array<RawPoint, M>& b,
                      const RawPoint& m) {
  if (is_zero(m)) return false;
  mpq_class amin = dot(m, a[0]), amax = amin, bmin = dot(m, b[0]), bmax = bmin;
  for (const RawPoint& p : a) {
    const mpq_class d = dot(m, p);
    amin = std::min(amin, d);
    amax = std::max(amax, d);
  }
  for (const RawPoint& p : b) {
    const mpq_class d = dot(m, p);
    bmin = std::min(bmin, d);
    bmax = std::max(bmax, d);
  }
  return amax <= bmin || bmax <= amin;
}

std::vector<RawPoint> tet_edges(const Tet& t) {
  std::vector<RawPoint> e;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) e.push_back(sub(t[j], t[i]));
  return e;
}

std::vector<RawPoint> tet_face_normals(const Tet& t) {
  std::vector<RawPoint> n;
  for (std::size_t skip = 0; skip < 4; ++skip) {
    std::array<RawPoint, 3> f;
    std::size_t k = 0;
    for (std::size_t i = 0; i < 4; ++i)
      if (i != skip) f[k++] = t[i];
    n.push_back(cross(sub(f[1], f[0]), sub(f[2], f[0])));
  }
  return n;
}

template <class Points>
Box box_of(const Points& pts) {
  Box b{pts[0], pts[0]};
  for (const RawPoint& p : pts)
    for (std::size_t c = 0; c < 3; ++c) {
      b.lo[c] = std::min(b.lo[c], p[c]);
      b.hi[c] = std::max(b.hi[c], p[c]);
    }
  return b;
}

// Points of segment/polygon clipping: keep the part of `poly` (a convex polygon in the plane
// of `t`) on the inner side of each edge of t (orientation relative to t's normal).
std::vector<RawPoint> clip_to_triangle(std::vector<RawPoint> poly, const Tri& t) {
  const RawPoint n = cross(sub(t[1], t[0]), sub(t[2], t[0]));
  for (std::size_t e = 0; e < 3 && !poly.empty(); ++e) {
    const RawPoint& a = t[e];
    const RawPoint& b = t[(e + 1) % 3];
    auto side = [&](const RawPoint& p) { return dot(cross(sub(b, a), sub(p, a)), n); };
    std::vector<RawPoint> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const RawPoint& p = poly[i];
      const RawPoint& q = poly[(i + 1) % poly.size()];
      const mpq_class sp = side(p), sq = side(q);
      if (sp >= 0) out.push_back(p);
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
        const mpq_class s = sp / (sp - sq);
        out.push_back(
            {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])});
      }
    }
    poly = std::move(out);
  }
  return poly;
}

// The part of triangle b in the plane of a (a convex polygon, possibly empty), then clipped.
std::vector<RawPoint> intersection_points(const Tri& a, const Tri& b) {
  const RawPoint n = cross(sub(a[1], a[0]), sub(a[2], a[0]));
  std::array<mpq_class, 3> d;
  for (std::size_t i = 0; i < 3; ++i) d[i] = dot(n, sub(b[i], a[0]));
  std::vector<RawPoint> in_plane;
  if (d[0] == 0 && d[1] == 0 && d[2] == 0) {
    in_plane.assign(b.begin(), b.end());  // coplanar
  } else {
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t j = (i + 1) % 3;
      if (d[i] == 0) in_plane.push_back(b[i]);
      if ((d[i] > 0 && d[j] < 0) || (d[i] < 0 && d[j] > 0)) {
        const mpq_class s = d[i] / (d[i] - d[j]);
        in_plane.push_back({b[i][0] + s * (b[j][0] - b[i][0]), b[i][1] + s * (b[j][1] - b[i][1]),
                            b[i][2] + s * (b[j][2] - b[i][2])});
      }
    }
  }
  return clip_to_triangle(in_plane, a);
}

bool on_segment(const RawPoint& p, const RawPoint& a, const RawPoint& b) {
  const RawPoint ab = sub(b, a), ap = sub(p, a);
  if (!is_zero(cross(ab, ap))) return false;
  const mpq_class t = dot(ap, ab);
  return t >= 0 && t <= dot(ab, ab);
}

}  // namespace

bool interiors_disjoint(const Tet& a, const Tet& b) {
  for (const RawPoint& m : tet_face_normals(a))
    if (weakly_separated(a, b, m)) return true;
  for (const RawPoint& m : tet_face_normals(b))
    if (weakly_separated(a, b, m)) return true;
  for (const RawPoint& ea : tet_edges(a))
    for (const RawPoint& eb : tet_edges(b))
      if (weakly_separated(a, b, cross(ea, eb))) return true;
  return false;
}

namespace {

RawPoint face_normal(const Tet& t, std::size_t skip) {
  std::array<std::size_t, 3> f{};
  std::size_t k = 0;
  for (std::size_t i = 0; i < 4; ++i)
    if (i != skip) f[k++] = i;
  return cross(sub(t[f[1]], t[f[0]]), sub(t[f[2]], t[f[0]]));
}

}  // namespace

// The same axes as interiors_disjoint (tet_face_normals, tet_edges) one at a time.
bool separated_on_axis(const Tet& a, const Tet& b, int k) {
  if (k < 4) return weakly_separated(a, b, face_normal(a, static_cast<std::size_t>(k)));
  if (k < 8) return weakly_separated(a, b, face_normal(b, static_cast<std::size_t>(k - 4)));
  const auto& ea = kTetEdges[static_cast<std::size_t>(k - 8) / 6];
  const auto& eb = kTetEdges[static_cast<std::size_t>(k - 8) % 6];
  return weakly_separated(a, b, cross(sub(a[ea[1]], a[ea[0]]), sub(b[eb[1]], b[eb[0]])));
}

Tet linear_version(const ElementNet& e) {
  const int n = e.degree;
  return {e.points[simplex3_index(n, 0, 0, 0)], e.points[simplex3_index(n, n, 0, 0)],
          e.points[simplex3_index(n, 0, n, 0)], e.points[simplex3_index(n, 0, 0, n)]};
}

bool is_straight(const ElementNet& e) {
  const Tet c = linear_version(e);
  const int n = e.degree;
  bool ok = true;
  for_each_index4(n, [&](const Index4& a) {
    for (std::size_t k = 0; k < 3; ++k) {
      const mpq_class x = (a[3] * c[0][k] + a[0] * c[1][k] + a[1] * c[2][k] + a[2] * c[3][k]) / n;
      ok = ok && x == e.points[simplex3_index(n, a)][k];
    }
  });
  return ok;
}

namespace {

// Parts of the AABB tree's traversal per thread (load balance: parts differ in size).
constexpr std::size_t kOverlapPartsPerThread = 32;

// A pairwise element's linear version for the filter, and a double box that contains its
// exact corners.
struct LinearElement {
  FilterTet filter;
  DoubleBox box;
};

LinearElement linear_element(const MeshView& mesh, std::size_t e) {
  LinearElement l{filter_tet(mesh, e), {}};
  if (!l.filter.usable) {
    l.box = enclosing(box_of(linear_version(mesh.exact(e))));
    return l;
  }
  const auto box = enclosing_box(l.filter.corners);
  l.box = DoubleBox{box[0], box[1]};
  return l;
}

// One part of the traversal: its overlapping pairs (indices into the pairwise list), at most
// `limit` of them, and its counts.
struct PartOverlaps {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<OverlapStats> at;  // the part's counts when each of its pairs was found
  OverlapStats stats;
};

void add(OverlapStats& to, const OverlapStats& s) {
  to.pairs += s.pairs;
  to.filter_decided += s.filter_decided;
  to.exact_axes += s.exact_axes;
}

// The pairwise elements' linear versions, the tree of their boxes and its parts.
struct PairwiseSetup {
  const MeshView& mesh;
  std::vector<std::size_t> ids;  // the pairwise elements
  std::vector<LinearElement> linear;
  std::optional<AabbTree> tree;
  std::vector<AabbTree::Part> parts;
};

// Part p's pairs in the tree's order, until `limit` overlap or a part before it has reached the
// limit (first_full: the smallest such part, lowered here when p reaches it).
PartOverlaps part_overlaps(const PairwiseSetup& t, std::size_t p, std::size_t limit,
                           std::atomic<std::size_t>& first_full) {
  PartOverlaps r;
  std::map<std::size_t, Tet> exact;  // the corners of the few elements the filter leaves
  const auto tet = [&](std::size_t k) -> const Tet& {
    auto it = exact.find(k);
    if (it == exact.end()) it = exact.emplace(k, linear_version(t.mesh.exact(t.ids[k]))).first;
    return it->second;
  };
  t.tree->for_each_part_pair(t.parts[p], [&](std::size_t a, std::size_t b) {
    if (p > first_full.load(std::memory_order_relaxed)) return false;
    std::array<bool, kAxes> left{};
    const std::optional<bool> by_filter =
        disjoint_by_filter(t.linear[a].filter, t.linear[b].filter, left, &r.stats);
    if (!(by_filter ? *by_filter : separated_on_axes(tet(a), tet(b), left, &r.stats))) {
      r.pairs.emplace_back(a, b);
      r.at.push_back(r.stats);
    }
    if (r.pairs.size() < limit) return true;
    for (std::size_t f = first_full.load(); p < f && !first_full.compare_exchange_weak(f, p);) {
    }
    return false;
  });
  return r;
}

}  // namespace

std::vector<OverlapPair> overlapping_pairs(const MeshView& mesh, Workers& workers,
                                           OverlapStats* stats, std::size_t limit) {
  if (limit == 0)
    throw std::invalid_argument("overlapping_pairs: the witness limit must be positive");
  PairwiseSetup t{mesh, {}, {}, {}, {}};
  for (std::size_t i = 0; i < mesh.size(); ++i)
    if (mesh.pairwise(i)) t.ids.push_back(i);
  t.linear = parallel_map<LinearElement>(
      t.ids.size(), workers, [&](std::size_t k) { return linear_element(mesh, t.ids[k]); });
  std::vector<DoubleBox> boxes(t.linear.size());
  for (std::size_t k = 0; k < boxes.size(); ++k) boxes[k] = t.linear[k].box;
  t.tree.emplace(std::move(boxes));
  t.parts = t.tree->parts(kOverlapPartsPerThread * workers.size());
  // The parts after the first that reaches the limit cannot change the result (the parts up to
  // it already hold `limit` pairs), so they stop; those before it run to the end.
  std::atomic<std::size_t> first_full{t.parts.size()};
  const auto found = parallel_map<PartOverlaps>(t.parts.size(), workers, [&](std::size_t p) {
    return part_overlaps(t, p, limit, first_full);
  });
  // The parts in order are the whole traversal in order: the pairs and the counts of a serial
  // run that stops at the limit-th pair, whatever the cut into parts (the number of threads).
  std::vector<OverlapPair> out;
  OverlapStats all;
  for (std::size_t p = 0; p <= first_full.load() && p < found.size() && out.size() < limit; ++p) {
    const PartOverlaps& part = found[p];
    const std::size_t take = std::min(part.pairs.size(), limit - out.size());
    for (std::size_t k = 0; k < take; ++k)
      out.push_back(
          OverlapPair{mesh.tag(t.ids[part.pairs[k].first]), mesh.tag(t.ids[part.pairs[k].second])});
    add(all, out.size() == limit ? part.at[take - 1] : part.stats);
  }
  all.stopped = out.size() == limit;
  if (stats != nullptr) *stats = all;
  return out;
}

bool meet_only_in_shared_corners(const Tri& a, const Tri& b) {
  std::vector<RawPoint> shared;
  for (const RawPoint& p : a)
    if (std::find(b.begin(), b.end(), p) != b.end()) shared.push_back(p);
  for (const RawPoint& p : intersection_points(a, b)) {
    bool ok = false;
    if (shared.size() == 1) ok = p == shared[0];
    if (shared.size() == 2) ok = on_segment(p, shared[0], shared[1]);
    if (shared.size() == 3) ok = true;  // the same triangle twice: facet conformity reports it
    if (!ok) return false;
  }
  // Both ways: b's part in a's plane clipped to a, and a's part in b's plane clipped to b.
  for (const RawPoint& p : intersection_points(b, a)) {
    bool ok = false;
    if (shared.size() == 1) ok = p == shared[0];
    if (shared.size() == 2) ok = on_segment(p, shared[0], shared[1]);
    if (shared.size() == 3) ok = true;
    if (!ok) return false;
  }
  return true;
}

}  // namespace bzg::certify
