// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of invalid inputs for `bzg validate` (Sec. 3.2): pairs of patches that
// touch tangentially at exactly one known interior point; a patch that passes through itself.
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

// A regular cubic patch swept from a symmetric plane cubic, c0 = (0, 0), c1 = (a, h),
// c2 = (1 - a, h), c3 = (1, 0) in (x, z), along y by v (and a little by u: y = w v + s u).
// By symmetry x(t) + x(1 - t) = 1 and z(t) = z(1 - t), so x(t) - 1/2 = (t - 1/2) q(t) with q
// symmetric about 1/2; a = 1 is a cusp. Crossing (a > 1, a loop): x(t1) = 1/2 fixes
// a = (1/2 - 3 (1 - t1) t1^2 - t1^3) / (3 t1 (1 - t1) (1 - 2 t1)) (x is linear in a) for a
// general rational t1 in [1/10, 7/20]; unperturbed (s = e = 0) the patch meets itself at
// (t1, v) and (1 - t1, v), 0 <= v <= t1, transversally (the tangents C'(t1), C'(1 - t1) are
// not parallel), so small perturbations (z += e u v, s != 0) keep a crossing, now generically
// at irrational parameters. Injective (a < 1, no loop, z unperturbed): (x, z) = C(u) fixes u,
// then y fixes v. Rotated and moved.
struct SweptCubic {
  BezierTriangle net;
  bool crossing = false;
  Scalar t1;  // crossing, unperturbed: the crossing parameters u = t1 and u = 1 - t1
};

inline std::ostream& operator<<(std::ostream& os, const SweptCubic& s) {
  return os << "net = " << s.net << "\ncrossing " << s.crossing << ", t1 = " << s.t1 << '\n';
}

inline rc::Gen<SweptCubic> swept_cubic(bool crossing, bool perturbed) {
  return rc::gen::exec([=] {
    const long m = *rc::gen::inRange(20, 400);
    const Scalar t1 = rational(*rc::gen::inRange(m / 10 + 1, 7 * m / 20), m);
    const Scalar a = crossing ? (rational(1, 2) - 3 * (1 - t1) * t1 * t1 - t1 * t1 * t1) /
                                    (3 * t1 * (1 - t1) * (1 - 2 * t1))
                              : rational(*rc::gen::inRange(-m / 2, 3 * m / 4), m);
    const Scalar h = rational(*rc::gen::inRange(1, 33), 16);
    const Scalar width = rational(*rc::gen::inRange(1, 17), 8);
    const Scalar s = perturbed ? width * rational(*rc::gen::inRange(-2, 3), 64) : Scalar(0);
    const Scalar e = perturbed && crossing ? h * rational(*rc::gen::inRange(-2, 3), 32) : Scalar(0);
    const std::array<std::pair<Scalar, Scalar>, 4> c{std::pair{Scalar(0), Scalar(0)},
                                                     std::pair{a, h}, std::pair{1 - a, h},
                                                     std::pair{Scalar(1), Scalar(0)}};
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4));
    const Vec3 shift = *small_vec3();
    SweptCubic out{BezierTriangle::filled(3, Vec3{}), crossing, t1};
    for_each_triangle_index(3, [&](int i, int j) {
      const auto& [x, z] = c[static_cast<std::size_t>(i)];
      // Bernstein coefficients of u, v and u v at degree 3: i/3, j/3, i j / 6 (blossom).
      const Vec3 local(x, width * rational(j, 3) + s * rational(i, 3), z + e * rational(i * j, 6));
      out.net.at(i, j) = gen::apply(rot, local) + shift;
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
