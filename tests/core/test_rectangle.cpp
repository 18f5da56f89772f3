// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/core_generators.h"
#include "reference/core/rectangle.h"

using namespace bzg;

TEST_CASE("a bilinear rectangle becomes two quadratic triangles") {
  // T(u, v) = (u, v, u v): the hyperbolic paraboloid over the unit square.
  const BezierRectangle r{1, 1, {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(1, 1, 1)}};
  const auto t = rectangle_to_triangles(r);
  CHECK(t[0].degree() == 2);
  CHECK(t[0].corners() == std::array<Vec3, 3>{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
  CHECK(t[1].corners() == std::array<Vec3, 3>{Vec3(1, 1, 1), Vec3(0, 1, 0), Vec3(1, 0, 0)});
  // The diagonal T(1-s, s) = (1-s, s, s(1-s)) has Bezier points (1,0,0), (1/2,1/2,1/2), (0,1,0).
  CHECK(t[0].at(1, 1) == Vec3(rational(1, 2), rational(1, 2), rational(1, 2)));
  CHECK(evaluate(t[0], ParamPoint{rational(1, 3), rational(1, 3)}) ==
        Vec3(rational(1, 3), rational(1, 3), rational(1, 9)));
}

TEST_CASE("rectangle to triangles equals the tensor patch on each half") {
  CHECK(rc::check("P1(u,v) = T(u,v) and P2(u,v) = T(1-u,1-v) on u + v <= 1",
                  [](const BezierRectangle& r, const ParamPoint& x) {
                    const auto t = rectangle_to_triangles(r);
                    RC_ASSERT(t[0].degree() == r.degree_u + r.degree_v);
                    RC_ASSERT(evaluate(t[0], x) == evaluate(r, x.u, x.v));
                    RC_ASSERT(evaluate(t[1], x) == evaluate(r, 1 - x.u, 1 - x.v));
                  }));
}

TEST_CASE("the two triangles share the diagonal exactly and keep the orientation") {
  CHECK(rc::check("edge 1 of P1 is edge 1 of P2 reversed", [](const BezierRectangle& r) {
    const auto t = rectangle_to_triangles(r);
    auto a = edge_control_points(t[0], 1);
    const auto b = edge_control_points(t[1], 1);
    std::reverse(a.begin(), a.end());
    RC_ASSERT(a == b);
  }));
}
