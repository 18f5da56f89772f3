// SPDX-License-Identifier: AGPL-3.0-or-later
// Single Bezier triangles of degree 1-6 in five modes (header-only, bzg::generators), each
// built so that its mode holds by construction (the argument is written beside each family;
// tests/generators checks every claim with bzg's exact validator and guardability tests):
//
//   StronglyGuardable  Def. 5 (orthogonally guardable in two or more index rotations)
//   Guardable          Def. 3; about half of them are strongly guardable too
//   Regular            regular and injective (Sec. 3.2), guardable or not
//   NotGuardable       regular and injective, Def. 3 fails (degree >= 3)
//   Irregular          the normal vanishes on a known segment (degree >= 2), or, degree 1,
//                      collinear corners
//
// All are built in a local frame, then moved by a random exact similarity (Motion): a
// rational rotation, a scale, a shift. Nothing here discards: every draw is kept.
//
// Families (local frame):
//  graph    p_ij = (i/n + dx_ij, j/n + dy_ij, z_ij), corners exactly (0,0,0), (1,0,0), (0,1,0),
//           |dx|, |dy| <= eps. The base plane is z = 0, so Def. 4 depends only on the (x, y)
//           parts of the blue and red vectors, which are (1, 0)/n, (0, 1)/n in rotation 0 and
//           45-degree pairs in rotations 1 and 2, each moved by at most E = 2 eps n / n per
//           coordinate. All blue-red cross products of one rotation then have one sign, so
//           the two cones lie in an open half-plane and a line through 0 separates them: that
//           rotation is orthogonally guardable. Rotation 0: cross >= (1 - E)^2 - E^2 > 0 for
//           E < 1/2 (eps < 1/(4n)); rotations 1, 2: cross >= 1 - 3E - 2E^2 > 0 for E <= 1/4
//           (eps <= 1/(8n)). Rotation 0 also makes det of the (x, y) map positive (a sum of
//           these cross products with positive Bernstein weights), so the graph is regular
//           and injective, whatever the heights z_ij.
//  extruded p_ij = (c_i, 0) + (j/n) (w, H), H != 0, c_i the control points of a plane curve C
//           with hodograph d_i = c_(i+1) - c_i. P(u, v) = C(u) + v (w, H): P_u = C'(u) in the
//           plane z = 0, P_v = (w, H), so N = 0 exactly where C' = 0; z = v H fixes v and then
//           C(u) fixes u when C is injective.
//           forward: every d_i has x > 0 (and |y| up to 64 times x: turns of almost 180
//           degrees, so most are not orthogonally guardable in two rotations). C' has x > 0
//           (regular, injective); the plane normals (1, 0, t) with t > -w_x / H support and with t
//           < -w_x / H separate (Def. 3). u-turn (n >= 3): d_0 = (a, 0), d_(n-1) = -lambda d_0, the
//           inner d_i have y > 0. C'(u) has y > 0 on (0, 1) and is d_0, d_(n-1) != 0 at the ends:
//           regular; y grows, so C is injective. Two opposite blue vectors admit no supporting
//           plane: not guardable. cusp: d_(n-1) solves C'(u0) = 0 at a rational u0 in (0, 1): N = 0
//           on u = u0.
#pragma once

#include <string>

#include "generators/patch_net.h"

namespace bzg::patchgen {

enum class Mode { StronglyGuardable, Guardable, Regular, NotGuardable, Irregular };

inline const char* to_string(Mode m) {
  switch (m) {
    case Mode::StronglyGuardable:
      return "strongly-guardable";
    case Mode::Guardable:
      return "guardable";
    case Mode::Regular:
      return "regular";
    case Mode::NotGuardable:
      return "not-guardable";
    case Mode::Irregular:
      return "irregular";
  }
  return "?";
}

// The lowest degree a mode exists in (degree 1 triangles are flat: always strongly guardable).
inline int min_degree(Mode m) {
  return m == Mode::NotGuardable ? 3 : 1;
}

struct PatchCase {
  Triangle net;
  Mode mode = Mode::Regular;
  std::string family;  // which construction: "graph", "graph-wide", "forward", "u-turn", ...
};

inline std::ostream& operator<<(std::ostream& os, const PatchCase& c) {
  return os << "PatchCase(" << to_string(c.mode) << ", " << c.family << ")\n  " << c.net << '\n';
}

// Graphs with heights 0 at the corners, else bump * k / 16, |k| <= 16.
template <Source S>
Triangle graph_patch_with(S& s, int n, const mpq_class& eps, const mpq_class& bump) {
  Triangle t = Triangle::filled(n);
  for_each_index(n, [&](int i, int j) {
    const bool corner = (j == 0 && (i == 0 || i == n)) || (i == 0 && j == n);
    t.at(i, j) = Point{rational(i, n), rational(j, n), 0};
    if (corner) return;
    t.at(i, j)[0] += rational_within(s, eps, 64);
    t.at(i, j)[1] += rational_within(s, eps, 64);
    t.at(i, j)[2] = bump * rational(s.in_range(-16, 17), 16);
  });
  return t;
}

// bump drawn from {1/16, 1/4, 1, 3}: nearly flat to strongly curved.
template <Source S>
Triangle graph_patch(S& s, int n, const mpq_class& eps) {
  static const mpq_class bumps[] = {rational(1, 16), rational(1, 4), 1, 3};
  return graph_patch_with(s, n, eps, bumps[s.in_range(0, 4)]);
}

enum class Curve { Forward, UTurn, Cusp };

// The plane curve's hodograph d_0 .. d_(n-1), each step of length about 1/n.
template <Source S>
std::vector<Point> hodograph(S& s, int n, Curve kind) {
  std::vector<Point> d;
  const auto unit = [&](long lo, long hi) { return rational(s.in_range(lo, hi), 8 * n); };
  for (int i = 0; i < n; ++i) {
    if (kind == Curve::Forward) d.push_back(Point{unit(1, 17), unit(-64, 65), 0});
    if (kind == Curve::UTurn) d.push_back(Point{unit(-16, 17), unit(1, 17), 0});
    if (kind == Curve::Cusp) d.push_back(Point{unit(-16, 17), unit(-16, 17), 0});
  }
  if (kind == Curve::UTurn) {
    d.front() = Point{unit(1, 17), 0, 0};
    d.back() = -rational(s.in_range(1, 17), 8) * d.front();
  }
  if (kind == Curve::Cusp) {
    // C'(u0) / n = sum_i d_i B_i(u0) = 0 with B_i the Bernstein basis of degree n - 1. u0 is
    // dyadic (k / 2^e, e <= 4), so the validator's 1:4 subdivision (depth 6) meets the zero.
    const long m = 1L << s.in_range(1, 5);
    const mpq_class u0 = rational(s.in_range(1, m), m);
    Point sum{0, 0, 0};
    mpq_class last = 1;
    for (int i = 0; i < n; ++i) {
      mpq_class b = 1;  // binom(n-1, i) u0^i (1-u0)^(n-1-i)
      for (int k = 0; k < i; ++k) b *= rational(n - 1 - k, k + 1) * u0;
      for (int k = i; k < n - 1; ++k) b *= 1 - u0;
      if (i + 1 < n)
        sum = sum + b * d[static_cast<std::size_t>(i)];
      else
        last = b;
    }
    d.back() = -(1 / last) * sum;
  }
  return d;
}

template <Source S>
Triangle extruded_patch(S& s, int n, Curve kind) {
  const std::vector<Point> d = hodograph(s, n, kind);
  std::vector<Point> c{Point{0, 0, 0}};
  for (const Point& step : d) c.push_back(c.back() + step);
  const Point up{rational(s.in_range(-8, 9), 8), rational(s.in_range(-8, 9), 8),
                 rational(s.in_range(4, 17), 8)};  // (w, H), H >= 1/2
  Triangle t = Triangle::filled(n);
  for_each_index(
      n, [&](int i, int j) { t.at(i, j) = c[static_cast<std::size_t>(i)] + rational(j, n) * up; });
  return t;
}

// Degree 1, collinear corners: irregular everywhere (N = 0).
template <Source S>
Triangle collinear_patch(S& s) {
  const Point a{rational(s.in_range(1, 9), 4), rational(s.in_range(-8, 9), 4), 0};
  const mpq_class lambda = rational(s.in_range(-8, 9) * 2 + 1, 4);  // never 0
  return Triangle{1, {Point{0, 0, 0}, a, lambda * a}};
}

// The local-frame construction of `mode`, with the family's name.
template <Source S>
PatchCase local_patch(S& s, Mode mode, int n) {
  const mpq_class strong = rational(1, 8 * n), wide = rational(15, 64 * n);
  switch (mode) {
    case Mode::StronglyGuardable:
      return {graph_patch(s, n, strong), mode, "graph"};
    case Mode::Guardable:
      // Graphs are nearly always strongly guardable too; forward curves mostly are not.
      if (s.in_range(0, 3) == 0) return {graph_patch(s, n, wide), mode, "graph-wide"};
      return {extruded_patch(s, n, Curve::Forward), mode, "forward"};
    case Mode::Regular: {
      const long pick = s.in_range(0, n >= 3 ? 4 : 3);
      if (pick == 0) return {graph_patch(s, n, strong), mode, "graph"};
      if (pick == 1) return {graph_patch(s, n, wide), mode, "graph-wide"};
      if (pick == 2) return {extruded_patch(s, n, Curve::Forward), mode, "forward"};
      return {extruded_patch(s, n, Curve::UTurn), mode, "u-turn"};
    }
    case Mode::NotGuardable:
      return {extruded_patch(s, n, Curve::UTurn), mode, "u-turn"};
    case Mode::Irregular:
      if (n == 1) return {collinear_patch(s), mode, "collinear"};
      return {extruded_patch(s, n, Curve::Cusp), mode, "cusp"};
  }
  return {};
}

// A patch of `mode` and degree n (n >= min_degree(mode)), moved by a random similarity and
// maybe reversed (i and j swapped: blue and red swap, which Defs. 3-5 do not see). Where the
// mode does not depend on which corner is p_00 (Defs. 3 and 4 do; regularity, Def. 5 and
// irregularity do not), the indices are also rotated 0-2 times.
template <Source S>
PatchCase patch(S& s, Mode mode, int n) {
  PatchCase c = local_patch(s, mode, n);
  const Motion m = random_motion(s, 4);
  c.net = m.apply(c.net);
  if (s.in_range(0, 2) == 1) c.net = reversed(c.net);
  const bool corner_free = mode != Mode::Guardable && mode != Mode::NotGuardable;
  for (long r = corner_free ? s.in_range(0, 3) : 0; r > 0; --r) c.net = rotated_indices(c.net);
  return c;
}

}  // namespace bzg::patchgen
