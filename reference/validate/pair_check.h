// SPDX-License-Identifier: AGPL-3.0-or-later
// "No Intersection" for one pair of patches (Sec. 3.2): recursive 1:4 subdivision of both in
// lockstep (so pieces along a shared edge keep sharing sub-edges exactly), with the exact
// certificates of separation.h. Pieces may meet only in the patches' shared boundary.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "reference/core/subdivision.h"
#include "reference/validate/normal_net.h"

namespace bzg {

// What two patches share in the patch mesh: local edges (P's, Q's) and corners (P's, Q's).
struct SharedBoundary {
  std::vector<std::pair<int, int>> edges;
  std::vector<std::pair<int, int>> corners;
  bool empty() const { return edges.empty() && corners.empty(); }
};

struct PairCheck {
  Validity verdict = Validity::Valid;
  // Inconclusive: the first pair of sub-patch parameter triangles (in P's and in Q's domain)
  // whose hulls could not be separated at the depth limit.
  std::optional<std::pair<ParamTriangle, ParamTriangle>> unseparated;
  // Invalid: an exact common point of two flat pieces that share no corner (with
  // unseparated set to the two pieces); or (bracketed) a point near which two curved pieces
  // provably cross (crossing_witness.h, edge_crossing.h); or an exact contact point found at
  // rational parameters (common_point.h). The last two come with the parameter points in P's and
  // Q's domains.
  std::optional<Vec3> intersection;
  bool bracketed = false;
  std::optional<std::pair<ParamPoint, ParamPoint>> crossing_params;
  // Set when the proven crossing is of two boundary edges lying in one plane
  // (edge_crossing.h): P's local edge and Q's.
  std::optional<std::pair<int, int>> crossing_edges;
  std::size_t pieces = 0;  // pairs of pieces examined
};

struct PairCheckOptions {
  int max_depth = 6;
  std::size_t max_pieces = 20000;
};

PairCheck check_pair(const BezierTriangle& p, const BezierTriangle& q, const SharedBoundary& shared,
                     const PairCheckOptions& options);

}  // namespace bzg
