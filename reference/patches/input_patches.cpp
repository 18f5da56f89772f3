// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/patches/input_patches.h"

#include <algorithm>

#include "reference/core/rectangle.h"

namespace bzg {

namespace {

Vec3 to_vec3(const RawPoint& p) { return Vec3(p[0], p[1], p[2]); }

BezierTriangle linear_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return BezierTriangle(1, {a, b, c});  // p_00 = a, p_10 = b, p_01 = c
}

std::vector<BezierTriangle> record_triangles(const RawPatch& r) {
  std::vector<Vec3> pts;
  for (const RawPoint& p : r.points) pts.push_back(to_vec3(p));
  switch (r.kind) {
    case PatchKind::Triangle:
      return {BezierTriangle(r.degree_u, pts)};
    case PatchKind::TensorSquare:
    case PatchKind::Tensor: {
      const auto t = rectangle_to_triangles(BezierRectangle{r.degree_u, r.degree_v, pts});
      return {t[0], t[1]};
    }
    case PatchKind::Polyhedron: {
      std::vector<BezierTriangle> out;
      for (const auto& f : r.faces) {
        out.push_back(linear_triangle(pts[f[0]], pts[f[1]], pts[f[2]]));
        if (f.size() == 4) out.push_back(linear_triangle(pts[f[0]], pts[f[2]], pts[f[3]]));
      }
      return out;
    }
  }
  return {};
}

}  // namespace

InputPatches input_patches(const PatchFile& file) {
  InputPatches out;
  for (std::size_t r = 0; r < file.records.size(); ++r) {
    const RawPatch& rec = file.records[r];
    const auto triangles = record_triangles(rec);
    for (std::size_t part = 0; part < triangles.size(); ++part) {
      out.degree = std::max(out.degree, triangles[part].degree());
      out.patches.push_back(InputPatch{triangles[part], r, part, rec.line, rec.group});
    }
  }
  for (InputPatch& p : out.patches) p.net = elevate_to(p.net, out.degree);
  return out;
}

BoundingBox control_point_box(const std::vector<BezierTriangle>& patches) {
  BoundingBox box{patches.front().points().front(), patches.front().points().front()};
  for (const BezierTriangle& p : patches)
    for (const Vec3& q : p.points()) {
      box.min = Vec3(std::min(box.min.x, q.x), std::min(box.min.y, q.y), std::min(box.min.z, q.z));
      box.max = Vec3(std::max(box.max.x, q.x), std::max(box.max.y, q.y), std::max(box.max.z, q.z));
    }
  return box;
}

std::vector<BezierTriangle> patch_nets(const InputPatches& in) {
  std::vector<BezierTriangle> nets;
  for (const InputPatch& p : in.patches) nets.push_back(p.net);
  return nets;
}

std::string describe_patch(const PatchFile& file, const InputPatches& in, std::size_t patch) {
  const InputPatch& p = in.patches[patch];
  std::string s = "patch " + std::to_string(patch) + " (record " + std::to_string(p.record) +
                  " at line " + std::to_string(p.line);
  if (p.group) {
    const PatchGroup& g = file.groups[*p.group];
    s += ", group " + g.id + (g.name.empty() ? "" : " '" + g.name + "'");
  }
  return s + ")";
}

}  // namespace bzg
