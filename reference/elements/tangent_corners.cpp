// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/tangent_corners.h"

#include <array>
#include <utility>

#include "reference/elements/planar_facet.h"
#include "reference/validate/degeneracy.h"

namespace bzg {

namespace {

// cos^2 of the widest angle S can take from its edge: pi / 3.
const Scalar kReachCos2(1, 4);

struct CornerUse {
  std::size_t patch = 0;
  int corner = 0;
};

// The mesh edges of a patch's two local edges at a corner (edges c and c + 2 mod 3).
std::array<std::size_t, 2> edges_at(const PatchMesh& mesh, const CornerUse& u) {
  const auto& e = mesh.patch_edges[u.patch];
  return {e[static_cast<std::size_t>(u.corner)], e[static_cast<std::size_t>((u.corner + 2) % 3)]};
}

bool share_an_edge(const PatchMesh& mesh, const CornerUse& a, const CornerUse& b) {
  for (std::size_t x : edges_at(mesh, a))
    for (std::size_t y : edges_at(mesh, b))
      if (x == y) return true;
  return false;
}

// A boundary edge of A at the corner whose S can reach B (or that runs into B's sector, a zero
// angle validate refuses; kept here for --skip-validation). -1 if none.
int reaching_boundary_edge(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh, const CornerUse& a,
                           const CornerUse& b) {
  const BezierTriangle& ta = patches[a.patch];
  const auto tangents_a = corner_tangents(ta, a.corner);
  const auto tangents_b = corner_tangents(patches[b.patch], b.corner);
  const Vec3 n = corner_normal(ta, a.corner);
  for (int k = 0; k < 2; ++k) {
    const auto& [edge, e] = tangents_a[static_cast<std::size_t>(k)];
    const std::size_t mesh_edge = mesh.patch_edges[a.patch][static_cast<std::size_t>(edge)];
    if (mesh.edges[mesh_edge].kind() != EdgeKind::Boundary) continue;
    const Vec3& inside = tangents_a[static_cast<std::size_t>(1 - k)].second;
    const Vec3 &g0 = tangents_b[0].second, &g1 = tangents_b[1].second;
    if (in_auxiliary_reach(g0, e, inside, n) || in_auxiliary_reach(g1, e, inside, n) || in_sector(e, g0, g1))
      return edge;
  }
  return -1;
}

}  // namespace

bool in_auxiliary_reach(const Vec3& d, const Vec3& e, const Vec3& inside, const Vec3& n) {
  const int side_d = sgn(dot(cross(e, d), n));
  const int side_inside = sgn(dot(cross(e, inside), n));
  if (side_d == 0 || side_inside == 0 || side_d == side_inside) return false;
  const Scalar de = dot(d, e);
  return de > 0 && de * de >= kReachCos2 * dot(d, d) * dot(e, e);
}

std::vector<TangentCornerContact> tangent_corner_contacts(const std::vector<BezierTriangle>& patches,
                                                          const PatchMesh& mesh) {
  std::vector<std::vector<CornerUse>> at_vertex(mesh.vertices.size());
  for (std::size_t p = 0; p < mesh.patch_vertices.size(); ++p)
    for (int c = 0; c < 3; ++c) at_vertex[mesh.patch_vertices[p][static_cast<std::size_t>(c)]].push_back({p, c});
  std::vector<TangentCornerContact> found;
  for (std::size_t v = 0; v < at_vertex.size(); ++v) {
    const auto& uses = at_vertex[v];
    for (std::size_t i = 0; i < uses.size(); ++i)
      for (std::size_t j = i + 1; j < uses.size(); ++j) {
        const CornerUse &p = uses[i], &q = uses[j];
        if (p.patch == q.patch || share_an_edge(mesh, p, q)) continue;
        const Vec3 np = corner_normal(patches[p.patch], p.corner), nq = corner_normal(patches[q.patch], q.corner);
        if (np == Vec3{} || nq == Vec3{}) continue;  // irregular there (validate's to report), no tangent plane
        if (!(cross(np, nq) == Vec3{})) continue;  // transversal: Algorithm 4's plane constraints see the other patch
        if (is_planar(patches[p.patch]) && is_planar(patches[q.patch])) continue;
        for (const auto& [a, b] : {std::pair{p, q}, std::pair{q, p}}) {
          const int edge = reaching_boundary_edge(patches, mesh, a, b);
          if (edge >= 0) {
            found.push_back({a.patch, edge, b.patch, mesh.vertices[v]});
            break;
          }
        }
      }
  }
  return found;
}

}  // namespace bzg
