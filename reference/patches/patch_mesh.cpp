// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/patches/patch_mesh.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

namespace bzg {

namespace {

class MeshBuilder {
 public:
  MeshBuilder(std::size_t patch_count, LensPolicy policy) : policy_(policy) {
    mesh_.patch_vertices.resize(patch_count);
    mesh_.patch_edges.resize(patch_count);
  }

  void add_edge(std::size_t patch, int e, std::vector<Vec3> points) {
    std::size_t a = vertex_id(points.front()), b = vertex_id(points.back());
    mesh_.patch_vertices[patch][static_cast<std::size_t>(e)] = a;
    std::vector<Vec3> backwards(points.rbegin(), points.rend());
    const bool reversed =
        b < a || (a == b && std::lexicographical_compare(backwards.begin(), backwards.end(),
                                                         points.begin(), points.end(), Vec3LexLess{}));
    if (reversed) {
      std::swap(a, b);
      points.swap(backwards);
    }
    std::vector<std::size_t>& candidates = by_corners_[{a, b}];
    for (std::size_t id : candidates) {
      if (mesh_.edges[id].control_points == points) {
        mesh_.edges[id].uses.push_back(EdgeUse{patch, e, reversed});
        mesh_.patch_edges[patch][static_cast<std::size_t>(e)] = id;
        return;
      }
    }
    if (!candidates.empty() && policy_ == LensPolicy::Reject)
      mismatch(mesh_.edges[candidates.front()].uses.front().patch, patch, a, b);
    candidates.push_back(mesh_.edges.size());
    mesh_.patch_edges[patch][static_cast<std::size_t>(e)] = mesh_.edges.size();
    mesh_.edges.push_back(MeshEdge{{a, b}, std::move(points), {EdgeUse{patch, e, reversed}}});
  }

  PatchMesh take() { return std::move(mesh_); }

 private:
  std::size_t vertex_id(const Vec3& p) {
    auto [it, inserted] = vertex_ids_.try_emplace(p, mesh_.vertices.size());
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }

  [[noreturn]] void mismatch(std::size_t first, std::size_t second, std::size_t a, std::size_t b) {
    std::ostringstream os;
    os << "patches " << first << " and " << second << " share the corners " << mesh_.vertices[a]
       << " and " << mesh_.vertices[b] << " of an edge but not its inner control points";
    throw AdjacencyError(first, second, os.str());
  }

  LensPolicy policy_;
  PatchMesh mesh_;
  std::map<Vec3, std::size_t, Vec3LexLess> vertex_ids_;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> by_corners_;
};

}  // namespace

EdgeKind MeshEdge::kind() const {
  if (uses.size() == 1) return EdgeKind::Boundary;
  return uses.size() == 2 ? EdgeKind::Manifold : EdgeKind::NonManifold;
}

PatchMesh build_patch_mesh(const std::vector<BezierTriangle>& patches, LensPolicy policy) {
  MeshBuilder builder(patches.size(), policy);
  for (std::size_t p = 0; p < patches.size(); ++p)
    for (int e = 0; e < 3; ++e) builder.add_edge(p, e, edge_control_points(patches[p], e));
  return builder.take();
}

EdgeCounts count_edges(const PatchMesh& mesh) {
  EdgeCounts c;
  for (const MeshEdge& e : mesh.edges) {
    switch (e.kind()) {
      case EdgeKind::Boundary: ++c.boundary; break;
      case EdgeKind::Manifold: ++c.manifold; break;
      case EdgeKind::NonManifold: ++c.non_manifold; break;
    }
  }
  return c;
}

long long euler_characteristic(const PatchMesh& mesh) {
  return static_cast<long long>(mesh.vertices.size()) - static_cast<long long>(mesh.edges.size()) +
         static_cast<long long>(mesh.patch_vertices.size());
}

std::vector<std::array<std::size_t, 2>> lens_edges(const PatchMesh& mesh) {
  std::map<std::array<std::size_t, 2>, std::vector<std::size_t>> by_corners;
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) by_corners[mesh.edges[e].vertices].push_back(e);
  std::vector<std::array<std::size_t, 2>> out;
  for (const auto& [corners, ids] : by_corners)
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size(); ++b) out.push_back({ids[a], ids[b]});
  return out;
}

bool is_closed(const PatchMesh& mesh) { return count_edges(mesh).boundary == 0; }

}  // namespace bzg
