// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact Bezier triangle nets for the patch generators (header-only, bzg::generators): the
// control net of Def. 1 with mpq_class coordinates in BezierView's row-ascending order
// (p_00 .. p_n0, p_01 .., ..., p_0n: j outer, i inner), the order of a kind-3 .bv record and of
// bzg::RawPatch. Rigid motions with exact rational rotations (the Cayley transform) and the
// re-indexings that leave the surface unchanged. Needs only GMP's C++ interface.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <ostream>
#include <vector>

#include "certify/io/patch_file.h"
#include "generators/exact_random.h"

namespace bzg::patchgen {

using Point = RawPoint;

constexpr std::size_t net_size(int n) {
  return static_cast<std::size_t>((n + 1) * (n + 2) / 2);
}
constexpr std::size_t net_index(int n, int i, int j) {
  return static_cast<std::size_t>(j * (n + 1) - j * (j - 1) / 2 + i);
}

struct Triangle {
  int degree = 1;
  std::vector<Point> points;  // net_size(degree), row-ascending

  static Triangle filled(int n) {
    return Triangle{n, std::vector<Point>(net_size(n), Point{0, 0, 0})};
  }
  const Point& at(int i, int j) const { return points[net_index(degree, i, j)]; }
  Point& at(int i, int j) { return points[net_index(degree, i, j)]; }
  friend bool operator==(const Triangle&, const Triangle&) = default;
};

// f(i, j) for every i + j <= n, in storage order.
template <class F>
void for_each_index(int n, F&& f) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) f(i, j);
}

inline std::ostream& operator<<(std::ostream& os, const Triangle& t) {
  os << "Triangle(degree " << t.degree << ":";
  for (const Point& p : t.points) os << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return os << ')';
}

inline Point operator+(const Point& a, const Point& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Point operator-(const Point& a, const Point& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Point operator*(const mpq_class& s, const Point& a) {
  return {s * a[0], s * a[1], s * a[2]};
}

// The point of the flat triangle (c0, c1, c2) at barycentric (n - i - j, i, j) / n.
inline Point lattice_point(const std::array<Point, 3>& c, int n, int i, int j) {
  return rational(n - i - j, n) * c[0] + rational(i, n) * c[1] + rational(j, n) * c[2];
}

// The degree-n net of the flat triangle c0 (p_00), c1 (p_n0), c2 (p_0n).
inline Triangle flat_triangle(const std::array<Point, 3>& c, int n) {
  Triangle t = Triangle::filled(n);
  for_each_index(n, [&](int i, int j) { t.at(i, j) = lattice_point(c, n, i, j); });
  return t;
}

// Degree elevation by one (Farin): q_ijk = (i p_(i-1)jk + j p_i(j-1)k + k p_ij(k-1)) / (n+1).
inline Triangle elevated(const Triangle& t) {
  const int n = t.degree;
  Triangle e = Triangle::filled(n + 1);
  for_each_index(n + 1, [&](int i, int j) {
    const int k = n + 1 - i - j;
    Point q{0, 0, 0};
    if (i > 0) q = q + rational(i, n + 1) * t.at(i - 1, j);
    if (j > 0) q = q + rational(j, n + 1) * t.at(i, j - 1);
    if (k > 0) q = q + rational(k, n + 1) * t.at(i, j);
    e.at(i, j) = q;
  });
  return e;
}

inline Triangle elevated_to(Triangle t, int degree) {
  while (t.degree < degree) t = elevated(t);
  return t;
}

// The same surface with the barycentric indices (k, i, j) relabelled (i, j, k): corner c1
// becomes p_00. Three applications give the original net.
inline Triangle rotated_indices(const Triangle& t) {
  Triangle r = Triangle::filled(t.degree);
  for_each_index(t.degree, [&](int i, int j) { r.at(i, j) = t.at(t.degree - i - j, i); });
  return r;
}

// The same surface with i and j swapped: the opposite orientation (normal flipped).
inline Triangle reversed(const Triangle& t) {
  Triangle r = Triangle::filled(t.degree);
  for_each_index(t.degree, [&](int i, int j) { r.at(i, j) = t.at(j, i); });
  return r;
}

// Columns of the rotation R = (I - S)^-1 (I + S), S the skew matrix of (a, b, c): every
// rational (a, b, c) gives an exact rational rotation, and every rotation without the
// eigenvalue -1 arises (Cayley). With d = 1 + a^2 + b^2 + c^2 (the same closed form as
// generators/guard_generators.h).
inline std::array<Point, 3> cayley_rotation(const mpq_class& a, const mpq_class& b,
                                            const mpq_class& c) {
  const mpq_class d = 1 + a * a + b * b + c * c;
  return {Point{(1 + a * a - b * b - c * c) / d, 2 * (a * b + c) / d, 2 * (a * c - b) / d},
          Point{2 * (a * b - c) / d, (1 - a * a + b * b - c * c) / d, 2 * (b * c + a) / d},
          Point{2 * (a * c + b) / d, 2 * (b * c - a) / d, (1 - a * a - b * b + c * c) / d}};
}

// x -> scale R x + shift: a similarity, so regularity, guardability (Defs. 3-5: conditions on
// signs of dot products), injectivity and the angles between patches are all unchanged.
struct Motion {
  std::array<Point, 3> columns{Point{1, 0, 0}, Point{0, 1, 0}, Point{0, 0, 1}};
  mpq_class scale = 1;
  Point shift{0, 0, 0};

  Point apply(const Point& x) const {
    return scale * (x[0] * columns[0] + x[1] * columns[1] + x[2] * columns[2]) + shift;
  }
  Triangle apply(const Triangle& t) const {
    Triangle m = t;
    for (Point& p : m.points) p = apply(p);
    return m;
  }
};

// A random rotation (a, b, c with |a|, |b|, |c| <= 2, denominators up to 8: general angles,
// not only lattice ones), a scale in [1/4, 4] and a shift with |coordinates| <= max_shift.
template <Source S>
Motion random_motion(S& s, const mpq_class& max_shift) {
  Motion m;
  const mpq_class a = rational_within(s, 2, 8), b = rational_within(s, 2, 8),
                  c = rational_within(s, 2, 8);
  m.columns = cayley_rotation(a, b, c);
  m.scale = rational(s.in_range(1, 17), 4);
  for (auto& x : m.shift) x = rational_within(s, max_shift, 16);
  return m;
}

// The control point box, for placement and perturbation sizes.
struct Box {
  Point min, max;
  mpq_class size() const {  // the largest extent
    mpq_class e = 0;
    for (std::size_t k = 0; k < 3; ++k) e = max[k] - min[k] > e ? mpq_class(max[k] - min[k]) : e;
    return e;
  }
};

inline Box control_box(const std::vector<Triangle>& ts) {
  Box b{ts.front().points.front(), ts.front().points.front()};
  for (const Triangle& t : ts)
    for (const Point& p : t.points)
      for (std::size_t k = 0; k < 3; ++k) {
        if (p[k] < b.min[k]) b.min[k] = p[k];
        if (p[k] > b.max[k]) b.max[k] = p[k];
      }
  return b;
}

// As a record of a patch file (kind 3), so generated sets can go wherever a read file goes.
inline RawPatch to_raw_patch(const Triangle& t) {
  RawPatch r;
  r.kind = PatchKind::Triangle;
  r.degree_u = t.degree;
  r.degree_v = t.degree;
  r.points = t.points;
  return r;
}

}  // namespace bzg::patchgen
