// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/half_space.h"

#include <cmath>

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

// The perceptron finds a strictly supporting m in finitely many steps whenever one exists
// (Novikoff), but the number depends on the margin, so it runs a bounded number of rounds.
std::optional<Vec3> find_half_space_normal(const std::vector<Vec3>& vs, std::size_t rounds) {
  Vec3 m;
  for (const Vec3& v : vs) m += v;
  for (std::size_t round = 0; round < rounds; ++round) {
    bool changed = false;
    for (const Vec3& v : vs) {
      if (dot(m, v) > 0) continue;
      const Scalar l1 = abs(v.x) + abs(v.y) + abs(v.z);
      if (l1 == 0) return std::nullopt;  // a zero vector is never strictly supported
      m += (1 / l1) * v;
      changed = true;
    }
    if (!changed) return m;
  }
  return std::nullopt;
}

std::optional<Vec3> find_half_space_normal(const std::vector<Vec3>& vs, const Vec3& hint) {
  if (auto m = find_half_space_normal(vs)) return m;
  if (hint == kZero) return std::nullopt;
  const Vec3 e1 = cross(hint, std::abs(hint.x.get_d()) < std::abs(hint.z.get_d()) ? Vec3(1, 0, 0) : Vec3(0, 0, 1));
  if (e1 == kZero) return std::nullopt;
  const Vec3 e2 = cross(hint, e1);
  std::vector<Vec2> projected;
  for (const Vec3& v : vs) projected.push_back({dot(v, e1), dot(v, e2)});
  const auto m2 = open_half_plane_normal(projected);
  if (!m2) return std::nullopt;
  const Vec3 m = (*m2)[0] * e1 + (*m2)[1] * e2;
  if (!strictly_supports(m, vs)) return std::nullopt;
  return m;
}

std::optional<Vec3> open_half_space_normal(const std::vector<Vec3>& vs) {
  if (vs.empty()) return Vec3(1, 0, 0);
  constexpr std::size_t kPerceptronRounds = 32;
  if (auto m = find_half_space_normal(vs, kPerceptronRounds)) return m;  // the common case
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
