// SPDX-License-Identifier: AGPL-3.0-or-later
// Spatial search for the disjointness pass of Algorithm 1 (Sec. 4.6: "spatial search data
// structures ... can be employed, instead of naively performing the intersection test for all
// pairs"): exact axis-aligned boxes and the pairs whose closed boxes meet, by sort and sweep
// on x with exact comparisons. Hand-written: the allowed Debian packages (GMP, FLINT, TetGen,
// Gmsh, RapidCheck, doctest) have no box-intersection search over exact rationals that
// reference/ may use (CGAL's box_intersection_d is not allowed; certify/ keeps its own tree).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "reference/elements/tet_contact.h"
#include "reference/patches/input_patches.h"

namespace bzg {

// The smallest closed box holding the tetrahedron's corners.
BoundingBox tet_box(const StraightTet& t);

// Every pair {i, j}, i < j, whose closed boxes intersect (touching in a face, edge or corner
// counts), in lexicographic order. Boxes need min <= max coordinatewise. O(n log n + n * a + k)
// for a boxes active at a time and k pairs.
std::vector<std::array<std::size_t, 2>> touching_box_pairs(const std::vector<BoundingBox>& boxes);

struct ContactPair {
  std::size_t first, second;  // first < second
  TetContact contact;
};

// Every pair of tets whose contact is Overlap, in lexicographic order: tet_contact on the
// pairs with touching boxes (disjoint closed boxes mean disjoint tets). Precondition: every
// tet has non-zero volume (else std::invalid_argument).
std::vector<ContactPair> overlapping_pairs(const std::vector<StraightTet>& tets);

}  // namespace bzg
