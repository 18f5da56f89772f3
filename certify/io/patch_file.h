// SPDX-License-Identifier: AGPL-3.0-or-later
// Patch files as read, before any geometry: the records of a BezierView .bv file (kinds 1,
// 3, 4, 5) or of a Newell .bpt file, with exact rational coordinates. Conversion into Bezier
// triangles (rectangles, degree elevation) is geometry and lives in reference/ and certify/.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bzg {

// Degrees above this are rejected while reading (triangle degree, or deg_u + deg_v).
constexpr int kMaxPatchDegree = 24;
// Vertex and face counts of a polyhedron record above this are rejected.
constexpr long long kMaxPolyhedronCount = 10'000'000;

enum class PatchKind {
  Polyhedron = 1,    // linear triangles and quads over shared vertices
  Triangle = 3,      // triangular patch of degree deg
  TensorSquare = 4,  // tensor-product patch of degree (deg, deg)
  Tensor = 5,        // tensor-product patch of degree (deg_u, deg_v)
};

using RawPoint = std::array<mpq_class, 3>;

struct RawPatch {
  PatchKind kind = PatchKind::Triangle;
  // Triangle: degree_u is the degree. Tensor kinds: (deg_u, deg_v). Polyhedron: 1 and 1.
  int degree_u = 0;
  int degree_v = 0;
  // Triangle: (deg+1)(deg+2)/2 points, row-ascending (p_00 .. p_n0, ..., p_0n).
  // Tensor kinds: (deg_u+1)(deg_v+1) points, row-major, rows along u: p_ij at i*(deg_v+1)+j.
  // Polyhedron: the vertices.
  std::vector<RawPoint> points;
  std::vector<std::vector<std::size_t>> faces;  // Polyhedron only: 3 or 4 vertex indices
  std::optional<std::size_t> group;             // index into PatchFile::groups
  std::size_t line = 0;                         // line of the record's kind token
};

struct PatchGroup {
  std::string id;
  std::string name;
  std::size_t line = 0;
};

struct PatchFile {
  std::string path;
  std::vector<RawPatch> records;
  std::vector<PatchGroup> groups;
};

// BezierView .bv: a sequence of records "KIND header points...", with "Group ID NAME" lines
// applying to the records after them. Kinds 8 (rational), 9 and 10 (PN) are rejected by name.
PatchFile parse_bv(std::string_view text, const std::string& path);
// Newell .bpt: a patch count, then per patch "deg_u deg_v" and the points row by row.
PatchFile parse_bpt(std::string_view text, const std::string& path);
// Reads `path`; chooses .bpt by extension, .bv otherwise. Throws InputError on any problem.
PatchFile read_patch_file(const std::string& path);

}  // namespace bzg
