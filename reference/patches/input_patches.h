// SPDX-License-Identifier: AGPL-3.0-or-later
// Input patches: the records of a patch file turned into Bezier triangles of one degree
// (Sec. 3.2). Tensor-product rectangles become two triangles (Goldman-Filip), polyhedron
// quads two linear triangles, and every triangle is elevated to the highest degree present.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "certify/io/patch_file.h"
#include "reference/core/bezier_triangle.h"

namespace bzg {

struct InputPatch {
  BezierTriangle net;
  std::size_t record = 0;            // index of the record in the file
  std::size_t part = 0;              // which triangle of that record (0 for kind 3)
  std::size_t line = 0;              // line of the record in the file
  std::optional<std::size_t> group;  // index into PatchFile::groups
};

struct InputPatches {
  int degree = 0;
  std::vector<InputPatch> patches;
};

InputPatches input_patches(const PatchFile& file);

// The box of all control points (which contains the patches), exactly.
struct BoundingBox {
  Vec3 min, max;
};
// Precondition: at least one patch.
BoundingBox control_point_box(const std::vector<BezierTriangle>& patches);

// The Bezier triangles alone, in patch order.
std::vector<BezierTriangle> patch_nets(const InputPatches& in);

// "patch 5 (record 3 at line 40, group 1 'body')", for messages.
std::string describe_patch(const PatchFile& file, const InputPatches& in, std::size_t patch);

}  // namespace bzg
