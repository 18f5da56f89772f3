// SPDX-License-Identifier: AGPL-3.0-or-later
// Test meshes made with the Gmsh SDK (OpenCASCADE shapes), and Gmsh's own Jacobian check
// (AnalyseMeshQuality plugin) for comparison. Requires an open bzg::GmshSession.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace bzg::test {

enum class Shape { Sphere, Torus, SphericalShell, FilletedBox };
const char* shape_name(Shape s);

struct MeshSpec {
  Shape shape = Shape::Sphere;
  int order = 2;
  bool optimize = false;  // Gmsh's high-order optimization
  double size = 0.4;      // Mesh.MeshSizeMax
  bool incomplete = false;  // Mesh.SecondOrderIncomplete (serendipity elements)
};

// Replaces the current model by a meshed one.
void make_mesh(const MeshSpec& spec);

// Adds to the current model a copy of its 3-D elements moved by (dx, dy, dz), as a new
// discrete volume with fresh node and element tags (an overlapping mesh when they meet).
void add_shifted_copy(double dx, double dy, double dz);

// Gmsh's minJ/maxJ per 3D element tag, from AnalyseMeshQuality on the current model.
std::map<std::size_t, double> gmsh_jacobian_ratio();

// Writes the current model: version 2.2 or 4.1, ASCII or binary.
void write_msh(const std::string& path, double version, bool binary);

}  // namespace bzg::test
