// SPDX-License-Identifier: AGPL-3.0-or-later
// What `bzg mesh -o PREFIX` writes (issue: certified output in Gmsh, ParaView and exact
// formats): PREFIX.bzg (exact, every face element's base tagged with its input patch and
// parameter triangle), PREFIX.msh (Gmsh 4.1, Lagrange nodes computed exactly then rounded, in
// Gmsh's node order, shared nodes; physical groups per element kind and per input patch) and
// PREFIX.vtu (ParaView, Bezier cells coloured by kind) and PREFIX.report.json (the paper's Table 1 columns and the certifier's summary). Every file is
// written under a temporary name and renamed only when the whole run succeeded.
#pragma once

#include <string>
#include <vector>

#include "certify/io/exact_mesh.h"
#include "reference/straight/volume_mesh.h"

namespace bzg {

// Layer elements (exact_layer's order and tags), then the straight elements.
ExactMesh exact_volume_mesh(const VolumeMesh& m, int degree);

// The .msh of the same elements, tags as in exact_volume_mesh, groups "Face +n", "Face -n",
// "InnerEdge", "BoundaryEdge", "BoundaryEdge auxiliary", "Straight" and "Patch P" (the face
// elements on input patch P, 0-based as bzg counts patches). Nodes are computed on `threads`
// threads; the file does not depend on their number.
void write_volume_msh(const std::string& path, const VolumeMesh& m, int degree, unsigned threads = 1);

// The .vtu of the same elements (VTK_BEZIER_TETRAHEDRON, control points rounded), cell data
// "kind" (kVtuKinds) and "patch" (-1 off the input patches).
void write_volume_vtu(const std::string& path, const VolumeMesh& m, int degree, unsigned threads = 1);
const std::vector<std::string>& vtu_kind_names();

struct MeshPaths {
  std::string bzg, msh, vtu, report;
  std::vector<std::string> all() const { return {bzg, msh, vtu, report}; }
};
MeshPaths mesh_paths(const std::string& prefix);
void remove_files(const std::vector<std::string>& paths);

}  // namespace bzg
