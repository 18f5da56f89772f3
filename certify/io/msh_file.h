// SPDX-License-Identifier: AGPL-3.0-or-later
// Gmsh .msh files (2.2 and 4.1, ASCII and binary) as raw data: node coordinates as doubles
// (each exactly a rational), tetrahedra with their node lists in Gmsh's order, and each
// element type's reference node coordinates in Gmsh's node order (msh_element_types.h). No geometry: turning Lagrange nodes into Bezier control points is
// the certifier's job (certify/checks/lagrange.h).
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "certify/io/bulk_vector.h"
#include "certify/io/patch_file.h"

namespace bzg {

class PartTeam;

struct MshElementType {
  int gmsh_type = 0;
  std::string name;  // Gmsh's, e.g. "Tetrahedron 20"
  int order = 1;
  int num_nodes = 0;
  std::vector<double> local_coords;  // num_nodes by 3: reference (u, v, w) of each local node
};

struct MshTetrahedra {
  MshElementType type;
  BulkVector<std::size_t> tags;   // element tags in the file
  BulkVector<std::size_t> nodes;  // tags.size() by type.num_nodes node indices (into points)
};

struct MshFile {
  std::string path;
  // Every node as Gmsh's doubles, which are its exact coordinates (a double is a rational).
  BulkVector<std::array<double, 3>> coordinates;
  std::vector<MshTetrahedra> tetrahedra;           // one block per tetrahedron type present
  // Node i exactly, made when asked (most nodes never need a rational: the filters decide).
  RawPoint point(std::size_t i) const {
    return {mpq_class(coordinates[i][0]), mpq_class(coordinates[i][1]), mpq_class(coordinates[i][2])};
  }
  std::size_t surface_triangles = 0;               // 2D triangle elements of any order
  // 3-D elements that are not tetrahedra (hexahedra, prisms, pyramids): Gmsh's type name
  // and how many. The certifier refuses them unless asked to check the tetrahedra only.
  std::vector<std::pair<std::string, std::size_t>> other_volume_elements;
  // How the file was read: node and element blocks parsed line by line on several threads
  // (msh_lines.h). A diagnostic, so tests can tell that the parallel path ran.
  std::size_t blocks_read_by_lines = 0;
};

// The native reader (no Gmsh SDK; thread safe). Throws InputError, one line naming the file
// and the line (ASCII) or byte (binary), when the file is missing, a directory, empty, not a
// .msh of version 2.2 or 4.1, truncated, malformed, has a non-finite node coordinate, a node
// tag 0 or a repeated node tag (Gmsh would merge those nodes), an element whose node is not in
// the file, an element type Gmsh does not have, or holds no tetrahedra. With threads > 1, a
// large file is read, and its large MSH 4.1 ASCII blocks parsed, in parts on that many
// threads (msh_lines.h); what is read, and every error, is the same on any number.
MshFile read_msh(const std::string& path, unsigned threads = 1);
// The same, on the caller's team (its size is the threads), which stays the caller's: the
// reader leaves it stopped (PartTeam::stop), so that its threads end while the caller goes on.
MshFile read_msh(const std::string& path, PartTeam& team);

}  // namespace bzg
