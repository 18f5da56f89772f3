// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of invalid inputs for `bzg validate` (Sec. 3.2): pairs of patches that
// touch tangentially at exactly one known interior point.
#pragma once

#include <rapidcheck.h>

#include <ostream>

#include "generators/guard_generators.h"

namespace bzg::gen {

// q lies on one side of p and meets it only at p(contact) = q(contact), tangentially.
struct TouchingPair {
  BezierTriangle p, q;
  ParamPoint contact;
};

inline std::ostream& operator<<(std::ostream& os, const TouchingPair& t) {
  return os << "p = " << t.p << "\nq = " << t.q << "\ncontact " << t.contact << '\n';
}

// p is a graph z = f(u, v) over the lattice triangle x = u, y = v; q is p lifted by
// c ((u - s0)^2 + (v - t0)^2), whose Bernstein coefficients of degree n come from the blossom:
// u^2 -> i(i-1) / (n(n-1)), u -> i / n. Both are moved by one rational rotation and
// translation, so they share their (x, y) map and meet only where the lift vanishes.
inline rc::Gen<TouchingPair> touching_pair() {
  return rc::gen::exec([] {
    const int n = *rc::gen::inRange(2, 5);
    const Scalar s0 = rational(*rc::gen::inRange(1, 4), 8),
                 t0 = rational(*rc::gen::inRange(1, 4), 8);
    const Scalar c = *rc::gen::elementOf(std::vector<Scalar>{rational(1, 4), Scalar(1), Scalar(3)});
    const Scalar bump = *rc::gen::elementOf(std::vector<Scalar>{rational(1, 16), rational(1, 4)});
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4));
    const Vec3 shift = *small_vec3();
    TouchingPair out{BezierTriangle::filled(n, Vec3{}), BezierTriangle::filled(n, Vec3{}),
                     ParamPoint{s0, t0}};
    for_each_triangle_index(n, [&](int i, int j) {
      const Scalar z = bump * rational(*rc::gen::inRange(-16, 17), 16);
      const Scalar lift =
          c * (rational(i * (i - 1) + j * (j - 1), n * (n - 1)) - 2 * s0 * rational(i, n) -
               2 * t0 * rational(j, n) + s0 * s0 + t0 * t0);
      out.p.at(i, j) = gen::apply(rot, Vec3(rational(i, n), rational(j, n), z)) + shift;
      out.q.at(i, j) = gen::apply(rot, Vec3(rational(i, n), rational(j, n), z + lift)) + shift;
    });
    return out;
  });
}

}  // namespace bzg::gen

namespace rc {
template <>
struct Arbitrary<bzg::gen::TouchingPair> {
  static Gen<bzg::gen::TouchingPair> arbitrary() { return bzg::gen::touching_pair(); }
};
}  // namespace rc
