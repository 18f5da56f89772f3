// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/overlaps.h"

#include <algorithm>
#include <map>

#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/boundary_embedding.h"
#include "certify/checks/enclosed_volume.h"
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

// Pairs of indices whose boxes meet, from the AABB tree (not all pairs).
std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<Box>& boxes) {
  return AabbTree(boxes).meeting_pairs();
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

// A closed surface is a 2-manifold at its vertices too: the boundary facets around each corner
// point form one fan, joined through the edges at that point. Two fans at one point (a pinch:
// two parts of the boundary touching at a vertex) make the boundary not a closed surface.
template <class EdgeMap>
void check_vertex_fans(const std::vector<Tri>& tris, const EdgeMap& edges, BoundaryCheck& out) {
  std::vector<std::size_t> parent(3 * tris.size());  // node 3 f + c: corner c of facet f
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto corner_of = [&](std::size_t f, const RawPoint& p) {
    for (std::size_t c = 0; c < 3; ++c)
      if (tris[f][c] == p) return 3 * f + c;
    return 3 * f;  // not reached: an edge's endpoints are corners of its facets
  };
  for (const auto& [edge, users] : edges)
    for (const RawPoint* end : {&edge.front(), &edge.back()})
      for (std::size_t u : users)
        parent[root(corner_of(u, *end))] = root(corner_of(users.front(), *end));
  std::map<RawPoint, std::size_t, bool (*)(const RawPoint&, const RawPoint&)> fan(point_less);
  for (std::size_t f = 0; f < tris.size(); ++f)
    for (std::size_t c = 0; c < 3; ++c) {
      const auto [it, fresh] = fan.emplace(tris[f][c], root(3 * f + c));
      if (!fresh && root(it->second) != root(3 * f + c)) {
        out.closed = false;
        out.problem = "the boundary is pinched at the vertex (" +
                      std::to_string(tris[f][c][0].get_d()) + ", " +
                      std::to_string(tris[f][c][1].get_d()) + ", " +
                      std::to_string(tris[f][c][2].get_d()) +
                      "): two fans of boundary facets meet only there";
        return;
      }
    }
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

std::vector<OverlapPair> overlapping_pairs(const std::vector<ElementNet>& elements,
                                           const std::vector<std::size_t>& tags,
                                           const std::vector<bool>& include) {
  std::vector<std::size_t> ids;
  std::vector<Tet> tets;
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (!include[i]) continue;
    ids.push_back(i);
    tets.push_back(linear_version(elements[i]));
    boxes.push_back(box_of(tets.back()));
  }
  std::vector<OverlapPair> out;
  for (const auto& [a, b] : candidate_pairs(boxes))
    if (!interiors_disjoint(tets[a], tets[b]))
      out.push_back(OverlapPair{tags[ids[std::min(a, b)]], tags[ids[std::max(a, b)]]});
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

BoundaryCheck check_boundary(const std::vector<ElementNet>& elements,
                             const std::vector<BoundaryFacet>& boundary, unsigned threads) {
  BoundaryCheck out;
  // Closed: edges of boundary facets as sorted corner pairs with their control points.
  std::map<std::vector<RawPoint>, std::vector<std::size_t>,
           bool (*)(const std::vector<RawPoint>&, const std::vector<RawPoint>&)>
      edges([](const std::vector<RawPoint>& a, const std::vector<RawPoint>& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), point_less);
      });
  std::vector<Tri> tris;
  out.planar = true;
  for (const BoundaryFacet& f : boundary) {
    const ElementNet& e = elements[f.element_index];
    const int n = e.degree;
    const auto t = element_facet(e, f.facet);
    for (int side = 0; side < 3; ++side) {
      std::vector<RawPoint> pts;
      for (int s = 0; s <= n; ++s) {
        if (side == 0) pts.push_back(t[simplex2_index(n, s, 0)]);
        if (side == 1) pts.push_back(t[simplex2_index(n, n - s, s)]);
        if (side == 2) pts.push_back(t[simplex2_index(n, 0, n - s)]);
      }
      if (point_less(pts.back(), pts.front())) std::reverse(pts.begin(), pts.end());
      edges[pts].push_back(tris.size());
    }
    const Tri corners{t[simplex2_index(n, 0, 0)], t[simplex2_index(n, n, 0)],
                      t[simplex2_index(n, 0, n)]};
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          const mpq_class x =
              ((n - i - j) * corners[0][k] + i * corners[1][k] + j * corners[2][k]) / n;
          out.planar = out.planar && x == t[simplex2_index(n, i, j)][k];
        }
    tris.push_back(corners);
  }
  out.closed = !boundary.empty();
  std::vector<std::size_t> parent(tris.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [edge, users] : edges) {
    if (users.size() != 2 && out.closed) {
      out.closed = false;
      out.problem =
          "a boundary edge is used by " + std::to_string(users.size()) + " boundary facets";
    }
    for (std::size_t u : users) parent[root(u)] = root(users.front());
  }
  for (std::size_t i = 0; i < parent.size(); ++i) out.components += root(i) == i ? 1 : 0;
  if (out.closed) check_vertex_fans(tris, edges, out);
  if (!out.closed) return out;  // neither the embedding nor the volumes mean anything then
  std::vector<TrianglePatch> patches;
  std::vector<Box> boxes;
  std::map<std::size_t, std::vector<std::size_t>> members;  // facets by component root
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const ElementNet& e = elements[boundary[i].element_index];
    patches.push_back(TrianglePatch{e.degree, element_facet(e, boundary[i].facet)});
    boxes.push_back(box_of(patches.back().net));
    members[root(i)].push_back(i);
  }
  // Each component's volume sign: the filter first, the exact sum only where it cannot tell.
  for (const auto& [component, facets] : members) {
    std::optional<BoundedDouble> filtered = BoundedDouble(0);
    for (std::size_t i : facets) {
      const auto v = facet_volume_filtered(patches[i]);
      if (!v || !filtered) {
        filtered.reset();
        break;
      }
      *filtered += BoundedDouble(outward_sign(boundary[i].facet)) * *v;
    }
    int sign = filtered ? filtered->sign_if_certain().value_or(0) : 0;
    double approx = filtered ? filtered->value : 0;
    if (sign == 0) {
      mpq_class exact = 0;
      for (std::size_t i : facets)
        exact += outward_sign(boundary[i].facet) * facet_volume_term(patches[i]);
      sign = sgn(exact);
      approx = exact.get_d();
    }
    out.component_volumes.push_back(approx);
    out.component_signs.push_back(sign);
  }
  const auto pairs = candidate_pairs(boxes);
  out.pairs_tested = pairs.size();
  const auto verdicts =
      parallel_map<EmbeddingVerdict>(pairs.size(), threads, {}, [&](std::size_t i) {
        return check_facet_pair(patches[pairs[i].first], patches[pairs[i].second]).verdict;
      });
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (verdicts[i] == EmbeddingVerdict::Crossing) out.crossing.push_back(pairs[i]);
    if (verdicts[i] == EmbeddingVerdict::Undecided) out.undecided.push_back(pairs[i]);
  }
  out.checked = out.crossing.size() + out.undecided.size() == 0 || !out.crossing.empty();
  out.embedded = out.crossing.empty() && out.undecided.empty();
  if (!out.crossing.empty())
    out.problem = "two boundary facets intersect outside their common corners";
  else if (!out.undecided.empty())
    out.problem = std::to_string(out.undecided.size()) + " pairs of boundary facets undecided";
  return out;
}

}  // namespace bzg::certify
