// SPDX-License-Identifier: AGPL-3.0-or-later
// Writing tetrahedra to Gmsh .msh 4.1 (binary, so every double is kept exactly) with the
// Gmsh SDK (library bzg_gmsh_io). No geometry: callers give each
// element's Lagrange nodes, already in Gmsh's node order (gmsh_tetrahedron_lattice).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "certify/io/msh_element_types.h"

namespace bzg {

// One element: its nodes' coordinates in Gmsh's node order.
using MshNodes = std::vector<std::array<double, 3>>;

// Writes the elements (all of one order) as one volume entity, element tags 1, 2, ...
// Throws std::runtime_error if Gmsh cannot write the file.
void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements);

// A named physical group: the indices (into the elements) of its elements.
struct MshGroup {
  std::string name;
  std::vector<std::size_t> elements;
};

// The same, with each group a volume entity and a physical group of its name (how `bzg render`
// knows element kinds, README "Pictures"). Element tags stay 1, 2, ... in the order of
// `elements`. Throws std::invalid_argument unless every element is in exactly one group.
void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements,
                          const std::vector<MshGroup>& groups);

// A physical group over several of those entities (indices into `groups`), so that one element
// can be selected by kind and by input patch. Nodes with equal coordinates are written once and
// shared by the elements that have them.
struct MshPhysical {
  std::string name;
  std::vector<std::size_t> entities;
};
void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements,
                          const std::vector<MshGroup>& groups, const std::vector<MshPhysical>& physicals);

}  // namespace bzg
