// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/straight/volume_mesh.h"

#include <algorithm>
#include <chrono>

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
    out.push_back(Scalar(1, 4) * (c[0] + c[1] + c[2] + c[3]));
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

VolumeMesh mesh_volume(const std::vector<BezierTriangle>& patches, const VolumeMeshOptions& options,
                       const ProgressCallback& progress) {
  VolumeMesh m;
  m.layer = curved_layer_loop(patches, options.face, options.limits, progress);
  if (m.layer.outcome != LoopOutcome::Complete) return m;
  auto t0 = std::chrono::steady_clock::now();
  const FreeBoundary free = free_boundary(layer_elements(m.layer.layer));
  m.free_facets = free.facets.size();
  if (free.not_flat)
    m.problems.push_back(std::to_string(free.not_flat) +
                         " free facets of the layer are not planar with straight edges (Lemma 6)");
  // Around the input and the whole layer: the tips of face elements stand above the patches.
  m.box = enlarged_box(layer_box(m.layer.layer, control_point_box(patches)), options.bbox_margin);
  m.domain = tetrahedralize_domain(free, m.box, hole_points(m.layer.layer), options.tetgen_switches);
  m.seconds_tetgen = seconds_since(t0);
  for (const std::string& p : m.domain.problems) m.problems.push_back("TetGen: " + p);
  if (!m.problems.empty()) return m;
  t0 = std::chrono::steady_clock::now();
  m.straight = straight_elements(m.domain.tets, free);
  m.seconds_straight = seconds_since(t0);
  for (const std::string& p : m.straight.problems) m.problems.push_back(p);
  return m;
}

}  // namespace bzg
