// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/straight/volume_mesh.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

namespace bzg {

std::vector<const BezierTet*> layer_elements(const CurvedLayer& layer);

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One point strictly inside every face element (its linear version's centroid): TetGen's hole
// points, so that the inside of every part of the layer is left out of the straight part.
std::vector<Vec3> hole_points(const CurvedLayer& layer) {
  std::vector<Vec3> out;
  for (const FaceElement& f : layer.face_elements) {
    const auto c = linear_version(f.net);
    out.push_back(rational(1, 4) * (c[0] + c[1] + c[2] + c[3]));
  }
  return out;
}

// The box of b and every control point of the layer (each element lies in the hull of its
// control points).
BoundingBox layer_box(const CurvedLayer& layer, BoundingBox b) {
  const auto grow = [&](const Vec3& p) {
    b.min = Vec3(std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z));
    b.max = Vec3(std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z));
  };
  for (const BezierTet* h : layer_elements(layer))
    for (const Vec3& p : h->points()) grow(p);
  return b;
}

}  // namespace

std::vector<const BezierTet*> layer_elements(const CurvedLayer& layer) {
  std::vector<const BezierTet*> out;
  for (const FaceElement& f : layer.face_elements) out.push_back(&f.net);
  for (const EdgeElement& e : layer.edge_elements) out.push_back(&e.net);
  return out;
}

std::vector<std::size_t> layer_parts(const CurvedLayer& layer) {
  const auto elements = layer_elements(layer);
  std::vector<std::size_t> parent(elements.size());
  for (std::size_t e = 0; e < parent.size(); ++e) parent[e] = e;
  const auto find = [&](std::size_t e) {
    while (parent[e] != e) e = parent[e] = parent[parent[e]];
    return e;
  };
  std::map<FacetKey, std::size_t, FacetKeyLess> first_use;
  constexpr int kBase = 3;  // the facet opposite p_00n: a face element's base, on its patch
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto c = linear_version(*elements[e]);
    for (int m = 0; m < 4; ++m) {
      if (e < layer.face_elements.size() && m == kBase) continue;
      const auto [it, fresh] = first_use.emplace(facet_key(outward_facet(c, m)), e);
      if (!fresh) parent[find(e)] = find(it->second);
    }
  }
  std::vector<std::size_t> part(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) part[e] = find(e);
  return part;
}

namespace {

// The layer elements of the kept parts, in layer order.
CurvedLayer kept_layer(const CurvedLayer& layer, const std::vector<std::size_t>& part, const std::set<std::size_t>& kept) {
  CurvedLayer out;
  std::size_t e = 0;
  for (const FaceElement& f : layer.face_elements)
    if (kept.count(part[e++])) out.face_elements.push_back(f);
  for (const EdgeElement& el : layer.edge_elements)
    if (kept.count(part[e++])) out.edge_elements.push_back(el);
  return out;
}

// --interior-only: the parts of the layer whose free facets bound what TetGen kept.
FacetSet inner_side(VolumeMesh& m, const FreeBoundary& free) {
  const auto part = layer_parts(m.layer.layer);
  std::map<FacetKey, int, FacetKeyLess> uses;
  for (const StraightTet& t : m.domain.tets)
    for (int f = 0; f < 4; ++f) ++uses[facet_key(outward_facet(t, f))];
  std::set<std::size_t> kept;
  for (const FreeFacet& f : free.facets) {
    const auto it = uses.find(facet_key(f.corners));
    if (it != uses.end() && it->second == 1) kept.insert(part[f.element]);
  }
  m.mesh_layer = kept_layer(m.layer.layer, part, kept);
  FacetSet expected;
  for (const FreeFacet& f : free.facets)
    if (kept.count(part[f.element])) expected.insert(facet_key(f.corners));
  if (kept.empty()) m.problems.push_back("TetGen kept nothing inside the layer: is the input closed?");
  return expected;
}

}  // namespace

VolumeMesh mesh_volume(const std::vector<BezierTriangle>& patches, const VolumeMeshOptions& options,
                       const ProgressCallback& progress) {
  VolumeMesh m;
  m.layer = curved_layer_loop(patches, options.face, options.limits, progress);
  if (m.layer.outcome != LoopOutcome::Complete) return m;
  m.mesh_layer = m.layer.layer;
  auto t0 = std::chrono::steady_clock::now();
  const FreeBoundary free = free_boundary(layer_elements(m.layer.layer));
  m.free_facets = free.facets.size();
  if (free.not_flat)
    m.problems.push_back(std::to_string(free.not_flat) +
                         " free facets of the layer are not planar with straight edges (Lemma 6)");
  // Around the input and the whole layer: the tips of face elements stand above the patches.
  m.box = enlarged_box(layer_box(m.layer.layer, control_point_box(patches)), options.bbox_margin);
  std::optional<BoundingBox> box;
  if (!options.interior_only) box = m.box;
  m.domain = tetrahedralize_domain(free, box, hole_points(m.layer.layer), options.tetgen_switches);
  for (const std::string& p : m.domain.problems) m.problems.push_back("TetGen: " + p);
  if (!m.problems.empty()) return m;
  const FacetSet expected = options.interior_only ? inner_side(m, free) : free.keys;
  for (const std::string& p : check_straight_domain(m.domain.tets, expected, box)) m.problems.push_back("TetGen: " + p);
  m.seconds_tetgen = seconds_since(t0);
  if (!m.problems.empty()) return m;
  t0 = std::chrono::steady_clock::now();
  m.straight = straight_elements(m.domain.tets, free, options.threads, options.straight_progress);
  m.seconds_straight = seconds_since(t0);
  for (const std::string& p : m.straight.problems) m.problems.push_back(p);
  return m;
}

}  // namespace bzg
