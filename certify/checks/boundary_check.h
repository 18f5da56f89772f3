// SPDX-License-Identifier: AGPL-3.0-or-later
// The boundary hypotheses of the injectivity certificate (proofs_notes/injectivity_certificate.md):
// the boundary facets form a closed surface (every edge shared by two, one fan at each
// vertex), embedded (boundary_embedding.h on every pair whose boxes meet), with one signed
// enclosed volume per component (enclosed_volume.h). Filter first (issue 14): closedness and
// contacts on point ids (mesh_view.h), boxes, flatness, volumes and the embedding tests in
// bounded doubles; exact control points only for the facets and pairs a filter cannot decide.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "certify/checks/facets.h"

namespace bzg::certify {

class MeshView;
class Workers;

inline constexpr std::size_t kCrossingWitnessLimit = 1000;

struct BoundaryCheck {
  bool closed = false;         // every boundary edge is shared by exactly two boundary facets
  std::size_t components = 0;  // connected components of the boundary surface (via edges)
  bool planar = false;         // every boundary facet is a flat triangle (affine control points)
  bool checked = false;        // every pair of boundary facets whose boxes meet was decided
  bool embedded = false;       // when checked: no two boundary facets meet outside what they share
  std::string problem;         // first failure, if any
  // Pairs of indices into the boundary list: proven crossing, and undecided (budget). At
  // kCrossingWitnessLimit crossing pairs the testing stops (stopped): pairs after them untested.
  std::vector<std::pair<std::size_t, std::size_t>> crossing, undecided;
  bool stopped = false;
  std::size_t pairs_tested = 0;     // facet pairs whose (outward-rounded) boxes meet
  std::size_t pairs_by_filter = 0;  // of those, proven by the filter alone
  std::size_t exact_facets = 0;     // boundary facets converted exactly
  // Signed volume each component encloses with the orientation the elements induce
  // (enclosed_volume.h): > 0 for an outer surface, < 0 for a cavity; only when closed.
  // Approximately, and its sign exactly (the filter, the exact sum where it cannot tell).
  std::vector<double> component_volumes;
  std::vector<int> component_signs;
};

// Closed and components always; embedded by boundary_embedding.h on every pair of boundary
// facets whose boxes meet, flat or curved, on `threads` threads.
BoundaryCheck check_boundary(const MeshView& mesh, const std::vector<BoundaryFacet>& boundary,
                             unsigned threads = 1);
BoundaryCheck check_boundary(const MeshView& mesh, const std::vector<BoundaryFacet>& boundary,
                             Workers& workers);  // on the team's threads

}  // namespace bzg::certify
