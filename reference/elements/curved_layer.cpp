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

// Algorithm 3 on every sector of an inner edge; the elements, or why not.
SectorCover cover_inner_edge(const std::vector<BezierTriangle>& nets, const MeshEdge& e, const FaceLookup& faces,
                             const FaceElementOptions& options) {
  std::vector<EdgeSurface> surfaces;
  for (const EdgeUse& u : e.uses) surfaces.push_back(EdgeSurface{nets[u.patch], u.local_edge, u.reversed});
  std::string why;
  const auto fan = edge_fan(e.control_points, surfaces, &why);
  if (!fan) return {{}, why};
  const auto wall = [&](std::size_t surface, Side side) {
    const EdgeUse& u = e.uses[surface];
    return SectorWall{&faces(u.patch, side), element_edge(side, u.local_edge)};
  };
  return cover_fan(*fan, wall, options);
}

// tan^2 of the smallest angle that other input patches make S take at the input vertices
// where e's input edge ends, if any.
std::optional<Scalar> input_end_bound(const std::vector<BezierTriangle>& nets, const PatchMesh& mesh,
                                      const Refinement& refinement, std::size_t edge) {
  std::optional<Scalar> bound;
  for (const EdgeEnd& x : refinement.input_ends[edge]) {
    const EdgeUse& u = mesh.edges[x.edge].uses.front();
    const bool at_first = mesh.patch_vertices[u.patch][static_cast<std::size_t>(u.local_edge)] == x.vertex;
    const auto t2 = auxiliary_tan2(
        nets[u.patch], u.local_edge, at_first,
        endpoint_constraints(nets, mesh, u.patch, u.local_edge, x.vertex, &refinement.parent, true));
    if (t2 && (!bound || *t2 < *bound)) bound = t2;
  }
  return bound;
}

// Algorithm 4 on a boundary edge, with the endpoint constraints of the triangles around it.
SectorCover cover_boundary_edge(const std::vector<BezierTriangle>& nets, const PatchMesh& mesh, std::size_t edge,
                                const FaceLookup& faces, const FaceElementOptions& options,
                                const Refinement* refinement) {
  const EdgeUse& u = mesh.edges[edge].uses.front();
  const auto& corners = mesh.patch_vertices[u.patch];
  const std::size_t a = corners[static_cast<std::size_t>(u.local_edge)];
  const std::size_t b = corners[static_cast<std::size_t>((u.local_edge + 1) % 3)];
  const std::vector<std::size_t>* parent = refinement ? &refinement->parent : nullptr;
  std::array<EndpointConstraints, 2> ends{endpoint_constraints(nets, mesh, u.patch, u.local_edge, a, parent),
                                          endpoint_constraints(nets, mesh, u.patch, u.local_edge, b, parent)};
  if (refinement) {
    const auto bound = input_end_bound(nets, mesh, *refinement, edge);
    for (EndpointConstraints& c : ends) c.max_tan2 = bound;
  }
  return boundary_edge_elements(nets[u.patch], u.local_edge, faces(u.patch, Side::Positive),
                                faces(u.patch, Side::Negative), ends, options);
}

}  // namespace

std::optional<FacePair> face_pair(std::size_t patch, const ParamTriangle& domain, const BezierTriangle& net,
                                  const FaceElementOptions& options) {
  auto pos = patch_face_element(patch, domain, net, Side::Positive, options);
  if (!pos) return std::nullopt;
  auto neg = patch_face_element(patch, domain, net, Side::Negative, options);
  if (!neg) return std::nullopt;
  return FacePair{std::move(*pos), std::move(*neg)};
}

SectorCover cover_edge(const std::vector<BezierTriangle>& nets, const PatchMesh& mesh, std::size_t edge,
                       const FaceLookup& faces, const FaceElementOptions& options,
                       const Refinement* refinement) {
  const MeshEdge& e = mesh.edges[edge];
  SectorCover c = e.kind() == EdgeKind::Boundary ? cover_boundary_edge(nets, mesh, edge, faces, options, refinement)
                                                 : cover_inner_edge(nets, e, faces, options);
  if (!c.covered()) return c;
  // Sec. 4.6 within the whole fan R_e: Algorithm 3 checked each sector against its own walls;
  // elements of different sectors and the other face elements must not overlap either.
  std::vector<const BezierTet*> fan;
  for (const EdgeUse& u : e.uses)
    for (Side side : {Side::Positive, Side::Negative}) fan.push_back(&faces(u.patch, side).net);
  for (const EdgeElement& el : c.elements) fan.push_back(&el.net);
  if (first_overlap(fan)) return {{}, "elements of different sectors of the fan overlap (Sec. 4.6)"};
  for (EdgeElement& el : c.elements) el.edge = edge;
  return c;
}

Scalar input_length_unit(const std::vector<BezierTriangle>& patches) {
  if (patches.empty()) return 1;
  const BoundingBox box = control_point_box(patches);
  const Scalar l = norm_1(box.max - box.min);
  return l > 0 ? l : Scalar(1);
}

EndpointConstraints endpoint_constraints(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                                         std::size_t patch, int edge, std::size_t v,
                                         const std::vector<std::size_t>* parent, bool other_inputs_only) {
  EndpointConstraints c;
  const Vec3& at = mesh.vertices[v];
  const auto other_input = [&](std::size_t q) { return !parent || (*parent)[q] != (*parent)[patch]; };
  for (std::size_t q = 0; q < patches.size(); ++q) {
    if (other_inputs_only && !other_input(q)) continue;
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
        // Another boundary edge at p gets an auxiliary triangle of its own, in its patch's base
        // plane, within the pi / 3 cap of its chord: S must keep off that whole wedge too, or
        // two auxiliary triangles of patches that share only p can cross at every level (the
        // premise of Sec. 5.3's "do not overlap with those of adjacent boundary edges").
        if (q != patch && other_input(q) &&
            mesh.edges[mesh.patch_edges[q][static_cast<std::size_t>(qe)]].kind() == EdgeKind::Boundary) {
          c.caps.push_back({mesh.vertices[other] - at, auxiliary_cap(patches[q], qe, qe == k)});
        }
      }
    }
  }
  return c;
}

CurvedLayer build_curved_layer(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                               const FaceElementOptions& options, const std::vector<std::size_t>& edges) {
  CurvedLayer layer;
  std::vector<std::optional<std::size_t>> first_face(patches.size());  // Positive; Negative follows
  for (std::size_t p = 0; p < patches.size(); ++p) {
    auto pair = face_pair(p, unit_param_triangle(), patches[p], options);
    if (!pair) {
      layer.not_strongly_guardable.push_back(p);
      continue;
    }
    first_face[p] = layer.face_elements.size();
    layer.face_elements.push_back(std::move(pair->positive));
    layer.face_elements.push_back(std::move(pair->negative));
  }
  const FaceLookup faces = [&](std::size_t p, Side s) -> const FaceElement& {
    return layer.face_elements[*first_face[p] + (s == Side::Positive ? 0 : 1)];
  };
  std::vector<std::size_t> todo = edges;
  if (todo.empty())
    for (std::size_t ei = 0; ei < mesh.edges.size(); ++ei) todo.push_back(ei);
  for (std::size_t ei : todo) {
    std::optional<std::size_t> missing;
    for (const EdgeUse& u : mesh.edges[ei].uses)
      if (!first_face[u.patch]) missing = u.patch;
    if (missing) {
      layer.uncovered.push_back({ei, "patch " + std::to_string(*missing) + " is not strongly guardable"});
      continue;
    }
    SectorCover c = cover_edge(patches, mesh, ei, faces, options);
    if (!c.covered()) {
      layer.uncovered.push_back({ei, c.uncoverable});
      continue;
    }
    for (EdgeElement& el : c.elements) layer.edge_elements.push_back(std::move(el));
  }
  return layer;
}

}  // namespace bzg
