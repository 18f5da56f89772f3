// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/half_space.h"

namespace bzg {

namespace {

Scalar cross2(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
Scalar dot2(const Vec2& a, const Vec2& b) { return a[0] * b[0] + a[1] * b[1]; }

// a is "first" (most clockwise) when every v is at an angle in [0, pi) counter-clockwise
// from a: cross(a, v) >= 0, and v points the same way as a when cross(a, v) = 0.
bool is_extreme(const Vec2& a, const std::vector<Vec2>& vs, int side) {
  for (const Vec2& v : vs) {
    const Scalar c = side * cross2(a, v);
    if (c < 0 || (c == 0 && dot2(a, v) <= 0)) return false;
  }
  return true;
}

bool strictly_supports(const Vec3& m, const std::vector<Vec3>& vs) {
  for (const Vec3& v : vs)
    if (dot(m, v) <= 0) return false;
  return true;
}

bool weakly_supports(const Vec3& m, const std::vector<Vec3>& vs) {
  for (const Vec3& v : vs)
    if (dot(m, v) < 0) return false;
  return true;
}

const Vec3 kZero{};

}  // namespace

std::optional<Vec2> open_half_plane_normal(const std::vector<Vec2>& vs) {
  if (vs.empty()) return Vec2{1, 0};
  const Vec2* first = nullptr;
  const Vec2* last = nullptr;
  for (const Vec2& a : vs) {
    if (!first && is_extreme(a, vs, 1)) first = &a;
    if (!last && is_extreme(a, vs, -1)) last = &a;
  }
  if (!first || !last) return std::nullopt;
  const Vec2& a = *first;
  const Vec2& b = *last;
  // All v lie between a and b (angle < pi). rot90(a) - rot90(b) has positive dot with both
  // and so with everything between; when a and b are parallel, a itself.
  if (cross2(a, b) == 0) return a;
  return Vec2{-a[1] + b[1], a[0] - b[0]};
}

std::optional<Vec3> open_half_space_normal(const std::vector<Vec3>& vs) {
  if (vs.empty()) return Vec3(1, 0, 0);
  Vec3 sum;
  for (const Vec3& v : vs) sum += v;
  if (strictly_supports(sum, vs)) return sum;  // the common case, O(m)
  std::vector<Vec3> candidates;
  Vec3 plane_normal;  // a normal of span(vs) when it is a plane
  for (std::size_t i = 0; i < vs.size(); ++i)
    for (std::size_t j = i + 1; j < vs.size(); ++j) {
      const Vec3 c = cross(vs[i], vs[j]);
      if (c == kZero) continue;
      if (plane_normal == kZero) plane_normal = c;
      candidates.push_back(c);
      candidates.push_back(-c);
    }
  for (const Vec3& v : vs) {
    candidates.push_back(v);
    if (!(plane_normal == kZero)) {
      candidates.push_back(cross(plane_normal, v));
      candidates.push_back(-cross(plane_normal, v));
    }
  }
  Vec3 interior;
  for (const Vec3& c : candidates)
    if (!(c == kZero) && weakly_supports(c, vs)) interior += c;
  if (strictly_supports(interior, vs)) return interior;
  return std::nullopt;
}

}  // namespace bzg
