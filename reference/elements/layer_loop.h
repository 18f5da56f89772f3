// SPDX-License-Identifier: AGPL-3.0-or-later
// Algorithm 1's loop up to "tetrahedralize the remaining space" (Sec. 3.3): subdivide the
// input (red-green refinement, Sec. 4.5) until every triangle is strongly guardable (Sec.
// 4.1), every edge is coverable (Sec. 4.3), and the face and edge elements are pairwise
// disjoint in the strict sense of Sec. 4.6. Theorem 1 says this terminates for valid input
// (Sec. 3.2); the limits stop it otherwise, and say how far it got.
//
// The loop runs in rounds. A round pops every queued edge once (the paper's order is
// arbitrary) and marks for subdivision the triangles that Algorithm 1 would subdivide; an edge
// incident to a triangle already marked in this round is left for the next round, as
// update(q) would remove it from the queue. The marked triangles are then subdivided together
// and update(q) queues exactly the edges whose fans changed. Elements of triangles and edges
// that did not change are kept, not rebuilt (the "only what changed is rebuilt").
// When a round marks nothing, the queue is empty and the disjointness pass runs over all
// elements; it marks, per overlapping pair, the triangle with the tallest face element among
// those involved (Sec. 5.3).
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reference/core/subdivision.h"
#include "reference/elements/curved_layer.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

// Why Algorithm 1 subdivided a triangle.
enum class SubdivisionCause { NotStronglyGuardable, Uncoverable, Overlap };
constexpr std::size_t kSubdivisionCauses = 3;
const char* to_string(SubdivisionCause c);

struct LoopLimits {
  std::optional<std::size_t> max_triangles;      // stop when the patch mesh grows beyond this
  std::optional<std::chrono::duration<double>> time_limit;
  bool subdivide = true;  // false: build what stands, one round, no subdivision (--no-subdivision)
};

enum class LoopOutcome {
  Complete,           // every edge covered, no overlapping pair
  Incomplete,         // subdivision off and something is missing or overlaps
  TriangleLimit,      // limits.max_triangles reached
  TimeLimit,          // limits.time_limit reached
};
const char* to_string(LoopOutcome o);

// Where the loop stands, for progress lines and for the message when a limit stops it.
struct LoopProgress {
  std::size_t round = 0;
  std::size_t triangles = 0;
  std::size_t queue = 0;             // edges left in this round's queue
  std::size_t elements = 0;          // face and edge elements standing
  std::size_t overlapping_pairs = 0; // found by the last disjointness pass
  double seconds = 0;
};

// The paper's Table 1 columns for the layer.
struct LoopStats {
  std::size_t triangles_in = 0, triangles_out = 0;
  std::size_t rounds = 0;
  std::size_t edges_popped = 0;       // iterations of Algorithm 1's while loop
  std::size_t disjointness_passes = 0;
  std::array<std::size_t, kSubdivisionCauses> subdivisions{};  // asked for, by cause
  std::size_t red_splits = 0;         // 1:4 splits done, closure included
  double seconds_guard = 0;           // face elements (guardability, Algorithm 2)
  double seconds_edges = 0;           // edge elements (Algorithms 3 and 4)
  double seconds_subdiv = 0;          // red-green refinement and adjacency
  double seconds_itest = 0;           // the disjointness pass (Sec. 4.6)
};

// A pair of elements whose linear versions overlap (Sec. 4.6), as indices into the layer's
// face elements followed by its edge elements.
struct ElementOverlap {
  std::size_t first = 0, second = 0;
};

struct LayerResult {
  LoopOutcome outcome = LoopOutcome::Complete;
  std::vector<SubPatch> triangles;  // the refined patch mesh: exact sub-patches with provenance
  PatchMesh mesh;                   // its adjacency
  CurvedLayer layer;                // face elements (patch = input patch), edge elements (edge into mesh)
  std::vector<ElementOverlap> overlaps;  // left when the loop stopped before resolving them
  LoopStats stats;
  LoopProgress last;                // where the loop stood at the end
};

using ProgressCallback = std::function<void(const LoopProgress&)>;

// Precondition: patches are a valid input (Sec. 3.2; bzg validate) of one degree that
// build_patch_mesh accepts with LensPolicy::AllowLenses. `progress` is called about once per
// `progress_interval` (never when empty).
LayerResult curved_layer_loop(const std::vector<BezierTriangle>& patches, const FaceElementOptions& options,
                              const LoopLimits& limits, const ProgressCallback& progress = {},
                              std::chrono::duration<double> progress_interval = std::chrono::seconds(1));

// The height^2 of a face element: (tip - c0).N)^2 / N.N over its base plane with normal N,
// exact (Sec. 5.3's "tallest face element" compares these).
Scalar squared_height(const FaceElement& f);

}  // namespace bzg
