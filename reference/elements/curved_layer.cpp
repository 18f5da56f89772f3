// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/curved_layer.h"

#include <algorithm>
#include <map>
#include <optional>

#include "reference/elements/edge_sectors.h"
#include "reference/guard/guardability.h"
#include "reference/patches/input_patches.h"

namespace bzg {

namespace {

// Face elements by (patch, side).
using FaceIndex = std::map<std::pair<std::size_t, Side>, std::size_t>;

// Algorithm 3 on every sector of an inner edge; the elements, or why not.
SectorCover cover_inner_edge(const std::vector<BezierTriangle>& patches, const MeshEdge& e,
                             const std::vector<FaceElement>& faces, const FaceIndex& index,
                             const FaceElementOptions& options) {
  std::vector<EdgeSurface> surfaces;
  for (const EdgeUse& u : e.uses) surfaces.push_back(EdgeSurface{patches[u.patch], u.local_edge, u.reversed});
  std::string why;
  const auto fan = edge_fan(e.control_points, surfaces, &why);
  if (!fan) return {{}, why};
  const auto wall = [&](std::size_t surface, Side side) {
    const EdgeUse& u = e.uses[surface];
    return SectorWall{&faces[index.at({u.patch, side})], element_edge(side, u.local_edge)};
  };
  return cover_fan(*fan, wall, options);
}

}  // namespace

Scalar input_length_unit(const std::vector<BezierTriangle>& patches) {
  if (patches.empty()) return 1;
  const BoundingBox box = control_point_box(patches);
  const Scalar l = norm_1(box.max - box.min);
  return l > 0 ? l : Scalar(1);
}

EndpointConstraints endpoint_constraints(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                                         std::size_t patch, int edge, std::size_t v) {
  EndpointConstraints c;
  const Vec3& at = mesh.vertices[v];
  for (std::size_t q = 0; q < patches.size(); ++q) {
    const auto& corners = mesh.patch_vertices[q];
    for (int k = 0; k < 3; ++k) {
      if (corners[static_cast<std::size_t>(k)] != v) continue;
      const Vec3 to_next = mesh.vertices[corners[static_cast<std::size_t>((k + 1) % 3)]] - at;
      const Vec3 to_prev = mesh.vertices[corners[static_cast<std::size_t>((k + 2) % 3)]] - at;
      if (q != patch) c.wedges.push_back({to_next, to_prev});
      // The two edges of q at corner k: edge k (to corner k + 1) and edge k + 2 (from k - 1).
      for (int qe : {k, (k + 2) % 3}) {
        if (q == patch && qe == edge) continue;
        const std::size_t other = corners[static_cast<std::size_t>(qe == k ? (k + 1) % 3 : (k + 2) % 3)];
        c.chords.push_back(mesh.vertices[other] - at);
      }
    }
  }
  return c;
}

CurvedLayer build_curved_layer(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                               const FaceElementOptions& options, const std::vector<std::size_t>& edges) {
  CurvedLayer layer;
  FaceIndex index;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    auto pos = patch_face_element(p, unit_param_triangle(), patches[p], Side::Positive, options);
    auto neg = patch_face_element(p, unit_param_triangle(), patches[p], Side::Negative, options);
    if (!pos || !neg) {
      layer.not_strongly_guardable.push_back(p);
      continue;
    }
    index[{p, Side::Positive}] = layer.face_elements.size();
    layer.face_elements.push_back(std::move(*pos));
    index[{p, Side::Negative}] = layer.face_elements.size();
    layer.face_elements.push_back(std::move(*neg));
  }
  std::vector<std::size_t> todo = edges;
  if (todo.empty())
    for (std::size_t ei = 0; ei < mesh.edges.size(); ++ei) todo.push_back(ei);
  for (std::size_t ei : todo) {
    const MeshEdge& e = mesh.edges[ei];
    std::optional<std::size_t> missing;
    for (const EdgeUse& u : e.uses)
      if (!index.count({u.patch, Side::Positive})) missing = u.patch;
    if (missing) {
      layer.uncovered.push_back({ei, "patch " + std::to_string(*missing) + " is not strongly guardable"});
      continue;
    }
    SectorCover c;
    if (e.kind() == EdgeKind::Boundary) {
      const EdgeUse& u = e.uses.front();
      const auto& corners = mesh.patch_vertices[u.patch];
      const std::size_t a = corners[static_cast<std::size_t>(u.local_edge)];
      const std::size_t b = corners[static_cast<std::size_t>((u.local_edge + 1) % 3)];
      const std::array<EndpointConstraints, 2> ends{
          endpoint_constraints(patches, mesh, u.patch, u.local_edge, a),
          endpoint_constraints(patches, mesh, u.patch, u.local_edge, b)};
      c = boundary_edge_elements(patches[u.patch], u.local_edge, layer.face_elements[index.at({u.patch, Side::Positive})],
                                 layer.face_elements[index.at({u.patch, Side::Negative})], ends, options);
    } else {
      c = cover_inner_edge(patches, e, layer.face_elements, index, options);
    }
    if (c.covered()) {
      // Sec. 4.6 within the whole fan R_e: Algorithm 3 checked each sector against its own
      // walls; elements of different sectors and the other face elements must not overlap
      // either.
      std::vector<const BezierTet*> fan;
      for (const EdgeUse& u : e.uses)
        for (Side side : {Side::Positive, Side::Negative})
          fan.push_back(&layer.face_elements[index.at({u.patch, side})].net);
      for (const EdgeElement& el : c.elements) fan.push_back(&el.net);
      if (first_overlap(fan)) c = {{}, "elements of different sectors of the fan overlap (Sec. 4.6)"};
    }
    if (!c.covered()) {
      layer.uncovered.push_back({ei, c.uncoverable});
      continue;
    }
    for (EdgeElement& el : c.elements) {
      el.edge = ei;
      layer.edge_elements.push_back(std::move(el));
    }
  }
  return layer;
}

}  // namespace bzg
