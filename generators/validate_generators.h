// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of invalid inputs for `bzg validate` (Sec. 3.2): pairs of patches that
// touch tangentially at exactly one known interior point; a patch that passes through itself.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "generators/guard_generators.h"
#include "reference/core/subdivision.h"

namespace bzg::gen {

// q lies on one side of p and meets it only at p(contact) = q(contact_q), tangentially.
struct TouchingPair {
  BezierTriangle p, q;
  ParamPoint contact;    // in p's domain
  ParamPoint contact_q;  // in q's domain
  bool hard = false;     // contact parameters with large denominators (about 2^17)
  Vec3 up;               // the unit direction in which q lies above p (the rotated z axis)
};

inline std::ostream& operator<<(std::ostream& os, const TouchingPair& t) {
  return os << "p = " << t.p << "\nq = " << t.q << "\ncontact " << t.contact << " on p, "
            << t.contact_q << " on q" << (t.hard ? " (hard)" : "") << '\n';
}

// A rational in [lo, hi) with a random denominator in [min_den, max_den]: general, not a
// lattice value.
inline rc::Gen<Scalar> rational_in(const Scalar& lo, const Scalar& hi, long min_den, long max_den) {
  return rc::gen::exec([=] {
    const long m = *rc::gen::inRange(min_den, max_den + 1);
    // lo m and hi m are exact in doubles for the dyadic bounds used here.
    const long first = static_cast<long>(std::ceil(lo.get_d() * static_cast<double>(m)));
    const long last = static_cast<long>(std::ceil(hi.get_d() * static_cast<double>(m))) - 1;
    const long k = *rc::gen::inRange(first, std::max(first, last) + 1);
    return rational(k, m);
  });
}

// p is a graph z = f(u, v) over the lattice triangle x = u, y = v. q is p reparametrized over
// a random triangle T of p's parameter plane around p's contact point x0 (the blossom:
// restrict_to; exact, T may reach outside p's domain, where the same polynomial graph goes
// on), lifted by c ((u - s1)^2 + (v - t1)^2) in q's own parameters, which vanishes only at
// q's contact point y0 = (s1, t1), the local coordinates of x0 in T; its Bernstein
// coefficients of degree n come from the blossom: u^2 -> i(i-1) / (n(n-1)), u -> i / n.
// Where their (x, y) overlap, q lies strictly above p except at p(x0) = q(y0). x0 and y0 are
// drawn independently, general rationals (denominators 7..97), or, "hard", with denominators
// near 2^17 (their doubles need continued fractions to 10^-12). Both are moved by one
// rational rotation and translation.
inline rc::Gen<TouchingPair> touching_pair() {
  return rc::gen::exec([] {
    const int n = *rc::gen::inRange(2, 5);
    const bool hard = *rc::gen::weightedElement<bool>({{7, false}, {1, true}});
    const long min_den = hard ? (1L << 16) : 7, max_den = hard ? (1L << 17) : 97;
    const auto param = [&] {
      return *rational_in(rational(1, 8), rational(3, 8), min_den, max_den);
    };
    const ParamPoint x0{param(), param()};
    // q's contact in barycentric coordinates (l0, s1, t1), all in [1/8, 3/8] and up (l0).
    const ParamPoint y0{param(), param()};
    const Scalar l0 = 1 - y0.u - y0.v;
    // T = (T0, T1, T2) with T1 = x0 + a1 / 2, T2 = x0 + a2 / 2, and T0 so that
    // x0 = l0 T0 + s1 T1 + t1 T2; a1 = (1, k1/4), a2 = (k2/4, 1) with |k1|, |k2| <= 3 are never
    // parallel, so T is not degenerate.
    const Scalar k1 = rational(*rc::gen::inRange(-3, 4), 4),
                 k2 = rational(*rc::gen::inRange(-3, 4), 4);
    const ParamPoint t1{x0.u + rational(1, 2), x0.v + k1 / 2};
    const ParamPoint t2{x0.u + k2 / 2, x0.v + rational(1, 2)};
    const ParamPoint t0{(x0.u - y0.u * t1.u - y0.v * t2.u) / l0,
                        (x0.v - y0.u * t1.v - y0.v * t2.v) / l0};
    const Scalar c = *rc::gen::elementOf(std::vector<Scalar>{rational(1, 4), Scalar(1), Scalar(3)});
    const Scalar bump = *rc::gen::elementOf(std::vector<Scalar>{rational(1, 16), rational(1, 4)});
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4),
                                       rational(*rc::gen::inRange(-4, 5), 4));
    const Vec3 shift = *small_vec3();
    auto local = BezierTriangle::filled(n, Vec3{});
    for_each_triangle_index(n, [&](int i, int j) {
      local.at(i, j) =
          Vec3(rational(i, n), rational(j, n), bump * rational(*rc::gen::inRange(-16, 17), 16));
    });
    BezierTriangle q = restrict_to(whole_patch(0, local), ParamTriangle{t0, t1, t2}).net;
    const Scalar s1 = y0.u, tt = y0.v;
    for_each_triangle_index(n, [&](int i, int j) {
      q.at(i, j).z += c * (rational(i * (i - 1) + j * (j - 1), n * (n - 1)) -
                           2 * s1 * rational(i, n) - 2 * tt * rational(j, n) + s1 * s1 + tt * tt);
    });
    TouchingPair out{local, q, x0, y0, hard, gen::apply(rot, Vec3(0, 0, 1))};
    for (BezierTriangle* t : {&out.p, &out.q})
      for_each_triangle_index(
          n, [&](int i, int j) { t->at(i, j) = gen::apply(rot, t->at(i, j)) + shift; });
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
