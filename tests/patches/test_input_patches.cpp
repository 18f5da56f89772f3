// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "certify/io/patch_file.h"
#include "generators/core_generators.h"
#include "reference/core/rectangle.h"
#include "reference/patches/input_patches.h"

using namespace bzg;

namespace {
PatchFile fixture(const std::string& name) {
  return read_patch_file(std::string(BZG_FIXTURES) + "/" + name);
}
}  // namespace

TEST_CASE("lower degrees are elevated to the highest degree in the file, surface unchanged") {
  const PatchFile f = fixture("mixed_degrees.bv");
  const InputPatches in = input_patches(f);
  REQUIRE(in.patches.size() == 2);
  CHECK(in.degree == 3);
  CHECK(in.patches[0].net.degree() == 3);
  // The linear triangle (2,0,0), (3,0,0), (2,1,0) stays the same affine map.
  CHECK(evaluate(in.patches[0].net, ParamPoint{rational(1, 4), rational(1, 2)}) ==
        Vec3(rational(9, 4), rational(1, 2), 0));
  CHECK(describe_patch(f, in, 0) == "patch 0 (record 0 at line 2, group 7 'flat part')");
  CHECK(describe_patch(f, in, 1) == "patch 1 (record 1 at line 7, group 8 'bump')");
}

TEST_CASE("a kind-5 record becomes the two Goldman-Filip triangles") {
  const PatchFile f = fixture("bicubic.bv");
  const InputPatches in = input_patches(f);
  REQUIRE(in.patches.size() == 2);
  CHECK(in.degree == 6);
  std::vector<Vec3> pts;
  for (const RawPoint& p : f.records[0].points) pts.push_back(Vec3(p[0], p[1], p[2]));
  const BezierRectangle r{3, 3, pts};
  const ParamPoint x{rational(1, 5), rational(2, 7)};
  CHECK(evaluate(in.patches[0].net, x) == evaluate(r, x.u, x.v));
  CHECK(evaluate(in.patches[1].net, x) == evaluate(r, 1 - x.u, 1 - x.v));
  CHECK(in.patches[1].part == 1);
}

TEST_CASE("a polyhedron quad becomes two linear triangles over its diagonal") {
  const InputPatches in = input_patches(fixture("polyhedron_quad.bv"));
  REQUIRE(in.patches.size() == 3);
  CHECK(in.patches[0].net.corners() == std::array<Vec3, 3>{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)});
  CHECK(in.patches[1].net.corners() == std::array<Vec3, 3>{Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  CHECK(in.patches[2].record == 0);
  CHECK(in.patches[2].part == 2);
}

TEST_CASE("decimal coordinates in fixtures are exact") {
  const InputPatches in = input_patches(fixture("octahedron_quadratic.bv"));
  CHECK(in.patches[0].net.at(1, 0) == Vec3(rational(7, 10), rational(7, 10), 0));
}
