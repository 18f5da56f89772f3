// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/core_generators.h"
#include "reference/guard/half_space.h"

using namespace bzg;

namespace {
bool supports(const Vec3& m, const std::vector<Vec3>& vs) {
  for (const Vec3& v : vs)
    if (dot(m, v) <= 0) return false;
  return true;
}
}  // namespace

TEST_CASE("2D: vectors in an open half-plane, or not") {
  const auto m = open_half_plane_normal({{1, 0}, {0, 1}, {-1, 1}});
  REQUIRE(m);
  for (const Vec2& v : std::vector<Vec2>{{1, 0}, {0, 1}, {-1, 1}}) CHECK((*m)[0] * v[0] + (*m)[1] * v[1] > 0);
  CHECK_FALSE(open_half_plane_normal({{1, 0}, {-1, 0}}));
  CHECK_FALSE(open_half_plane_normal({{1, 0}, {-1, 1}, {-1, -1}}));
  CHECK_FALSE(open_half_plane_normal({{1, 0}, {0, 0}}));
  CHECK(open_half_plane_normal({{2, 2}, {1, 1}}));
}

TEST_CASE("3D: vectors in an open half-space, or not") {
  CHECK(open_half_space_normal({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}));
  CHECK_FALSE(open_half_space_normal({Vec3(1, 0, 0), Vec3(-1, 0, 0)}));
  // Coplanar vectors spanning less than a half-plane: the witness must leave the plane's
  // normal out (both +-m weakly support).
  const std::vector<Vec3> planar{Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(-1, 4, 0)};
  const auto m = open_half_space_normal(planar);
  REQUIRE(m);
  CHECK(supports(*m, planar));
  CHECK_FALSE(open_half_space_normal({Vec3(1, 0, 0), Vec3(-1, 1, 0), Vec3(-1, -1, 0)}));
  CHECK_FALSE(open_half_space_normal({Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, -1, -1)}));
}

TEST_CASE("3D: found exactly when the vectors lie in an open half-space") {
  CHECK(rc::check("vectors built with m.v > 0 are found; adding -(sum) makes it impossible", [] {
    const Vec3 m = *gen::small_vec3();
    RC_PRE(!(m == Vec3{}));  // a zero normal has no half-space; rare
    std::vector<Vec3> vs;
    const int count = *rc::gen::inRange(1, 12);
    for (int i = 0; i < count; ++i) {
      Vec3 v = *gen::small_vec3();
      const Scalar d = dot(m, v);
      // Shift v along m until m.v > 0: v + t m with t = (1 - d) / (m.m) when d <= 0.
      if (d <= 0) v += ((1 - d) / dot(m, m)) * m;
      vs.push_back(v);
    }
    const auto found = open_half_space_normal(vs);
    RC_ASSERT(found.has_value());
    RC_ASSERT(supports(*found, vs));
    Vec3 sum;
    for (const Vec3& v : vs) sum += v;
    vs.push_back(-sum);  // now 0 is a positive combination: no half-space
    RC_ASSERT(!open_half_space_normal(vs).has_value());
  }));
}
