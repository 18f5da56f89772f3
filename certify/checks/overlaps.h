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
#include "certify/checks/boundary_check.h"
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

class MeshView;
// Pairs among the mesh's pairwise elements whose linear versions' interiors intersect.
std::vector<OverlapPair> overlapping_pairs(const MeshView& mesh);

// The set of points two triangles have in common lies within the simplex they share (their
// common corners: nothing, a vertex, or an edge). Exact, by clipping.
bool meet_only_in_shared_corners(const Tri& a, const Tri& b);

}  // namespace bzg::certify
