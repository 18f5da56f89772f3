// SPDX-License-Identifier: AGPL-3.0-or-later
// Conformance of a mesh to its input patches (Certifier II): every facet tagged with a patch
// and a parameter triangle is exactly that patch's sub-patch (recomputed here with the
// certifier's own blossoming), and each patch's parameter triangles tile its domain. Patches
// are read with the certifier's own conversion (rectangles by Goldman-Filip, elevation).
#pragma once

#include <string>
#include <vector>

#include "certify/checks/element.h"
#include "certify/io/exact_mesh.h"
#include "certify/io/patch_file.h"

namespace bzg::certify {

struct TriangleNetRaw {
  int degree = 1;
  std::vector<RawPoint> points;  // j outer, i inner
};

// The file's patches as Bezier triangles of one degree, in bzg's patch order (records in
// order; a rectangle gives two, a polyhedron one per triangle, a quad two).
std::vector<TriangleNetRaw> patch_triangles(const PatchFile& file);

// q_ij = blossom(t0^(n-i-j), t1^i, t2^j) for the parameter triangle t.
TriangleNetRaw sub_triangle(const TriangleNetRaw& p, const std::array<std::array<mpq_class, 2>, 3>& t);

struct Conformance {
  std::string verdict = "ok";      // ok or failed
  std::vector<std::string> problems;
};

// elements[i] carries mesh.elements[i]'s control points.
Conformance check_conformance(const ExactMesh& mesh, const std::vector<ElementNet>& elements,
                              const std::vector<TriangleNetRaw>& patches);

}  // namespace bzg::certify
