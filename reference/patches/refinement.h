// SPDX-License-Identifier: AGPL-3.0-or-later
// The refinable patch mesh of Algorithm 1: red-green refinement (Sec. 4.5, Fig. 11, after
// Bank and Weiser 1985) of a conforming mesh of Bezier triangles, exact throughout.
//
// State. Every input patch is the root of a forest of red triangles, split only 1:4
// (split_1to4, Fig. 11 left); the red leaves are the refinement. Green triangles are not
// state: a red leaf with exactly one hanging midpoint is *shown* as the two halves of its 1:2
// split at that midpoint (split_1to2, the dashed hanging edge of Fig. 11). Asking to subdivide
// a green half splits its red parent 1:4 (the hanging edge goes, Fig. 11 right). After every
// call the closure holds: no red leaf has hanging midpoints on two or three edges, and no leaf
// edge carries more than one hanging vertex (neighbours are 1-irregular); a leaf that breaks
// either rule is split 1:4, and so on until none does.
//
// Identity of edges (why topological, not 3-D points). A hanging vertex is found by asking
// whether the neighbour across a leaf edge was split, i.e. whether some split red triangle has
// exactly that edge. Edges are named topologically, exactly:
//   - an edge on the boundary of its input patch's domain lies on an input mesh edge E
//     (build_patch_mesh with AllowLenses): its name is (E, t0 < t1), t the dyadic parameter
//     along E in E's canonical direction. Every patch that uses E runs the same curve (equal
//     control points, possibly reversed), so t names the same points on all k >= 1 sides,
//     manifold or not, and a lens (two curves between the same corners) gives two names;
//   - an edge inside a patch p is named (p, its two domain corners, sorted).
// Exact 3-D points would name the same vertices for valid input, but cost a curve evaluation
// per point and rest on the input being free of self-contact; the topological name needs
// neither. mesh() itself is build_patch_mesh of the current nets (exact 3-D points), and the
// tests check that the two agree (every edge has the uses its input edge or patch implies).
//
// Cost. A split is O(log n) map operations plus its four blossomed nets; subdivide() then
// rebuilds triangles() and mesh() once, O(n log n) for n triangles (no all-pairs step).
//
// Angles. Every red triangle's domain is c0 + 2^-L (+-I) applied to the unit triangle, so it is
// similar to it (45, 45, 90 degrees); a green half has angles in {90, 45, atan 2, atan 1/2,
// atan 1/3, 180 - atan 2}: all angles stay at least atan(1/3) (proofs_notes/refinement.md,
// used by Lemma 8). Orientation of every sub-patch is its input patch's.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <vector>

#include "reference/core/param_domain.h"
#include "reference/core/subdivision.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

// Green: one half of a 1:2 split closing a hanging vertex.
enum class TriangleColour { Red, Green };

// How often each branch of subdivide() ran, summed over all calls.
struct RefinementCounts {
  std::size_t asked_red = 0;     // a red leaf asked for was split 1:4
  std::size_t green_parent = 0;  // a green half asked for made its red parent split 1:4
  std::size_t closure_red = 0;   // a leaf split 1:4 by the closure (2+ hanging, not 1-irregular)
  std::size_t green_pairs = 0;   // a red leaf newly shown as two green halves
};

// Exact identity of a triangle for reuse across rounds: (parent, domain corners in order).
struct TriangleKey {
  std::size_t parent = 0;
  ParamTriangle domain;
};
bool operator<(const TriangleKey& a, const TriangleKey& b);
bool operator==(const TriangleKey& a, const TriangleKey& b);
TriangleKey key_of(const SubPatch& s);

class RefinablePatchMesh {
 public:
  // Precondition: build_patch_mesh(patches, LensPolicy::AllowLenses) succeeds (all patches of
  // one degree). Every input patch starts as one red leaf.
  explicit RefinablePatchMesh(std::vector<BezierTriangle> patches);

  // The current triangles: red leaves and green halves, each an exact sub-patch of its input
  // patch (parent) over its parameter triangle (domain). Order: by red leaf creation, a green
  // leaf's two halves in split_1to2 order.
  const std::vector<SubPatch>& triangles() const { return triangles_; }
  TriangleColour colour(std::size_t t) const { return colour_.at(t); }
  // The subdivision level of triangle t: its red leaf is 4^-level of its input patch.
  int level(std::size_t t) const;
  // Adjacency of triangles(): build_patch_mesh of their nets with AllowLenses.
  const PatchMesh& mesh() const { return mesh_; }
  // The input patch mesh (AllowLenses), whose edges name boundary edges (see above).
  const PatchMesh& input_mesh() const { return input_mesh_; }

  // Algorithm 1's "subdivide T_i" for each listed triangle (indices into triangles(); repeats
  // allowed): a red leaf splits 1:4, a green half makes its red parent split 1:4; then the
  // closure. triangles() and mesh() are rebuilt (indices change); triangles that did not change
  // keep identical SubPatch values. Throws std::out_of_range for an index >= triangles().size().
  void subdivide(const std::vector<std::size_t>& ts);

  std::size_t input_patch_count() const { return input_mesh_.patch_vertices.size(); }
  // 1:4 splits so far (asked for, for a green parent, and by the closure).
  std::size_t red_splits() const {
    return counts_.asked_red + counts_.green_parent + counts_.closure_red;
  }
  const RefinementCounts& counts() const { return counts_; }

 private:
  // An edge's topological name (see the header comment): kind 0 inside patch `id`, with
  // endpoints a < b lexicographically; kind 1 on input mesh edge `id`, a = (t0, 0), b = (t1, 0).
  struct EdgeKey {
    int kind = 0;
    std::size_t id = 0;
    ParamPoint a, b;
  };
  struct EdgeKeyLess {
    bool operator()(const EdgeKey& x, const EdgeKey& y) const;
  };
  struct Node {
    SubPatch sub;
    int level = 0;
    bool split = false;
    int green_edge = -1;          // local edge whose midpoint hangs, while shown green
    std::vector<SubPatch> green;  // its two halves then (split_1to2), else empty
  };

  EdgeKey edge_key(std::size_t patch, const ParamPoint& a, const ParamPoint& b) const;
  EdgeKey node_edge(std::size_t node, int e) const;
  bool is_split(const EdgeKey& k) const { return split_edges_.count(k) > 0; }
  int hanging_edges(std::size_t node, int* which) const;
  bool breaks_closure(std::size_t node) const;
  void split(std::size_t node, std::vector<std::size_t>& work);
  void close(std::vector<std::size_t> work);
  void rebuild();

  std::vector<BezierTriangle> inputs_;
  PatchMesh input_mesh_;
  std::vector<Node> nodes_;
  std::map<EdgeKey, std::vector<std::size_t>, EdgeKeyLess> leaf_edges_;  // edge -> red leaves
  std::set<EdgeKey, EdgeKeyLess> split_edges_;  // edges of split red triangles
  std::vector<SubPatch> triangles_;
  std::vector<TriangleColour> colour_;
  std::vector<std::size_t> node_of_;  // triangle -> red leaf
  PatchMesh mesh_;
  RefinementCounts counts_;
};

}  // namespace bzg
