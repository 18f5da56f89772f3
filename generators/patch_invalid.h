// SPDX-License-Identifier: AGPL-3.0-or-later
// Inputs that break the conditions of Sec. 3.2 on purpose, one stated reason each
// (header-only, bzg::generators). Each is built so that the defect is certain; the reason a
// validator should give is expected_check(defect), in the words of `bzg validate`.
//
//   irregular          one patch of Mode::Irregular (patch_shapes.h): N = 0 on a segment
//   crossing           a graph and a second graph standing across it: they pass through each
//                      other along a curve inside both
//   touching           p and q = p + c |(u, v) - (s, t)|^2 e_z (same (x, y) map): q is above p
//                      except at p(s, t), a rational interior point where they touch
//   zero-angle         q = p on a sub-triangle at p's corner, lifted by c (u^2 + v^2): the
//                      two share the corner, its tangent plane, and a direction from it
//   self-intersecting  one cubic swept from a plane loop (the swept cubics of
//                      generators/validate_generators.h): P(t1, v) = P(1 - t1, v), v <= t1
//   partial-edge       a patch whose edge is a sub-arc [s0, s1] of another patch's edge, 0 < s0:
//                      the two overlap along that arc, which is an edge of neither pair
#pragma once

#include <string>
#include <vector>

#include "generators/patch_shapes.h"

namespace bzg::patchgen {

enum class Defect { Irregular, Crossing, Touching, ZeroAngle, SelfIntersecting, PartialEdge };

inline const std::vector<Defect>& all_defects() {
  static const std::vector<Defect> d{Defect::Irregular,        Defect::Crossing,
                                     Defect::Touching,         Defect::ZeroAngle,
                                     Defect::SelfIntersecting, Defect::PartialEdge};
  return d;
}

inline const char* to_string(Defect d) {
  switch (d) {
    case Defect::Irregular:
      return "irregular";
    case Defect::Crossing:
      return "crossing";
    case Defect::Touching:
      return "touching";
    case Defect::ZeroAngle:
      return "zero-angle";
    case Defect::SelfIntersecting:
      return "self-intersecting";
    case Defect::PartialEdge:
      return "partial-edge";
  }
  return "?";
}

// The check of `bzg validate` that must report it ("irregular", "intersection", "degenerate").
inline const char* expected_check(Defect d) {
  switch (d) {
    case Defect::Irregular:
      return "irregular";
    case Defect::ZeroAngle:
      return "degenerate";
    default:
      return "intersection";
  }
}

struct InvalidCase {
  std::vector<Triangle> patches;
  Defect defect = Defect::Irregular;
  std::string note;  // the construction's parameters, for the report
};

inline std::ostream& operator<<(std::ostream& os, const InvalidCase& c) {
  os << "InvalidCase(" << to_string(c.defect) << ", " << c.note << ")\n";
  for (const Triangle& t : c.patches) os << "  " << t << '\n';
  return os;
}

namespace detail {

// The blossom of the curve with control points c at t_1 .. t_n (de Casteljau, one t a step).
inline Point blossom(std::vector<Point> c, const std::vector<mpq_class>& ts) {
  for (const mpq_class& t : ts) {
    for (std::size_t i = 0; i + 1 < c.size(); ++i) c[i] = (1 - t) * c[i] + t * c[i + 1];
    c.pop_back();
  }
  return c.front();
}

// Bernstein coefficients at degree n (n >= 2) of (u - s)^2 + (v - t)^2, from the blossoms
// u^2 -> i (i - 1) / (n (n - 1)), u -> i / n.
inline mpq_class distance2_coefficient(int n, int i, int j, const mpq_class& s,
                                       const mpq_class& t) {
  return rational(i * (i - 1) + j * (j - 1), n * (n - 1)) - 2 * s * rational(i, n) -
         2 * t * rational(j, n) + s * s + t * t;
}

// The blossom of a triangle net at n barycentric arguments (de Casteljau, one argument a step).
inline Point triangle_blossom(const Triangle& t,
                              const std::vector<std::array<mpq_class, 3>>& args) {
  std::vector<Point> level = t.points;
  int m = t.degree;
  for (const auto& w : args) {
    std::vector<Point> next(net_size(m - 1));
    for_each_index(m - 1, [&](int i, int j) {
      next[net_index(m - 1, i, j)] = w[0] * level[net_index(m, i, j)] +
                                     w[1] * level[net_index(m, i + 1, j)] +
                                     w[2] * level[net_index(m, i, j + 1)];
    });
    level = std::move(next);
    --m;
  }
  return level.front();
}

template <Source S>
mpq_class general_parameter(S& s) {  // in [1/8, 3/8], denominators 7..97
  const long m = s.in_range(7, 98);
  return rational(s.in_range((m + 7) / 8, (3 * m) / 8 + 1), m);
}

inline void move_all(std::vector<Triangle>& ts, const Motion& m) {
  for (Triangle& t : ts) t = m.apply(t);
}

}  // namespace detail

template <Source S>
InvalidCase crossing_case(S& s, int n) {
  const mpq_class eps = rational(1, 8 * n), bump = rational(1, 16);
  Triangle p = graph_patch_with(s, n, eps, bump), q = graph_patch_with(s, n, eps, bump);
  // q stands in the plane y = 1/4: (x, y, z) -> (1/8 + x/2, 1/4 + z, y - 1/4). Its row near
  // local y = 1/4 runs from z < -1/16 to z > 1/16 over (x, y) in [1/8, 17/32] x [3/16, 5/16],
  // inside p's domain, where |z_p| <= 1/16: q passes through p.
  for (Point& x : q.points)
    x = Point{rational(1, 8) + x[0] / 2, rational(1, 4) + x[2], x[1] - rational(1, 4)};
  InvalidCase c{{p, q}, Defect::Crossing, "degree " + std::to_string(n)};
  detail::move_all(c.patches, random_motion(s, 4));
  return c;
}

// Precondition: n >= 2.
template <Source S>
InvalidCase touching_case(S& s, int n) {
  const mpq_class bump = s.in_range(0, 2) == 0 ? rational(1, 16) : rational(1, 4);
  Triangle p = graph_patch_with(s, n, rational(1, 8 * n), bump);
  const mpq_class u0 = detail::general_parameter(s), v0 = detail::general_parameter(s);
  const mpq_class lift =
      std::array<mpq_class, 3>{rational(1, 4), 1, 3}[static_cast<std::size_t>(s.in_range(0, 3))];
  Triangle q = p;
  for_each_index(n, [&](int i, int j) {
    q.at(i, j)[2] += lift * detail::distance2_coefficient(n, i, j, u0, v0);
  });
  if (s.in_range(0, 2) == 1) q = reversed(q);
  InvalidCase c{
      {p, q}, Defect::Touching, "contact (u, v) = (" + u0.get_str() + ", " + v0.get_str() + ")"};
  detail::move_all(c.patches, random_motion(s, 4));
  return c;
}

// Precondition: n >= 2. p is a graph with p_10, p_01 at height 0, so its tangent plane at the
// corner p_00 = 0 is z = 0; q is p restricted to the triangle (0, a, b) of p's domain (the
// blossom: exact), a and b inside p's corner sector, lifted by c (u^2 + v^2) in q's own
// parameters. The lift vanishes with its gradient only at q's corner, so q lies above p, meets
// it only there, with the same tangent plane and inside p's sector: a zero angle at the shared
// corner (fixtures/invalid/corner_zero_angle.bv). Along a whole edge (zero_angle.bv) the
// validator needs seconds per case at its depth limit; at a corner, a fraction of one.
template <Source S>
InvalidCase zero_angle_case(S& s, int n) {
  Triangle p = graph_patch_with(s, n, rational(1, 8 * n), rational(1, 4));
  p.at(1, 0)[2] = 0;
  p.at(0, 1)[2] = 0;
  // a near the u axis, b near the v axis: det(a, b) = r_a r_b (1 - k_a k_b) >= 3/4 r_a r_b, so
  // q's (x, y) map is far from degenerate and q, a graph over it, regular.
  const mpq_class ra = detail::general_parameter(s), rb = detail::general_parameter(s);
  const mpq_class ka = rational(s.in_range(0, 9), 16), kb = rational(s.in_range(0, 9), 16);
  const std::array<mpq_class, 2> a{ra, ra * ka}, b{rb * kb, rb};
  const mpq_class lift = rational(s.in_range(1, 17), 4);
  Triangle q = Triangle::filled(n);
  for_each_index(n, [&](int i, int j) {
    // The blossom of p at (0)^(n-i-j) a^i b^j, in barycentric coordinates of p's domain.
    std::vector<std::array<mpq_class, 3>> args;
    for (int k = 0; k < n - i - j; ++k) args.push_back({1, 0, 0});
    for (int k = 0; k < i; ++k) args.push_back({1 - a[0] - a[1], a[0], a[1]});
    for (int k = 0; k < j; ++k) args.push_back({1 - b[0] - b[1], b[0], b[1]});
    q.at(i, j) = detail::triangle_blossom(p, args);
    q.at(i, j)[2] += lift * rational(i * (i - 1) + j * (j - 1), n * (n - 1));
  });
  if (s.in_range(0, 2) == 1) q = reversed(q);
  InvalidCase c{{p, q}, Defect::ZeroAngle, "corner, lift " + lift.get_str()};
  detail::move_all(c.patches, random_motion(s, 4));
  return c;
}

// The swept loop: c0 = (0, 0), c1 = (a, h), c2 = (1 - a, h), c3 = (1, 0) in (x, z), x(t1) = 1/2
// fixes a = (1/2 - 3 (1 - t1) t1^2 - t1^3) / (3 t1 (1 - t1) (1 - 2 t1)) > 1 (a loop) for t1 in
// [1/10, 7/20]; swept along y by width v.
template <Source S>
InvalidCase self_intersecting_case(S& s) {
  const long m = s.in_range(20, 400);
  const mpq_class t1 = rational(s.in_range(m / 10 + 1, 7 * m / 20), m);
  const mpq_class a =
      (rational(1, 2) - 3 * (1 - t1) * t1 * t1 - t1 * t1 * t1) / (3 * t1 * (1 - t1) * (1 - 2 * t1));
  const mpq_class h = rational(s.in_range(1, 33), 16), width = rational(s.in_range(1, 17), 8);
  const std::array<std::array<mpq_class, 2>, 4> c{{{0, 0}, {a, h}, {1 - a, h}, {1, 0}}};
  Triangle t = Triangle::filled(3);
  for_each_index(3, [&](int i, int j) {
    const auto& xz = c[static_cast<std::size_t>(i)];
    t.at(i, j) = Point{xz[0], width * rational(j, 3), xz[1]};
  });
  InvalidCase out{{t}, Defect::SelfIntersecting, "t1 " + t1.get_str()};
  detail::move_all(out.patches, random_motion(s, 4));
  return out;
}

template <Source S>
InvalidCase partial_edge_case(S& s, int n) {
  Triangle p = graph_patch_with(s, n, rational(1, 8 * n), rational(1, 16));
  std::vector<Point> edge;
  for (int i = 0; i <= n; ++i) edge.push_back(p.at(i, 0));
  const mpq_class s0 = rational(s.in_range(1, 8), 16), s1 = s0 + rational(s.in_range(2, 9), 16);
  std::vector<Point> sub;  // the edge on [s0, s1]: blossoms (s0^(n-i), s1^i)
  for (int i = 0; i <= n; ++i) {
    std::vector<mpq_class> ts(static_cast<std::size_t>(n), s0);
    for (int k = 0; k < i; ++k) ts[static_cast<std::size_t>(k)] = s1;
    sub.push_back(detail::blossom(edge, ts));
  }
  const Point apex = rational(1, 2) * (sub.front() + sub.back()) +
                     Point{0, -rational(s.in_range(2, 9), 8), rational(s.in_range(-8, 9), 8)};
  const std::array<Point, 3> corners{sub.front(), sub.back(), apex};
  Triangle q = Triangle::filled(n);
  for_each_index(n, [&](int i, int j) {
    q.at(i, j) = j == 0 ? sub[static_cast<std::size_t>(i)] : lattice_point(corners, n, i, j);
  });
  InvalidCase c{
      {p, q}, Defect::PartialEdge, "sub-arc [" + s0.get_str() + ", " + s1.get_str() + "]"};
  detail::move_all(c.patches, random_motion(s, 4));
  return c;
}

// One case of `defect`, degree n in [2, 4] where the construction has a degree (the
// self-intersecting loop is cubic).
template <Source S>
InvalidCase invalid_case(S& s, Defect defect) {
  const int n = static_cast<int>(s.in_range(2, 5));
  switch (defect) {
    case Defect::Irregular:
      return {{patch(s, Mode::Irregular, n).net}, defect, "cusp, degree " + std::to_string(n)};
    case Defect::Crossing:
      return crossing_case(s, n);
    case Defect::Touching:
      return touching_case(s, n);
    case Defect::ZeroAngle:
      return zero_angle_case(s, n);
    case Defect::SelfIntersecting:
      return self_intersecting_case(s);
    case Defect::PartialEdge:
      return partial_edge_case(s, n);
  }
  return {};
}

}  // namespace bzg::patchgen
