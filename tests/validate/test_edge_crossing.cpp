// SPDX-License-Identifier: AGPL-3.0-or-later
// Crossing proofs for boundary edges in one plane (edge_crossing.h): proven where two curves
// cross transversally, never where they do not meet or do not share a plane.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/guard_generators.h"
#include "reference/validate/edge_crossing.h"

using namespace bzg;

namespace {

Scalar distance1(const Vec3& a, const Vec3& b) {
  return abs(a.x - b.x) + abs(a.y - b.y) + abs(a.z - b.z);
}

Vec3 at(const std::vector<Vec3>& c, const Scalar& w) {
  return sub_curve(c, w, w).front();
}

}  // namespace

TEST_CASE("sub-curves: the end points are the curve's points") {
  const std::vector<Vec3> c{Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 0, 1)};
  const auto s = sub_curve(c, rational(1, 4), rational(3, 4));
  // c(t) = (1-t)^2 c0 + 2t(1-t) c1 + t^2 c2.
  const auto point = [&](const Scalar& t) {
    return (1 - t) * (1 - t) * c[0] + 2 * t * (1 - t) * c[1] + t * t * c[2];
  };
  CHECK(s.front() == point(rational(1, 4)));
  CHECK(s.back() == point(rational(3, 4)));
}

TEST_CASE("a line and a parabola in the plane z = 1 cross: proven, near (3/4, 3/4, 1)") {
  // The arc is (2t - t^2, 1 - t^2): on the line y = x at t = 1/2.
  const std::vector<Vec3> line{Vec3(0, 0, 1), Vec3(rational(1, 2), rational(1, 2), 1),
                               Vec3(1, 1, 1)};
  const std::vector<Vec3> arc{Vec3(0, 1, 1), Vec3(1, 1, 1), Vec3(1, 0, 1)};
  const auto w = prove_edge_crossing(line, arc, 0.3, 0.3);
  REQUIRE(w.has_value());
  CHECK(distance1(w->near, Vec3(rational(3, 4), rational(3, 4), 1)) < rational(1, 1 << 20));
  CHECK(abs(w->w2 - rational(1, 2)) < w->radius);
}

TEST_CASE("no proof for curves that do not meet, or do not share a plane") {
  const std::vector<Vec3> line{Vec3(0, 0, 0), Vec3(1, 0, 0)};
  CHECK_FALSE(prove_edge_crossing(line, {Vec3(0, 1, 0), Vec3(1, 2, 0)}, 0.5, 0.5).has_value());
  // Skew lines: their projections cross, the lines do not.
  CHECK_FALSE(
      prove_edge_crossing(line, {Vec3(rational(1, 2), -1, 1), Vec3(rational(1, 2), 1, 1)}, 0.5, 0.5)
          .has_value());
}

TEST_CASE("two bumpy curves through each other in a random plane: crossing proven") {
  CHECK(rc::check("c1 ~ the x-axis, c2 ~ the y-axis, rotated and moved", [] {
    const int n = *rc::gen::inRange(1, 5);
    const auto rot = gen::rational_rotation(rational(*rc::gen::inRange(-4, 5), 4),
                                            rational(*rc::gen::inRange(-4, 5), 4),
                                            rational(*rc::gen::inRange(-4, 5), 4));
    const Vec3 shift = *gen::small_vec3();
    std::vector<Vec3> c1, c2;
    for (int k = 0; k <= n; ++k) {
      const Scalar t = rational(2 * k - n, n);  // -1 .. 1
      const Scalar b1 = rational(*rc::gen::inRange(-4, 5), 32),
                   b2 = rational(*rc::gen::inRange(-4, 5), 32);
      c1.push_back(gen::apply(rot, Vec3(t, b1, 0)) + shift);
      c2.push_back(gen::apply(rot, Vec3(b2, t, 0)) + shift);
    }
    RC_LOG() << "n = " << n << ", c1 from " << c1.front() << ", c2 from " << c2.front() << "\n";
    const auto w = prove_edge_crossing(c1, c2, 0.5, 0.5);
    RC_ASSERT(w.has_value());
    const Scalar gap =
        distance1(at(c1, w->w1), at(c2, w->w2));  // a value: RC_ASSERT keeps references
    RC_ASSERT(gap < rational(1, 1 << 16));
  }));
}
