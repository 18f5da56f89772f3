// SPDX-License-Identifier: AGPL-3.0-or-later
// Overlaps (Sec. 4.6) and the global injectivity certificate of a mesh.
//
// (a) Exact pairwise test of straight tetrahedra (and of the linear versions of face and edge
//     elements, whose union equals the union of the elements, Sec. 4.6): interiors disjoint iff
//     a plane weakly separates them; by the separating axis theorem for convex polyhedra it can
//     be taken normal to a facet of either or to the cross product of an edge of each.
//     Candidate pairs come from an AABB tree of exact bounding boxes (aabb_tree.h).
// (b) Injectivity (proofs_notes/injectivity_certificate.md): all elements regular, facets
//     conforming with opposite orientations, and a boundary that is a closed embedded surface.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "certify/checks/element.h"
#include "certify/checks/facets.h"

namespace bzg::certify {

using Tet = std::array<RawPoint, 4>;
using Tri = std::array<RawPoint, 3>;

bool interiors_disjoint(const Tet& a, const Tet& b);

// The corners of an element: p_000, p_N00, p_0N0, p_00N.
Tet linear_version(const ElementNet& e);
// The control points are exactly the affine lattice of the corners.
bool is_straight(const ElementNet& e);

struct OverlapPair {
  std::size_t first = 0, second = 0;  // tags
};

// Pairs among the given elements whose linear versions' interiors intersect.
std::vector<OverlapPair> overlapping_pairs(const std::vector<ElementNet>& elements,
                                           const std::vector<std::size_t>& tags,
                                           const std::vector<bool>& include);

// The set of points two triangles have in common lies within the simplex they share (their
// common corners: nothing, a vertex, or an edge). Exact, by clipping.
bool meet_only_in_shared_corners(const Tri& a, const Tri& b);

struct BoundaryCheck {
  bool closed = false;         // every boundary edge is shared by exactly two boundary facets
  std::size_t components = 0;  // connected components of the boundary surface (via edges)
  bool planar = false;         // every boundary facet is a flat triangle (affine control points)
  bool checked = false;        // every pair of boundary facets whose boxes meet was decided
  bool embedded = false;       // when checked: no two boundary facets meet outside what they share
  std::string problem;         // first failure, if any
  // Pairs of indices into the boundary list: proven crossing, and undecided (budget).
  std::vector<std::pair<std::size_t, std::size_t>> crossing, undecided;
  std::size_t pairs_tested = 0;  // facet pairs whose boxes meet
  // Signed volume each component encloses with the orientation the elements induce
  // (enclosed_volume.h): > 0 for an outer surface, < 0 for a cavity. Only when closed.
  // (approximately), and its sign exactly (a floating-point filter with a written error bound,
  // the exact sum where it cannot tell).
  std::vector<double> component_volumes;
  std::vector<int> component_signs;
};

// Closed and components always; embedded by boundary_embedding.h on every pair of boundary
// facets whose control-point boxes meet, flat or curved, on `threads` threads.
BoundaryCheck check_boundary(const std::vector<ElementNet>& elements,
                             const std::vector<BoundaryFacet>& boundary, unsigned threads = 1);

}  // namespace bzg::certify
