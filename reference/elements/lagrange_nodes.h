// SPDX-License-Identifier: AGPL-3.0-or-later
// Lagrange nodes of a Bezier tetrahedron: H evaluated exactly at the lattice points
// (i, j, k) / n, in a given node order (for Gmsh: gmsh_tetrahedron_lattice), then rounded to
// the nearest doubles (nearest_double) only for output.
#pragma once

#include <array>
#include <vector>

#include "reference/core/bezier_tet.h"

namespace bzg {

std::vector<Vec3> lagrange_nodes(const BezierTet& h, const std::vector<std::array<int, 3>>& lattice);
std::vector<std::array<double, 3>> rounded(const std::vector<Vec3>& points);
// rounded(lagrange_nodes(h, lattice)), the same doubles, without reducing each node's exact
// fraction first (nearest_double rounds num / den in any terms): for writing large meshes.
std::vector<std::array<double, 3>> rounded_lagrange_nodes(const BezierTet& h,
                                                          const std::vector<std::array<int, 3>>& lattice);

}  // namespace bzg
