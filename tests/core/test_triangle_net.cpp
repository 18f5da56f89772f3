// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <set>

#include "generators/core_generators.h"
#include "reference/core/bezier_triangle.h"

using namespace bzg;

namespace {

// d/dt P(x + t d) at t = 0, computed without derivative nets: P(x + t d) is a polynomial of
// degree n in t, so Lagrange interpolation through t = 0, 1/(n+1), ..., n/(n+1) is exact and
// its derivative at 0 is sum_k P(x + t_k d) L_k'(0).
Vec3 directional_derivative(const BezierTriangle& p, const ParamPoint& x, const ParamPoint& d) {
  const int n = p.degree();
  std::vector<Scalar> t;
  for (int k = 0; k <= n; ++k) t.push_back(rational(k, n + 1));
  Vec3 out;
  for (int k = 0; k <= n; ++k) {
    Scalar lk_prime_at_0 = 0;  // derivative at 0 of prod_{m != k} (s - t_m) / (t_k - t_m)
    for (int a = 0; a <= n; ++a) {
      if (a == k) continue;
      Scalar term = 1 / (t[k] - t[a]);
      for (int m = 0; m <= n; ++m)
        if (m != k && m != a) term *= (0 - t[m]) / (t[k] - t[m]);
      lk_prime_at_0 += term;
    }
    const ParamPoint xk{x.u + t[k] * d.u, x.v + t[k] * d.v};
    out += lk_prime_at_0 * evaluate(p, xk);
  }
  return out;
}

Vec3 curve_point(std::vector<Vec3> pts, const Scalar& t) {
  for (std::size_t s = pts.size() - 1; s > 0; --s)
    for (std::size_t i = 0; i < s; ++i) pts[i] = (1 - t) * pts[i] + t * pts[i + 1];
  return pts[0];
}

}  // namespace

TEST_CASE("storage order enumerates every multi-index once, in order") {
  for (int n = 0; n <= 8; ++n) {
    std::size_t expected = 0;
    for_each_triangle_index(n, [&](int i, int j) { CHECK(triangle_index(n, i, j) == expected++); });
    CHECK(expected == triangle_size(n));
  }
}

TEST_CASE("a linear triangle is the affine map of its corners") {
  const BezierTriangle p(1, {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 4, 1)});
  CHECK(evaluate(p, ParamPoint{rational(1, 2), rational(1, 4)}) == Vec3(1, 1, rational(1, 4)));
  CHECK(blue_vectors(p).points() == std::vector<Vec3>{Vec3(2, 0, 0)});
  CHECK(red_vectors(p).points() == std::vector<Vec3>{Vec3(0, 4, 1)});
}

TEST_CASE("the net has the size its degree needs") {
  CHECK_THROWS_AS(BezierTriangle(2, std::vector<Vec3>(5)), std::invalid_argument);
  CHECK_NOTHROW(BezierTriangle(2, std::vector<Vec3>(6)));
}

TEST_CASE("evaluation interpolates the corners") {
  CHECK(rc::check("P(0,0) = p_00, P(1,0) = p_n0, P(0,1) = p_0n", [](const BezierTriangle& p) {
    const int n = p.degree();
    RC_ASSERT(evaluate(p, ParamPoint{0, 0}) == p.at(0, 0));
    RC_ASSERT(evaluate(p, ParamPoint{1, 0}) == p.at(n, 0));
    RC_ASSERT(evaluate(p, ParamPoint{0, 1}) == p.at(0, n));
  }));
}

TEST_CASE("degree elevation leaves the surface unchanged") {
  CHECK(rc::check("elevate(P)(x) = P(x)", [](const BezierTriangle& p, const ParamPoint& x) {
    const BezierTriangle q = elevate(p);
    RC_ASSERT(q.degree() == p.degree() + 1);
    RC_ASSERT(evaluate(q, x) == evaluate(p, x));
  }));
}

TEST_CASE("index rotation leaves the surface unchanged and has order 3") {
  CHECK(rc::check("rotate(P)(u,v) = P(1-u-v, u); rotate^3 = id",
                  [](const BezierTriangle& p, const ParamPoint& x) {
                    const BezierTriangle r = rotate(p);
                    RC_ASSERT(evaluate(r, x) == evaluate(p, ParamPoint{1 - x.u - x.v, x.u}));
                    RC_ASSERT(rotate(rotate(r)) == p);
                    RC_ASSERT(r.corners()[0] == p.corners()[1]);
                  }));
}

TEST_CASE("reversal swaps u and v and flips the normal") {
  CHECK(rc::check("reverse(P)(u,v) = P(v,u); reverse^2 = id; normal negated",
                  [](const BezierTriangle& p, const ParamPoint& x) {
                    const BezierTriangle r = reverse(p);
                    RC_ASSERT(evaluate(r, x) == evaluate(p, ParamPoint{x.v, x.u}));
                    RC_ASSERT(reverse(r) == p);
                    const Vec3 n_p = cross(evaluate(partial_u(p), x), evaluate(partial_v(p), x));
                    const ParamPoint y{x.v, x.u};
                    const Vec3 n_r = cross(evaluate(partial_u(r), y), evaluate(partial_v(r), y));
                    RC_ASSERT(n_r == -n_p);
                  }));
}

TEST_CASE("partial derivatives from the blue and red vectors are exact") {
  CHECK(rc::check("partial_u, partial_v agree with exact interpolation of P along u and v",
                  [](const BezierTriangle& p, const ParamPoint& x) {
                    RC_ASSERT(evaluate(partial_u(p), x) ==
                              directional_derivative(p, x, ParamPoint{1, 0}));
                    RC_ASSERT(evaluate(partial_v(p), x) ==
                              directional_derivative(p, x, ParamPoint{0, 1}));
                  }));
}

TEST_CASE("edge control points run from corner e to corner e + 1") {
  CHECK(rc::check("edges are the restrictions of P to the sides", [](const BezierTriangle& p) {
    const auto c = p.corners();
    const Scalar t = *rc::gen::map(gen::param_point(), [](const ParamPoint& x) { return x.u; });
    const ParamPoint side[3] = {{t, 0}, {1 - t, t}, {0, 1 - t}};
    for (int e = 0; e < 3; ++e) {
      const auto pts = edge_control_points(p, e);
      RC_ASSERT(pts.size() == static_cast<std::size_t>(p.degree() + 1));
      RC_ASSERT(pts.front() == c[static_cast<std::size_t>(e)]);
      RC_ASSERT(pts.back() == c[static_cast<std::size_t>((e + 1) % 3)]);
      RC_ASSERT(curve_point(pts, t) == evaluate(p, side[e]));
    }
  }));
}
