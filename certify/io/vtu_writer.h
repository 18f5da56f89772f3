// SPDX-License-Identifier: AGPL-3.0-or-later
// Writing Bezier tetrahedra to a VTK XML unstructured grid (.vtu) with cells of type
// VTK_BEZIER_TETRAHEDRON (78), so that ParaView draws the curved mesh and colours it by the cell
// data `kind`. No geometry: callers give each cell's control points in bzg's storage order;
// this file only permutes them into VTK's point order and formats them.
//
// Format choice: ASCII DataArrays, every double printed with max_digits10 (17) significant
// digits, which reads back to the same double (checked bit for bit against VTK's own reader
// by tests/io/check_vtu.py). ASCII rather than appended raw/base64 binary: no header-size,
// byte-order or base64 encoding to get right, diffable, and the files stay readable by eye;
// the price is about 3x the size of raw binary, acceptable for bzg's meshes.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace bzg {

// The VTK cell type VTK_BEZIER_TETRAHEDRON (vtkCellType.h).
inline constexpr int kVtkBezierTetrahedron = 78;

// One cell. control_points: the (n+1)(n+2)(n+3)/6 control points p_ijk (i + j + k <= n) of a
// degree-n Bezier tetrahedron in bzg's storage order (certify/io/exact_mesh.h): layer by layer
// (k = 0 first), each layer row-ascending (j outer, i inner); the barycentric weights
// (n-i-j-k, i, j, k) belong to the corners (p_000, p_n00, p_0n0, p_00n).
// kind: an index into the kind names given to the writer. patch: the input patch the cell
// belongs to, or -1.
struct VtuCell {
  std::vector<std::array<double, 3>> control_points;
  int kind = 0;
  long long patch = -1;
};

// The lattice point (i, j, k) of p_ijk (bzg's indices) at each local point of VTK's Bezier
// tetrahedron of this degree, in VTK's point order (vtkHigherOrderTetra): the corners
// p_000, p_n00, p_0n0, p_00n (VTK's parametric (0,0,0), (1,0,0), (0,1,0), (0,0,1), so VTK's
// (r, s, t) is bzg's (u, v, w)), then the inner points of the edges (0,1), (1,2), (2,0),
// (0,3), (1,3), (2,3), each from its first corner on, then the inner points of the faces
// (0,1,3), (2,3,1), (0,3,2), (0,2,1), each a triangle of degree n-3 in VTK's triangle order
// on those corners, then the interior, recursively a tetrahedron of degree n-4.
// Throws std::invalid_argument unless degree >= 1.
std::vector<std::array<int, 3>> vtk_tetrahedron_lattice(int degree);

// Writes the cells as VTK_BEZIER_TETRAHEDRON cells of this degree: points in VTK's order,
// control points with equal coordinates written once and shared (so VTK finds the cells across
// a shared facet as neighbours, and the file is smaller), Int32 cell data "kind" (the active
// scalars) and "patch", and the kind names as the string field data "kind_names" (code c is
// kind_names[c]) and in an XML comment. VTK derives a tetrahedron's degree from its point count, so
// no HigherOrderDegrees array is written (tests/io/check_vtu.py checks VTK reads the degree back).
// Throws std::invalid_argument (and writes nothing) if degree < 1, a cell has the wrong number
// of control points or a non-finite coordinate, a kind is not an index into kind_names, a patch
// is below -1 or beyond Int32, or a kind name is empty or holds characters other than
// printable ASCII (no '<', '>', '&', '"', "--"). Throws std::runtime_error naming the path if
// the file cannot be written; no partial file is left behind.
void write_vtu_bezier_tetrahedra(const std::string& path, int degree,
                                 const std::vector<VtuCell>& cells,
                                 const std::vector<std::string>& kind_names);

}  // namespace bzg
