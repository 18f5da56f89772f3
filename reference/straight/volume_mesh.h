// SPDX-License-Identifier: AGPL-3.0-or-later
// Algorithm 1 end to end (Sec. 3.3): the curved layer (layer_loop.h), then "tetrahedralize the
// remaining space" between its free boundary and a bounding box (tetgen_domain.h), then the
// straight elements' control points (Algorithm 5, straight_elements.h). Each stage's exact
// checks are collected in `problems`; a mesh with problems is not a result.
#pragma once

#include <string>
#include <vector>

#include "reference/elements/layer_loop.h"
#include "reference/patches/input_patches.h"
#include "reference/straight/straight_elements.h"
#include "reference/straight/tetgen_domain.h"

namespace bzg {

struct VolumeMeshOptions {
  FaceElementOptions face;
  LoopLimits limits;
  double bbox_margin = 0.1;              // of the input box's diagonal, on every side
  // A closed input meshed only inside (Fig. 1): no box; the layer's part on the inner side of
  // the patches and the straight part it encloses.
  bool interior_only = false;
  std::string tetgen_switches = "pYMQ";  // tetgen_domain.h
  unsigned threads = 1;                  // for the straight elements' control nets
  Progress straight_progress;            // (done, total) of those, once a second
};

struct VolumeMesh {
  LayerResult layer;
  CurvedLayer mesh_layer;       // the layer elements in the mesh: all, or the inner side's
  BoundingBox box;
  std::size_t free_facets = 0;
  StraightDomain domain;        // TetGen's tetrahedra, exact
  StraightElements straight;    // their control nets (Algorithm 5)
  std::vector<std::string> problems;
  double seconds_tetgen = 0, seconds_straight = 0;
  bool complete() const { return layer.outcome == LoopOutcome::Complete && problems.empty(); }
};

// The layer's elements in layer order (face elements, then edge elements).
std::vector<const BezierTet*> layer_elements(const CurvedLayer& layer);

// The parts of the layer that the patches separate: elements joined through shared facets
// other than a face element's base (which lies on a patch), as a part index per element of
// layer_elements order.
std::vector<std::size_t> layer_parts(const CurvedLayer& layer);

// Precondition: as curved_layer_loop; with interior_only, a closed input. Stops after the loop
// unless it completed.
VolumeMesh mesh_volume(const std::vector<BezierTriangle>& patches, const VolumeMeshOptions& options,
                       const ProgressCallback& progress = {});

}  // namespace bzg
