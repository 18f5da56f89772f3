// SPDX-License-Identifier: AGPL-3.0-or-later
// The contact of two straight tetrahedra, exact (Sec. 4.6, "Disjointness Test"): "Two
// tetrahedra are considered overlapping if their intersection is not empty, not one of their
// vertices, not one of their edges, and not one of their facets."
//
// Let S be the corners the two have in common (exactly equal points). Since conv(S) lies in
// A n B, the verdicts are:
//   Apart      A n B is empty (then S is empty);
//   SharedFace 1 <= |S| <= 3 and A n B = conv(S): a common vertex, edge or facet, and nothing
//              more;
//   Overlap    everything else: interiors crossing, a vertex of one on an edge or facet of the
//              other, partial facet contact, touching with no corner in common, A = B.
//
// Slow reference (tet_contact_slow): A n B is a convex polytope, the hull of its vertices, and
// every vertex of A n B is a corner of one tetrahedron lying in the other, or the point where
// an edge of one meets a facet plane of the other transversally (at a vertex the active facet
// planes have rank 3; if neither tetrahedron contributes rank 3 alone, one contributes rank 2,
// an edge line, and the other a facet plane not parallel to it). So A n B is empty iff no such
// candidate lies in both, and A n B is in conv(S) iff every candidate lying in both lies in
// conv(S). 8 + 48 candidates, each tested exactly.
//
// Fast path (tet_contact), each step proven in proofs_notes/disjointness_test.md:
//   |S| = 4  A = B: Overlap.
//   |S| = 3  SharedFace iff the fourth corners lie strictly on opposite sides of the shared
//            facet's plane, else Overlap (complete).
//   |S| = 2  shared edge E = [s, t], e = t - s: A n B = E iff the wedges of A and B around E
//            meet only in E, iff a plane through E with normal e x w separates them (one of
//            the two touching the plane only in E), for w among the four non-shared corners
//            minus s and the two differences of non-shared corners of one tetrahedron
//            (complete: SharedFace or Overlap).
//   |S| = 1  shared vertex s: a plane through s among the six facet planes at s, the two
//            planes parallel to the facets opposite s, and the nine planes spanned by an edge
//            at s of each, with A on one closed side, B on the
//            other, touching it only in s, or only along one edge each in two different
//            directions, proves SharedFace; otherwise (only in special, coplanar
//            configurations, or when the verdict is Overlap) the slow method decides.
//   |S| = 0  an axis among the boxes, the 4 + 4 facet normals and the 36 cross products of
//            an edge of each that strictly separates the projections proves Apart; if none
//            does, the tetrahedra meet (separating axis theorem for compact convex
//            polytopes: A - B is a polytope with these facet normals) and, S being empty,
//            Overlap (complete).
//
// Precondition: both tetrahedra have non-zero volume, in either orientation; a degenerate one
// throws std::invalid_argument.
#pragma once

#include <string>

#include "reference/elements/tet_disjoint.h"

namespace bzg {

enum class TetContact { Apart, SharedFace, Overlap };

// Which step of the fast path decided; for the branch counts of the tests.
enum class ContactBranch {
  Identical,         // |S| = 4
  FacetOpposite,     // |S| = 3, SharedFace
  FacetSameSide,     // |S| = 3, Overlap
  EdgeSeparated,     // |S| = 2, SharedFace
  EdgeWedgesMeet,    // |S| = 2, Overlap
  VertexSeparated,   // |S| = 1, SharedFace by a plane through s
  VertexSlow,        // |S| = 1, decided by the slow method
  BoxesApart,        // |S| = 0, Apart by a coordinate axis
  AxisApart,         // |S| = 0, Apart by a facet normal or edge cross product
  NoSeparatingAxis,  // |S| = 0, Overlap
};

struct ContactDecision {
  TetContact contact;
  ContactBranch branch;
};

std::string to_string(TetContact c);
std::string to_string(ContactBranch b);

// The number of corners a and b have in common (exactly equal points).
int shared_corner_count(const StraightTet& a, const StraightTet& b);

// Fast exact verdict, and which step gave it.
ContactDecision tet_contact_decision(const StraightTet& a, const StraightTet& b);
TetContact tet_contact(const StraightTet& a, const StraightTet& b);

// Slow exact reference: all 56 candidate vertices of A n B, for comparison tests.
TetContact tet_contact_slow(const StraightTet& a, const StraightTet& b);

}  // namespace bzg
