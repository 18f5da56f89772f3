// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of k Bezier triangles sharing one curved edge (Sec. 4.3, Fig. 8 and
// Fig. 21): the edge is a curve near the segment (0,0,0)-(1,0,0) with its inner control
// points moved in all directions; patch m is a "wing" leaving the edge in the direction
// (0, cos a_m, sin a_m), a rational point of the unit circle, its other control points on the
// lattice of the flat wing moved by up to bump / n in all directions. The wing angles are
// distinct values of 2 atan(t), t in kWingSlopes (0 to 180 degrees in steps as small as 14
// degrees: sharp and reflex sectors, nearly flat pairs), each patch is randomly reversed and
// re-indexed (so the edge is any local edge, run either way), and the whole fan is moved by a
// random rational rotation. Regular when the bump is small against 1/n; strongly guardable
// for small enough bumps, so the generator halves the bump until every patch is (the flat
// fan is).
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <ostream>
#include <vector>

#include "generators/guard_generators.h"
#include "reference/guard/guardability.h"

namespace bzg::gen {

struct EdgeFanCase {
  std::vector<BezierTriangle> patches;
  int k = 0;
  Scalar bump;
  std::vector<int> wing_slopes;  // indices into kWingSlopes, for the report
};

inline std::ostream& operator<<(std::ostream& os, const EdgeFanCase& c) {
  os << "EdgeFanCase(k " << c.k << ", bump " << c.bump << ", wings";
  for (int w : c.wing_slopes) os << ' ' << w;
  os << ")\n";
  for (const BezierTriangle& p : c.patches) os << "  " << p << '\n';
  return os;
}

// t = tan(a / 2) of the wing directions; the last entry stands for t = infinity (a = 180).
inline const std::vector<Scalar>& wing_slopes() {
  static const std::vector<Scalar> t{0, rational(1, 8), rational(1, 4), rational(1, 2), 1, 2, 4, 8,
                                     rational(-1, 8), rational(-1, 4), rational(-1, 2), -1, -2, -4, -8};
  return t;
}

inline Vec3 wing_direction(int slope) {
  if (slope < 0) return Vec3(0, -1, 0);  // t = infinity
  const Scalar& t = wing_slopes()[static_cast<std::size_t>(slope)];
  return Vec3(0, (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t));
}

namespace detail {

// One wing of degree n on the edge `e` (from (0,0,0) to (1,0,0)), moved by offsets[i] * bump.
inline BezierTriangle wing(const std::vector<Vec3>& e, const Vec3& apex, const std::vector<Vec3>& offsets,
                           const Scalar& bump) {
  const int n = static_cast<int>(e.size()) - 1;
  auto p = BezierTriangle::filled(n, Vec3{});
  std::size_t o = 0;
  for_each_triangle_index(n, [&](int i, int j) {
    if (j == 0) {
      p.at(i, 0) = e[static_cast<std::size_t>(i)];
      return;
    }
    p.at(i, j) = rational(n - i - j, n) * e.front() + rational(i, n) * e.back() + rational(j, n) * apex +
                 bump * offsets[o++];
  });
  return p;
}

inline bool all_strongly_guardable(const std::vector<BezierTriangle>& ps) {
  return std::all_of(ps.begin(), ps.end(), [](const BezierTriangle& p) { return is_strongly_guardable(p); });
}

}  // namespace detail

// k patches on one edge, degree in [1, max_degree].
inline rc::Gen<EdgeFanCase> edge_fan_case(int k, int max_degree) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(1, max_degree + 1);
    const auto unit = [] { return rational(*rc::gen::inRange(-16, 17), 16); };
    // k distinct wings, drawn without replacement; -1 is the 180-degree wing.
    std::vector<int> left{-1}, slopes;
    for (int s = 0; s < static_cast<int>(wing_slopes().size()); ++s) left.push_back(s);
    for (int m = 0; m < k; ++m) {
      const auto at = static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(left.size())));
      slopes.push_back(left[at]);
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(at));
    }
    // Offsets at most bump / n per coordinate (bump <= 1/64): a wing's direction at the edge,
    // (p_i1 - p_i0) ~ reach / n >= 1 / (2n) along the wing, turns by at most
    // atan(2 sqrt(3) / 64 * 2) < 7 degrees, half the smallest angle between two wings, so the
    // fan stays valid (no zero angle, no crossing) near the edge and its ends.
    std::vector<Vec3> edge_offsets;
    for (int i = 0; i <= n; ++i) edge_offsets.push_back((rational(1, n)) * Vec3(unit() / 2, unit(), unit()));
    std::vector<std::vector<Vec3>> offsets(static_cast<std::size_t>(k));
    std::vector<Scalar> reach;
    for (auto& o : offsets) {
      for (std::size_t i = 0; i < triangle_size(n) - static_cast<std::size_t>(n + 1); ++i)
        o.push_back(rational(1, n) * Vec3(unit(), unit(), unit()));
      reach.push_back(rational(*rc::gen::inRange(2, 5), 4));
    }
    std::vector<bool> reversed;
    std::vector<int> rotation;
    for (int m = 0; m < k; ++m) {
      reversed.push_back(*rc::gen::arbitrary<bool>());
      rotation.push_back(*rc::gen::inRange(0, 3));
    }
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-6, 7), 5),
                                       rational(*rc::gen::inRange(-6, 7), 5),
                                       rational(*rc::gen::inRange(-6, 7), 5));
    const Vec3 shift = *small_vec3();
    EdgeFanCase c{{}, k, rational(1, 64), slopes};
    for (int attempt = 0; attempt < 12; ++attempt, c.bump /= 2) {
      std::vector<Vec3> e;
      for (int i = 0; i <= n; ++i) {
        const Vec3 base(rational(i, n), 0, 0);
        e.push_back(i == 0 || i == n ? base : base + c.bump * edge_offsets[static_cast<std::size_t>(i)]);
      }
      c.patches.clear();
      for (int m = 0; m < k; ++m) {
        const Vec3 apex = Vec3(rational(1, 2), 0, 0) + reach[static_cast<std::size_t>(m)] *
                                                          wing_direction(slopes[static_cast<std::size_t>(m)]);
        BezierTriangle p = detail::wing(e, apex, offsets[static_cast<std::size_t>(m)], c.bump);
        if (reversed[static_cast<std::size_t>(m)]) p = reverse(p);
        p = rotated(p, rotation[static_cast<std::size_t>(m)]);
        for_each_triangle_index(n, [&](int i, int j) { p.at(i, j) = gen::apply(rot, p.at(i, j)) + shift; });
        c.patches.push_back(std::move(p));
      }
      if (detail::all_strongly_guardable(c.patches)) break;
    }
    return c;
  });
}

}  // namespace bzg::gen
