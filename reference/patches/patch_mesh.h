// SPDX-License-Identifier: AGPL-3.0-or-later
// The patch mesh: which input patches share corners and edges (Sec. 3.2: patches "may
// coincide along their edges, forming (possibly non-manifold) meshes"). Sharing is exact:
// corners are shared when their control points are equal, edges when all n + 1 control
// points are equal in either direction. Algorithm 1 queues these edges.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "reference/core/bezier_triangle.h"

namespace bzg {

// One patch (1 use), two (2 uses, manifold), or more (non-manifold, Fig. 21).
enum class EdgeKind { Boundary, Manifold, NonManifold };

struct EdgeUse {
  std::size_t patch = 0;
  int local_edge = 0;     // 0, 1, 2: from corner e to corner (e + 1) mod 3 (triangle_net.h)
  bool reversed = false;  // the patch runs the edge from vertices[1] to vertices[0]
};

struct MeshEdge {
  std::array<std::size_t, 2> vertices{};  // canonical direction: vertices[0] <= vertices[1]
  std::vector<Vec3> control_points;       // from vertices[0] to vertices[1]
  std::vector<EdgeUse> uses;
  EdgeKind kind() const;
};

struct PatchMesh {
  std::vector<Vec3> vertices;                            // distinct corner points
  std::vector<std::array<std::size_t, 3>> patch_vertices;  // #patches by 3: corners c0 c1 c2
  std::vector<std::array<std::size_t, 3>> patch_edges;     // #patches by 3: local edge -> edge
  std::vector<MeshEdge> edges;
};

// Two patches whose edges have the same corners but different inner control points: the
// input is not a conforming patch mesh.
class AdjacencyError : public std::runtime_error {
 public:
  AdjacencyError(std::size_t first, std::size_t second, const std::string& message)
      : std::runtime_error(message), first_(first), second_(second) {}
  std::size_t first_patch() const { return first_; }
  std::size_t second_patch() const { return second_; }

 private:
  std::size_t first_, second_;
};

// What two edges with the same corners but different inner control points mean. Exact
// arithmetic makes this unambiguous: one curve has one control net of a given degree, so the
// curves really differ. Usually that is a conformity defect (a crack), hence Reject. But two
// different curves between the same corners are legal input too (Sec. 3.2 does not forbid
// them): the Newell teapot's handle ends are such "lenses", two cubic arcs between the same
// two points. AllowLenses keeps them as distinct edges.
enum class LensPolicy { Reject, AllowLenses };

// Precondition: all patches have the same degree. Throws AdjacencyError under Reject.
PatchMesh build_patch_mesh(const std::vector<BezierTriangle>& patches,
                           LensPolicy policy = LensPolicy::Reject);

// Pairs of distinct edges that share both corners (lenses), as (edge, edge) indices.
std::vector<std::array<std::size_t, 2>> lens_edges(const PatchMesh& mesh);

struct EdgeCounts {
  std::size_t boundary = 0, manifold = 0, non_manifold = 0;
};
EdgeCounts count_edges(const PatchMesh& mesh);
// V - E + F of the patch mesh as a cell complex.
long long euler_characteristic(const PatchMesh& mesh);
// No boundary edges (non-manifold edges are allowed in a closed surface).
bool is_closed(const PatchMesh& mesh);

}  // namespace bzg
