// SPDX-License-Identifier: AGPL-3.0-or-later
// Algorithm 5 (Sec. 4.4): order-n control nets for the straight tetrahedra, joining the curved
// layer with C0 continuity. A control point of a straight element lies on the affine lattice of
// its corners, except where the element touches the layer's free boundary: there it adopts the
// free facet's point at the same lattice position (free_boundary.h). An element is
// "restricted" on a facet or an edge whose adopted points differ from the affine ones.
//
// Lemma 7's rules, as splits before the control points are set:
//   - 2:6: a facet between two straight elements restricted on two or three edges is split at
//     its centroid, and both elements with it;
//   - 1:4: an element whose restrictions do not all lie in one of its facets (two restricted
//     facets, or restricted edges not on one facet) is split at its centroid; each piece then
//     has all its restrictions on its one old facet.
// Then every element is restricted on at most one facet and its edges, or on edges of one facet
// with at most one per interior facet: the base layer is a planar guardable triangle with a
// half-space guard region (Lemma 6, Fig. 10) and the uniform layers above it are regular.
// Lemma 7's premises are checked exactly where each element is made: the facet holding the
// restrictions is guardable (Def. 3, in some index rotation) as the paper's argument needs;
// an element where it is not is a problem (counted in lemma7_unproven), not a result.
#pragma once

#include <string>
#include <vector>

#include "reference/elements/tet_disjoint.h"
#include "reference/straight/free_boundary.h"
#include "reference/validate/parallel.h"

namespace bzg {

struct StraightElements {
  std::vector<BezierTet> nets;     // positively oriented, degree free.degree
  std::size_t facet_splits = 0;    // 2:6 splits
  std::size_t element_splits = 0;  // 1:4 splits
  std::size_t restricted = 0;      // elements adopting points of the layer
  std::size_t lemma7_unproven = 0; // restricted elements whose base is not guardable
  std::vector<std::string> problems;  // Lemma 7 checks that failed (never expected)
};

// Precondition: tets are positively oriented and conforming, and their boundary contains the
// free facets (tetgen_domain.h checked both). The control nets are made on `threads` threads;
// progress (done, total) once a second while they are.
StraightElements straight_elements(std::vector<StraightTet> tets, const FreeBoundary& free, unsigned threads = 1,
                                   const Progress& progress = {});

}  // namespace bzg
