// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/core_generators.h"
#include "reference/core/bezier_tet.h"

using namespace bzg;

namespace {

// The degree-n control net of the affine map x -> o + A x (columns a0, a1, a2): p_ijk is the
// image of the lattice point (i, j, k) / n.
BezierTet affine_tet(int n, const Vec3& o, const std::array<Vec3, 3>& a) {
  auto h = BezierTet::filled(n, Vec3{});
  for_each_tet_index(n, [&](int i, int j, int k) {
    h.at(i, j, k) = o + rational(i, n) * a[0] + rational(j, n) * a[1] + rational(k, n) * a[2];
  });
  return h;
}

}  // namespace

TEST_CASE("storage order enumerates every tetrahedral multi-index once, in order") {
  for (int n = 0; n <= 7; ++n) {
    std::size_t expected = 0;
    for_each_tet_index(n, [&](int i, int j, int k) { CHECK(tet_index(n, i, j, k) == expected++); });
    CHECK(expected == tet_size(n));
  }
}

TEST_CASE("an affine tetrahedron of any degree has constant Jacobian") {
  CHECK(rc::check("blue/red/green vectors are A's columns / n and det J = det A",
                  [] {
                    const int n = *rc::gen::inRange(1, 6);
                    const Vec3 o = *gen::small_vec3();
                    const std::array<Vec3, 3> a{*gen::small_vec3(), *gen::small_vec3(),
                                                *gen::small_vec3()};
                    const BezierTet h = affine_tet(n, o, a);
                    const std::array<TetNet<Vec3>, 3> vectors{blue_vectors(h), red_vectors(h),
                                                              green_vectors(h)};
                    for (std::size_t c = 0; c < 3; ++c)
                      for (const Vec3& d : vectors[c].points()) RC_ASSERT(d == rational(1, n) * a[c]);
                    const ParamPoint x = *gen::param_point();
                    const Scalar w = (1 - x.u - x.v) / 2;
                    RC_ASSERT(evaluate(h, x.u, x.v, w) == o + x.u * a[0] + x.v * a[1] + w * a[2]);
                    RC_ASSERT(jacobian_determinant(h, x.u, x.v, w) == det(a[0], a[1], a[2]));
                  }));
}

TEST_CASE("the base of a tetrahedron is its facet w = 0") {
  CHECK(rc::check("base(H)(u, v) = H(u, v, 0)", [] {
    const BezierTet h = *gen::bezier_tet(1, 4);
    const ParamPoint x = *gen::param_point();
    const BezierTriangle b = base(h);
    RC_ASSERT(b.degree() == h.degree());
    RC_ASSERT(evaluate(b, x) == evaluate(h, x.u, x.v, Scalar(0)));
  }));
}

TEST_CASE("a hand-computed quadratic tetrahedron") {
  // Unit tet with the edge midpoint p_100 lifted along z: H(u,v,w) gains 2 u l (0, 0, 1) with
  // l = 1 - u - v - w, so det J = 1 + d/dw of that z-term = 1 - 2u. It vanishes at u = 1/2.
  BezierTet h = affine_tet(2, Vec3(0, 0, 0), {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});
  h.at(1, 0, 0) = Vec3(rational(1, 2), 0, 1);
  CHECK(jacobian_determinant(h, 0, 0, 0) == 1);
  CHECK(jacobian_determinant(h, rational(1, 2), 0, 0) == 0);
  CHECK(jacobian_determinant(h, 1, 0, 0) == -1);
}
