// SPDX-License-Identifier: AGPL-3.0-or-later
// Input on which Algorithm 1's loop is not known to finish (Theorem 1's gap, see
// proofs_notes/theorem1_termination.md): two patches that share a corner but no edge there,
// with one tangent plane at it (Sec. 3.2's "No Degeneracy" allows this when their tangent
// sectors are disjoint), one of them, A, having a boundary edge e at the corner, and the
// other, B, leaving the corner within reach of e's auxiliary triangle S (Algorithm 4: in A's
// base plane, beyond e, at an angle below pi / 3 from e). Near the corner B's height over A's
// plane, a face element's height and B's elements all scale like l^2, so S and B's elements
// overlap again after every subdivision (Lemma 12's convergence fails there). The mesher
// refuses such input up front instead of looping to a limit.
// Two planar patches are not such a contact: B's edges then lie in A's base plane, the
// "closest edge incident at p_i contained in the base plane" of Sec. 4.3.2, and S keeps off
// them at every level.
#pragma once

#include <cstddef>
#include <vector>

#include "reference/core/bezier_triangle.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

struct TangentCornerContact {
  std::size_t patch = 0;   // A, with the boundary edge
  int boundary_edge = 0;   // local edge of A at the corner, a boundary edge of the input
  std::size_t other = 0;   // B
  Vec3 corner;
};

// d lies strictly on the side of e's line away from `inside` (all three in the plane with
// normal n, e x inside != 0) and at an angle of at most pi / 3 from e: the directions S can
// take from e's end (Algorithm 4 keeps S's angle below pi / 3). Exact: cos^2 >= 1/4.
bool in_auxiliary_reach(const Vec3& d, const Vec3& e, const Vec3& inside, const Vec3& n);

// Every such contact of the input (patches = the nets `mesh` was built from), patches in
// increasing order; empty for the input the loop is meant for. Exact.
std::vector<TangentCornerContact> tangent_corner_contacts(const std::vector<BezierTriangle>& patches,
                                                          const PatchMesh& mesh);

}  // namespace bzg
