// SPDX-License-Identifier: AGPL-3.0-or-later
// Where each boundary edge's input edge ends on Algorithm 1's refined patch mesh (Sec. 4.3.2,
// Algorithm 4's angles carried along an input boundary edge; see EndpointConstraints::max_tan2).
#pragma once

#include <vector>

#include "reference/elements/curved_layer.h"
#include "reference/patches/refinement.h"

namespace bzg {

// Per edge of rmesh.mesh() (empty for inner edges): the boundary edges whose parameter edge
// reaches a corner of the input patch's domain on the same input edge, each with the mesh
// vertex at that corner. A boundary edge lies on local edge j of its input patch's domain when
// both its parameter corners are on it (on_unit_edge); corners j and j + 1 are the input edge's
// ends. Exact: parameter corners are rationals, no 3-D comparison.
std::vector<std::vector<EdgeEnd>> input_edge_ends(const RefinablePatchMesh& rmesh);

// The Refinement of rmesh: every triangle's input patch and input_edge_ends.
Refinement refinement_of(const RefinablePatchMesh& rmesh);

}  // namespace bzg
