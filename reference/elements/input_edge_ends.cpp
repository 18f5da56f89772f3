// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/input_edge_ends.h"

#include <map>
#include <optional>
#include <utility>

namespace bzg {

namespace {

// The corners of the unit parameter triangle, (0, 0), (1, 0), (0, 1) (param_domain.h).
ParamPoint unit_corner(int c) {
  return unit_param_triangle()[static_cast<std::size_t>(c)];
}

// The local edge j of the unit triangle that holds both a and b, if any.
std::optional<int> unit_edge_of(const ParamPoint& a, const ParamPoint& b) {
  for (int j = 0; j < 3; ++j)
    if (on_unit_edge(a, j) && on_unit_edge(b, j)) return j;
  return std::nullopt;
}

}  // namespace

std::vector<std::vector<EdgeEnd>> input_edge_ends(const RefinablePatchMesh& rmesh) {
  const PatchMesh& mesh = rmesh.mesh();
  const std::vector<SubPatch>& tris = rmesh.triangles();
  std::vector<std::optional<std::pair<std::size_t, int>>> input_edge(mesh.edges.size());
  std::map<std::pair<std::size_t, int>, std::vector<EdgeEnd>> ends;
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
    if (mesh.edges[e].kind() != EdgeKind::Boundary) continue;
    const EdgeUse& u = mesh.edges[e].uses.front();
    const SubPatch& s = tris[u.patch];
    const auto k = static_cast<std::size_t>(u.local_edge);
    const std::array<std::size_t, 2> corner{k, (k + 1) % 3};
    const auto j = unit_edge_of(s.domain[corner[0]], s.domain[corner[1]]);
    if (!j) continue;  // not on the input patch's boundary: no input edge to follow
    const std::pair<std::size_t, int> key{s.parent, *j};
    input_edge[e] = key;
    for (std::size_t c : corner)
      for (int end : {*j, (*j + 1) % 3})
        if (s.domain[c] == unit_corner(end))
          ends[key].push_back({e, mesh.patch_vertices[u.patch][c]});
  }
  std::vector<std::vector<EdgeEnd>> out(mesh.edges.size());
  for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    if (input_edge[e]) out[e] = ends[*input_edge[e]];
  return out;
}

Refinement refinement_of(const RefinablePatchMesh& rmesh) {
  Refinement r;
  for (const SubPatch& s : rmesh.triangles()) r.parent.push_back(s.parent);
  r.input_ends = input_edge_ends(rmesh);
  return r;
}

}  // namespace bzg
