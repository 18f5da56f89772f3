// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of straight tetrahedra and of pairs of them for the contact test of
// Sec. 4.6 (reference/elements/tet_contact.h). Corners lie on a lattice (1/den) Z^3: the
// coarse lattice (den 1, coordinates in [-2, 2]) makes coplanar and collinear corners, corners
// on edges and facets of the other tetrahedron, and equal coordinates frequent on purpose; the
// fine one (den 16) makes slivers. The second tetrahedron shares 0-4 corners with the first,
// and its other corners are random, point-mirrored through the shared part, scaled copies
// of the first's, or in the plane of a facet of the first through the shared corners, so every
// branch of the fast path runs. The pair is then moved by one exact rational rotation (Cayley
// transform) and translation, and the corners of each are shuffled. Every tetrahedron is
// non-degenerate by construction (make_nondegenerate), never discarded.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "generators/guard_generators.h"
#include "reference/elements/tet_disjoint.h"

namespace bzg::gen {

struct TetPair {
  StraightTet a, b;
  std::string mode;  // how b's free corners were made: random, mirror, scaled
};

inline std::ostream& operator<<(std::ostream& os, const StraightTet& t) {
  return os << "[" << t[0] << ", " << t[1] << ", " << t[2] << ", " << t[3] << "]";
}

inline std::ostream& operator<<(std::ostream& os, const TetPair& p) {
  return os << "a = " << p.a << ", b = " << p.b << " (" << p.mode << ")";
}

inline Scalar orient(const StraightTet& t) {
  return det(t[1] - t[0], t[2] - t[0], t[3] - t[0]);
}

// Moves corners first, first + 1, ... 3 (never the ones before) by lattice steps `step` along
// a coordinate axis until the tetrahedron has non-zero volume. Precondition: corners
// 0 .. first - 1 are affinely independent.
inline void make_nondegenerate(StraightTet& t, std::size_t first, const Scalar& step) {
  const std::array<Vec3, 3> axes{Vec3(step, 0, 0), Vec3(0, step, 0), Vec3(0, 0, step)};
  if (first <= 1 && t[1] == t[0]) t[1] += axes[0];
  if (first <= 2 && cross(t[1] - t[0], t[2] - t[0]) == Vec3{}) {
    // Some axis is not parallel to t1 - t0; adding it makes the cross product non-zero.
    for (const Vec3& e : axes)
      if (cross(t[1] - t[0], e) != Vec3{}) {
        t[2] += e;
        break;
      }
  }
  if (first <= 3 && orient(t) == 0) {
    // n = (t1 - t0) x (t2 - t0) is non-zero; some axis e has n.e != 0.
    const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
    for (const Vec3& e : axes)
      if (dot(n, e) != 0) {
        t[3] += e;
        break;
      }
  }
}

inline rc::Gen<Vec3> lattice_point(int range, int den) {
  return rc::gen::exec([=] {
    const auto c = [&] { return rational(*rc::gen::inRange(-range, range + 1), den); };
    const Scalar x = c(), y = c(), z = c();
    return Vec3(x, y, z);
  });
}

inline rc::Gen<StraightTet> lattice_tet(int range, int den) {
  return rc::gen::exec([=] {
    StraightTet t;
    for (Vec3& p : t) p = *lattice_point(range, den);
    make_nondegenerate(t, 0, rational(1, den));
    return t;
  });
}

inline StraightTet moved(const StraightTet& t, const std::array<Vec3, 3>& rot, const Vec3& shift) {
  StraightTet out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = apply(rot, t[i]) + shift;
  return out;
}

inline rc::Gen<std::array<Vec3, 3>> cayley_rotation() {
  return rc::gen::exec([] {
    const auto p = [] { return rational(*rc::gen::inRange(-4, 5), *rc::gen::inRange(1, 5)); };
    const Scalar a = p(), b = p(), c = p();
    return rational_rotation(a, b, c);
  });
}

// The corners in one of the 24 orders.
inline rc::Gen<StraightTet> shuffled(const StraightTet& t) {
  return rc::gen::map(rc::gen::inRange(0, 24), [t](int r) {
    std::array<std::size_t, 4> perm{0, 1, 2, 3};
    for (int i = 0; i < r; ++i) std::next_permutation(perm.begin(), perm.end());
    StraightTet out;
    for (std::size_t i = 0; i < 4; ++i) out[i] = t[perm[i]];
    return out;
  });
}

// A point pa0 + l (pa1 - pa0) + m (pa2 - pa0), |l|, |m| <= 2 integers, in the plane of the
// facet (pa0, pa1, pa2), which holds the corners b shares with pa; off it, m' (pa3 - pa0)
// added with m' in {-1, 1} (mostly the other side).
inline Vec3 in_facet_plane(const StraightTet& pa, bool off) {
  const auto c = [] { return Scalar(*rc::gen::inRange(-2, 3)); };
  const Scalar l = c(), m = c();
  Vec3 p = pa[0] + l * (pa[1] - pa[0]) + m * (pa[2] - pa[0]);
  if (off) p += Scalar(*rc::gen::elementOf(std::vector<int>{-1, -1, 1})) * (pa[3] - pa[0]);
  return p;
}

// With no shared corner, the centre that b is mirrored through or scaled about: a's
// centroid (b overlaps a), a point inside a facet or inside an edge of a (b touches a there,
// with no corner in common, when mirrored), or a point outside a.
inline rc::Gen<Vec3> no_corner_centre(const StraightTet& t) {
  return rc::gen::exec([t] {
    const int where = *rc::gen::inRange(0, 4);
    if (where == 0) return rational(1, 4) * (t[0] + t[1] + t[2] + t[3]);
    if (where == 1) return rational(1, 3) * (t[0] + t[1] + t[2]);
    if (where == 2) return rational(1, 3) * (t[0] + t[1] + t[1]);
    return Scalar(2) * t[0] - t[1];
  });
}

// b shares `k` corners of a (b's first k), the rest made by `mode`.
inline rc::Gen<TetPair> tet_pair() {
  return rc::gen::exec([] {
    const int den = *rc::gen::elementOf(std::vector<int>{1, 1, 2, 4, 16});
    const int range = (den == 1 ? 2 : 1) * den;
    const StraightTet a = *lattice_tet(range, den);
    const int k = *rc::gen::elementOf(std::vector<int>{0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 4});
    const StraightTet pa = *shuffled(a);
    StraightTet b;
    Vec3 centre;  // the centroid of the shared corners, or no_corner_centre
    for (std::size_t i = 0; i < static_cast<std::size_t>(k); ++i) {
      b[i] = pa[i];
      centre += pa[i];
    }
    if (k > 0) centre = rational(1, k) * centre;
    if (k == 0) centre = *no_corner_centre(pa);
    const std::string mode =
        *rc::gen::elementOf(std::vector<std::string>{"random", "mirror", "scaled", "coplanar"});
    const Scalar lambda = *rc::gen::elementOf(
        std::vector<Scalar>{rational(1, 2), Scalar(2), rational(-1, 2), Scalar(-2)});
    for (std::size_t i = static_cast<std::size_t>(k); i < 4; ++i) {
      if (mode == "random") b[i] = *lattice_point(range, den);
      if (mode == "mirror") b[i] = Scalar(2) * centre - pa[i];
      if (mode == "scaled") b[i] = centre + lambda * (pa[i] - centre);
      if (mode == "coplanar") b[i] = in_facet_plane(pa, i == 3);
      if (k == 0 && *rc::gen::inRange(0, 2) == 0) b[i] += Vec3(rational(range, den), 0, 0);
    }
    make_nondegenerate(b, static_cast<std::size_t>(k), rational(1, den));
    const auto rot = *rc::gen::elementOf(std::vector<std::array<Vec3, 3>>{
        {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}, *cayley_rotation()});
    const Vec3 shift = *small_vec3();
    return TetPair{*shuffled(moved(a, rot, shift)), *shuffled(moved(b, rot, shift)), mode};
  });
}

// b = 2p - a, the point mirror of a through p, where p is a corner of a (where = corner), the
// midpoint of an edge (edge-midpoint), another point inside an edge (edge-point), or a point
// inside a facet (facet-point); then both moved by one rigid motion and shuffled.
struct MirrorPair {
  TetPair pair;
  std::string where;
};

inline std::ostream& operator<<(std::ostream& os, const MirrorPair& m) {
  return os << m.pair << " mirrored through a " << m.where;
}

inline rc::Gen<MirrorPair> mirror_pair() {
  return rc::gen::exec([] {
    const int den = *rc::gen::elementOf(std::vector<int>{1, 2, 16});
    const StraightTet a = *shuffled(*lattice_tet((den == 1 ? 2 : 1) * den, den));
    const std::string where = *rc::gen::elementOf(
        std::vector<std::string>{"corner", "edge-midpoint", "edge-point", "facet-point"});
    // Barycentric weights of p on a[0], a[1], a[2]: positive where p is inside the face.
    const long w1 = *rc::gen::inRange(1, 8), w2 = *rc::gen::inRange(1, 8);
    Vec3 p = a[0];
    if (where == "edge-midpoint") p = rational(1, 2) * (a[0] + a[1]);
    if (where == "edge-point")
      p = rational(1, 2 * w1 + 1) * (Scalar(w1) * a[0] + Scalar(w1 + 1) * a[1]);
    if (where == "facet-point")
      p = rational(1, 1 + w1 + w2) * (a[0] + Scalar(w1) * a[1] + Scalar(w2) * a[2]);
    StraightTet b;
    for (std::size_t i = 0; i < 4; ++i) b[i] = Scalar(2) * p - a[i];
    const auto rot = *cayley_rotation();
    const Vec3 shift = *small_vec3();
    return MirrorPair{
        TetPair{*shuffled(moved(a, rot, shift)), *shuffled(moved(b, rot, shift)), "mirror"}, where};
  });
}

}  // namespace bzg::gen

namespace rc {

template <>
struct Arbitrary<bzg::gen::TetPair> {
  static Gen<bzg::gen::TetPair> arbitrary() { return bzg::gen::tet_pair(); }
};

template <>
struct Arbitrary<bzg::gen::MirrorPair> {
  static Gen<bzg::gen::MirrorPair> arbitrary() { return bzg::gen::mirror_pair(); }
};

}  // namespace rc
