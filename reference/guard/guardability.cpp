// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/guardability.h"

#include "reference/guard/half_space.h"
#include "reference/guard/support_witness.h"

namespace bzg {

namespace {

// Blue and red vectors together (supporting plane) or blue with negated red (separating).
std::vector<Vec3> blue_and_red(const BezierTriangle& p, int red_sign) {
  std::vector<Vec3> out = blue_vectors(p).points();
  for (const Vec3& r : red_vectors(p).points()) out.push_back(Scalar(red_sign) * r);
  return out;
}

// Coordinates in the base plane with respect to e1 = p_n0 - p_00 and e2 = n x e1, an
// orthogonal, positively oriented basis: v -> (v.e1, v.e2), and back m -> m0 e1 + m1 e2.
struct BasePlane {
  Vec3 e1, e2;
  explicit BasePlane(const BezierTriangle& p)
      : e1(p.corners()[1] - p.corners()[0]), e2(cross(base_normal(p), e1)) {}
  Vec2 project(const Vec3& v) const { return {dot(v, e1), dot(v, e2)}; }
  Vec3 lift(const Vec2& m) const { return m[0] * e1 + m[1] * e2; }
};

std::optional<Vec3> orthogonal_normal(const BasePlane& plane, const std::vector<Vec3>& vs) {
  std::vector<Vec2> projected;
  for (const Vec3& v : vs) projected.push_back(plane.project(v));
  const auto m = open_half_plane_normal(projected);
  if (!m) return std::nullopt;
  return plane.lift(*m);
}

}  // namespace

Vec3 base_normal(const BezierTriangle& p) {
  const auto c = p.corners();
  return cross(c[1] - c[0], c[2] - c[0]);
}

std::optional<GuardPlanes> guard_planes(const BezierTriangle& p) {
  const auto n1 = open_half_space_normal(blue_and_red(p, 1));
  if (!n1) return std::nullopt;
  const auto n2 = open_half_space_normal(blue_and_red(p, -1));
  if (!n2) return std::nullopt;
  return GuardPlanes{*n1, *n2};
}

bool is_guardable(const BezierTriangle& p) {
  // The same predicate as guard_planes(p).has_value(): an exactly checked quick witness
  // answers yes; otherwise the exact search decides.
  for (int sign : {1, -1}) {
    const std::vector<Vec3> vs = blue_and_red(p, sign);
    if (!quick_support_witness(vs) && !open_half_space_normal(vs)) return false;
  }
  return true;
}

std::optional<GuardPlanes> orthogonal_guard_planes(const BezierTriangle& p) {
  if (base_normal(p) == Vec3{}) return std::nullopt;
  // A plane orthogonal to the base plane has its normal m in the base plane, and m.v
  // depends only on v's projection onto the base plane (Sec. 4.1.1: "a 2D projection").
  const BasePlane plane(p);
  const auto n1 = orthogonal_normal(plane, blue_and_red(p, 1));
  if (!n1) return std::nullopt;
  const auto n2 = orthogonal_normal(plane, blue_and_red(p, -1));
  if (!n2) return std::nullopt;
  return GuardPlanes{*n1, *n2};
}

bool is_orthogonally_guardable(const BezierTriangle& p) {
  // The same predicate as orthogonal_guard_planes(p).has_value(): a quick witness orthogonal
  // to the base normal (exactly checked) answers yes; otherwise the exact 2D test decides.
  const Vec3 n = base_normal(p);
  if (n == Vec3{}) return false;
  const BasePlane plane(p);
  for (int sign : {1, -1}) {
    const std::vector<Vec3> vs = blue_and_red(p, sign);
    if (!quick_support_witness(vs, n) && !orthogonal_normal(plane, vs)) return false;
  }
  return true;
}

BezierTriangle rotated(const BezierTriangle& p, int r) {
  BezierTriangle out = p;
  for (int i = 0; i < ((r % 3) + 3) % 3; ++i) out = rotate(out);
  return out;
}

std::array<bool, 3> orthogonally_guardable_rotations(const BezierTriangle& p) {
  return {is_orthogonally_guardable(p), is_orthogonally_guardable(rotated(p, 1)),
          is_orthogonally_guardable(rotated(p, 2))};
}

bool is_strongly_guardable(const BezierTriangle& p) {
  const auto r = orthogonally_guardable_rotations(p);
  return int(r[0]) + int(r[1]) + int(r[2]) >= 2;
}

}  // namespace bzg
