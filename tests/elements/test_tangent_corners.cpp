// SPDX-License-Identifier: AGPL-3.0-or-later
// The input the mesher refuses because Algorithm 1 is not known to finish on it
// (tangent_corners.h, proofs_notes/theorem1_termination.md). The patches lie on the paraboloid
// z = (x^2 + y^2) / 10 (tangent to z = 0 at the origin) or on planes; a quadratic patch's
// control points are the polar form of z: F(a, b) = a . b / 10 for the two parameter points
// the multi-index names, so the expected contacts follow from the angles of the corner
// tangents alone (worked out in each case).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "certify/io/patch_file.h"
#include "reference/elements/tangent_corners.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"

using namespace bzg;

namespace {

struct Point2 {
  Scalar x, y;
};

// The quadratic patch over the plane triangle (p0, p1, p2) of z = c_x x + (x^2 + y^2) / q
// (q = 0: the plane z = c_x x): corners c0, c1, c2 = p0, p1, p2.
BezierTriangle quadratic_patch(const Point2& p0, const Point2& p1, const Point2& p2, const Scalar& c_x, long q) {
  BezierTriangle t = BezierTriangle::filled(2, Vec3{});
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; i + j <= 2; ++j) {
      std::vector<const Point2*> args;
      for (int k = 0; k < i; ++k) args.push_back(&p1);
      for (int k = 0; k < j; ++k) args.push_back(&p2);
      while (args.size() < 2) args.push_back(&p0);
      const Point2 &a = *args[0], &b = *args[1];
      Scalar z = c_x * (a.x + b.x) / 2;
      if (q != 0) z += (a.x * b.x + a.y * b.y) / Scalar(q);
      t.at(i, j) = Vec3{(a.x + b.x) / 2, (a.y + b.y) / 2, z};
    }
  return t;
}

BezierTriangle flat_unit_triangle() {
  return BezierTriangle(1, {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}});
}

std::vector<TangentCornerContact> contacts(const std::vector<BezierTriangle>& nets) {
  return tangent_corner_contacts(nets, build_patch_mesh(nets, LensPolicy::AllowLenses));
}

}  // namespace

TEST_CASE("tangent corners: S's reach is pi/3 beyond the edge, away from the patch") {
  const Vec3 e{1, 0, 0}, inside{0, 1, 0}, n{0, 0, 1};
  // (1, -y) is at atan(y) below e: within pi/3 iff y <= tan(pi/3) = sqrt(3) = 1.7320...
  CHECK(in_auxiliary_reach(Vec3{1, rational(-17, 10), 0}, e, inside, n));
  CHECK_FALSE(in_auxiliary_reach(Vec3{1, rational(-7, 4), 0}, e, inside, n));
  CHECK(in_auxiliary_reach(Vec3{5, -1, 0}, e, inside, n));
  CHECK_FALSE(in_auxiliary_reach(Vec3{5, 1, 0}, e, inside, n));   // on the patch's side
  CHECK_FALSE(in_auxiliary_reach(Vec3{2, 0, 0}, e, inside, n));   // along e
  CHECK_FALSE(in_auxiliary_reach(Vec3{-1, -1, 0}, e, inside, n)); // behind e's start
  // The side test follows `inside`, not n's sign: the mirrored patch has its S above e.
  CHECK(in_auxiliary_reach(Vec3{5, 1, 0}, e, Vec3{0, -1, 0}, n));
}

TEST_CASE("tangent corners: the paraboloid patch under the flat triangle's x-edge is refused") {
  // Its corner tangents (1/2, -1/2, 0) and (1/2, -1/12, 0) leave the origin at -45 and -9.5
  // degrees, inside the 60 degrees below the flat triangle's boundary edge along +x.
  const auto nets = patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/unsupported/tangent_vertex.bv")));
  const auto found = contacts(nets);
  REQUIRE(found.size() == 1);
  CHECK(found[0].patch == 0);
  CHECK(found[0].boundary_edge == 0);
  CHECK(found[0].other == 1);
  CHECK(found[0].corner == Vec3{0, 0, 0});
  // In the other order the paraboloid patch is A: its boundary edge 2, leaving the origin at
  // -9.5 degrees, has the flat triangle's x-edge (0 degrees) 9.5 degrees away on its far side.
  // One contact per pair is reported.
  const auto swapped = contacts({nets[1], nets[0]});
  REQUIRE(swapped.size() == 1);
  CHECK(swapped[0].patch == 0);
  CHECK(swapped[0].boundary_edge == 2);
  CHECK(swapped[0].other == 1);
}

TEST_CASE("tangent corners: a smooth open fan at a boundary corner") {
  // Three paraboloid patches around the origin, consecutive ones sharing an edge; the first
  // and the last share only the corner and are tangent there.
  const Point2 o{0, 0};
  SUBCASE("a 270 degree corner: the gap beyond each boundary edge is 90 degrees, out of reach") {
    const std::vector<BezierTriangle> fan{quadratic_patch(o, {1, 0}, {0, 1}, 0, 10),
                                          quadratic_patch(o, {0, 1}, {-1, 0}, 0, 10),
                                          quadratic_patch(o, {-1, 0}, {0, -1}, 0, 10)};
    CHECK(contacts(fan).empty());
  }
  SUBCASE("a 333.4 degree corner: the last patch, at -26.6 degrees, is in reach of the first's edge") {
    const std::vector<BezierTriangle> fan{quadratic_patch(o, {1, 0}, {-1, 2}, 0, 10),
                                          quadratic_patch(o, {-1, 2}, {-1, -2}, 0, 10),
                                          quadratic_patch(o, {-1, -2}, {2, -1}, 0, 10)};
    const auto found = contacts(fan);
    REQUIRE(found.size() == 1);
    CHECK(found[0].patch == 0);
    CHECK(found[0].boundary_edge == 0);
    CHECK(found[0].other == 2);
  }
}

TEST_CASE("tangent corners: what is not refused") {
  const BezierTriangle flat = flat_unit_triangle();
  const Point2 o{0, 0};
  SUBCASE("tangent, but beyond reach: at -76 and -63.4 degrees (tan 63.4 = 2 > sqrt 3)") {
    const auto nets = patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/tangent_vertex_beyond.bv")));
    CHECK(nets[1] == quadratic_patch(o, {1, -4}, {1, -2}, 0, 10));
    CHECK(contacts(nets).empty());
  }
  SUBCASE("in reach but transversal: z = x/5 + paraboloid has normal (-1/5, 0, 1) at 0") {
    CHECK(contacts({flat, quadratic_patch(o, {1, -1}, {1, rational(-1, 6)}, rational(1, 5), 10)}).empty());
  }
  SUBCASE("in reach, tangent, both planar: the edges lie in the base plane, Algorithm 4 sees them") {
    CHECK(contacts({flat, quadratic_patch(o, {1, -1}, {1, rational(-1, 6)}, 0, 0)}).empty());
  }
}
