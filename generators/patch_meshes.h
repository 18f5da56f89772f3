// SPDX-License-Identifier: AGPL-3.0-or-later
// Patch sets (header-only, bzg::generators): fans of k patches on one curved edge (Sec. 4.3,
// Figs. 8 and 21), closed meshes (a subdivided, bulged octahedron, degree-elevated and
// perturbed: the template of Set D, Sec. 6.1), and the six cubic templates of Set A (Fig. 12).
// Valid inputs (Sec. 3.2) for the small perturbations documented below; tests/generators checks
// every generated set with bzg's exact validator.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "generators/patch_net.h"

namespace bzg::patchgen {

// ---------------------------------------------------------------------------------------------
// Fans. The edge is a curve near (0,0,0)-(1,0,0) (inner control points moved by up to bump/n,
// y and z in full, x by half); patch m leaves it towards (0, cos a_m, sin a_m), a rational
// point of the unit circle with t = tan(a_m / 2) from wing_slopes() (or a = 180 degrees), its
// other control points on the flat wing's lattice moved by up to bump / n. With bump <= 1/64 a
// wing's direction at the edge turns by less than 7 degrees, half the smallest angle (14
// degrees) between two wings, so the wings meet only on the edge: no crossing, no zero angle
// (the argument of generators/edge_generators.h, where the same fans are drawn for the
// reference's own tests). Each patch is maybe reversed and has its indices rotated, so the
// shared edge is any of its local edges, run either way.

struct Fan {
  std::vector<Triangle> patches;
  std::vector<int> wings;  // -1: 180 degrees, else an index into wing_slopes()
};

inline std::ostream& operator<<(std::ostream& os, const Fan& f) {
  os << "Fan(k " << f.patches.size() << ", wings";
  for (int w : f.wings) os << ' ' << w;
  os << ")\n";
  for (const Triangle& t : f.patches) os << "  " << t << '\n';
  return os;
}

inline const std::vector<mpq_class>& wing_slopes() {
  static const std::vector<mpq_class> t{
      0, rational(1, 8),  rational(1, 4),  rational(1, 2),  1,  2,  4,
      8, rational(-1, 8), rational(-1, 4), rational(-1, 2), -1, -2, -4,
      -8};
  return t;
}

inline Point wing_direction(int slope) {
  if (slope < 0) return Point{0, -1, 0};
  const mpq_class& t = wing_slopes()[static_cast<std::size_t>(slope)];
  return Point{0, (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)};
}

// k in [1, 16] patches of degree n on one edge.
template <Source S>
Fan fan(S& s, int k, int n) {
  const mpq_class bump = rational(1, 64);
  const auto offset = [&](const mpq_class& x_scale) {
    const auto unit = [&]() -> mpq_class { return rational(s.in_range(-16, 17), 16 * n) * bump; };
    return Point{x_scale * unit(), unit(), unit()};
  };
  std::vector<int> left{-1};
  for (int w = 0; w < static_cast<int>(wing_slopes().size()); ++w) left.push_back(w);
  Fan f;
  for (int m = 0; m < k; ++m) {
    const auto at = static_cast<std::size_t>(s.in_range(0, static_cast<long>(left.size())));
    f.wings.push_back(left[at]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(at));
  }
  std::vector<Point> edge;
  for (int i = 0; i <= n; ++i)
    edge.push_back(Point{rational(i, n), 0, 0} +
                   (i == 0 || i == n ? Point{0, 0, 0} : offset(rational(1, 2))));
  const Motion motion = random_motion(s, 4);
  for (int w : f.wings) {
    const Point apex =
        Point{rational(1, 2), 0, 0} + rational(s.in_range(2, 5), 4) * wing_direction(w);
    const std::array<Point, 3> corners{edge.front(), edge.back(), apex};
    Triangle t = Triangle::filled(n);
    for_each_index(n, [&](int i, int j) {
      t.at(i, j) =
          j == 0 ? edge[static_cast<std::size_t>(i)] : lattice_point(corners, n, i, j) + offset(1);
    });
    if (s.in_range(0, 2) == 1) t = reversed(t);
    for (long r = s.in_range(0, 3); r > 0; --r) t = rotated_indices(t);
    f.patches.push_back(motion.apply(t));
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
// Closed meshes: the octahedron |x| + |y| + |z| = 1, each face cut into m^2 triangles, every
// vertex v pushed out radially to v * 3 / (1 + 2 |v|^2) (the corners stay, the face centres go
// to 9/5: close to the sphere, and still star-shaped, so the linear mesh is closed and
// embedded), each triangle degree-elevated to n, and every control point (shared ones once)
// moved by up to `move` per coordinate.

namespace detail {

inline std::string point_key(const Point& p) {
  return p[0].get_str() + ' ' + p[1].get_str() + ' ' + p[2].get_str();
}

inline Point bulged(const Point& v) {
  const mpq_class r2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  return (3 / (1 + 2 * r2)) * v;
}

}  // namespace detail

// The linear triangles of the bulged octahedron (outward oriented), 8 m^2 of them.
inline std::vector<std::array<Point, 3>> octahedron_triangles(int m) {
  const std::array<Point, 4> ring{Point{1, 0, 0}, Point{0, 1, 0}, Point{-1, 0, 0}, Point{0, -1, 0}};
  std::vector<std::array<Point, 3>> out;
  for (int pole : {1, -1})
    for (std::size_t q = 0; q < 4; ++q) {
      std::array<Point, 3> face{ring[q], ring[(q + 1) % 4], Point{0, 0, mpq_class(pole)}};
      if (pole < 0) std::swap(face[0], face[1]);
      const auto at = [&](int i, int j) { return detail::bulged(lattice_point(face, m, i, j)); };
      for (int j = 0; j < m; ++j)
        for (int i = 0; i + j < m; ++i) {
          out.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
          if (i + j + 1 < m) out.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
  return out;
}

// The closed mesh of degree n with every control point moved by up to `move` per coordinate
// (denominators up to 64). Shared control points are moved once (keyed by their exact
// unperturbed position, drawn in a fixed traversal order), so the mesh stays conforming.
template <Source S>
std::vector<Triangle> closed_mesh(S& s, int m, int n, const mpq_class& move) {
  std::map<std::string, Point> moved;
  std::vector<Triangle> out;
  for (const auto& c : octahedron_triangles(m)) {
    Triangle t = flat_triangle(c, n);
    for (Point& p : t.points) {
      auto [it, fresh] = moved.try_emplace(detail::point_key(p), p);
      if (fresh)
        for (auto& x : it->second) x += rational_within(s, move, 64);
      p = it->second;
    }
    out.push_back(std::move(t));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Set A's templates (Fig. 12): cubic triangles over the lattice (i/3, j/3) with heights of a
// polynomial shape, as Bernstein coefficients (blossoms at degree 3: x -> i/3, x^2 ->
// i(i-1)/6, x y -> i j / 6; a function of x alone has the coefficients of its curve, s_i).

inline const std::vector<std::string>& template_names() {
  static const std::vector<std::string> names{"flat",   "bent",     "twisted",
                                              "saddle", "s-shaped", "bulged"};
  return names;
}

// Precondition: name is one of template_names().
inline Triangle template_patch(const std::string& name) {
  Triangle t = Triangle::filled(3);
  for_each_index(3, [&](int i, int j) {
    mpq_class z = 0;
    if (name == "bent") z = rational(i * (i - 1), 6);                  // z = x^2
    if (name == "twisted") z = rational(i * j, 6) - rational(j, 6);    // z = y (x - 1/2)
    if (name == "saddle") z = rational(i * (i - 1) - j * (j - 1), 6);  // z = x^2 - y^2
    if (name == "s-shaped")
      z = std::array<mpq_class, 4>{0, rational(1, 2), rational(-1, 2),
                                   0}[static_cast<std::size_t>(i)];
    if (name == "bulged") z = i == 1 && j == 1 ? mpq_class(1) : mpq_class(0);  // only p_11 raised
    t.at(i, j) = Point{rational(i, 3), rational(j, 3), z};
  });
  return t;
}

// Every control point moved by up to `fraction` of the control box's largest extent, per
// coordinate (so by at most sqrt(3) fraction as a vector).
template <Source S>
Triangle perturbed(S& s, Triangle t, const mpq_class& fraction) {
  const mpq_class reach = fraction * control_box({t}).size();
  for (Point& p : t.points)
    for (auto& x : p) x += rational_within(s, reach, 64);
  return t;
}

}  // namespace bzg::patchgen
