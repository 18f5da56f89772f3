// SPDX-License-Identifier: AGPL-3.0-or-later
// Gmsh's element types as .msh files number them (the `elm-type` of the format), and the node
// order of Gmsh's complete tetrahedra, without the Gmsh SDK: what the .msh reader needs to
// parse every element block (node count) and to report the ones it does not check (name).
// The table and the node order are checked against the Gmsh SDK's getElementProperties in
// tests/certify/test_gmsh.cpp.
#pragma once

#include <array>
#include <vector>

namespace bzg {

struct GmshElementType {
  int type;         // the number in the file
  int dim;          // 0 point, 1 line, 2 surface, 3 volume
  int order;        // polynomial order (0 for Gmsh's one-node types)
  int num_nodes;    // nodes per element; 0 for Gmsh's variable-size types (polygons, Xfem)
  const char* name;  // Gmsh's, e.g. "Tetrahedron 20"
};

// The type, or nullptr when Gmsh 4.8 has no element type of that number.
const GmshElementType* gmsh_element_type(int type);

// The reference lattice point (i, j, k), i.e. (u, v, w) = (i, j, k) / order, of each local
// node of Gmsh's complete tetrahedron of this order, in Gmsh's node order: the 4 corners, the
// nodes of the edges 01, 12, 20, 30, 32, 31 (each from its first corner), the interior nodes of
// the faces 021, 013, 032, 312 (a complete triangle of order - 3, in the same order
// recursively), then the interior (a complete tetrahedron of order - 4, shifted by (1, 1, 1)).
// Throws std::invalid_argument for an order below 1.
std::vector<std::array<int, 3>> gmsh_tetrahedron_lattice(int order);

}  // namespace bzg
