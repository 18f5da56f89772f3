// SPDX-License-Identifier: AGPL-3.0-or-later
// The modelled inputs of Sec. 6.1 (header-only, bzg::generators), as patch-file records with
// exact coordinates:
//   rounded-cube  6 biquadratic patches (kind 4) -> 12 triangles of degree 4 (Fig. 20)
//   roof          6 bicubic patches (kind 4) over a 3 x 2 grid, a height field -> 12 of degree 6
//   torus         16 biquadratic patches, the tensor product of two closed polynomial curves
//                 (4 quadratic quarter arcs each, parabolas near circles) -> 32 of degree 4
//   interface     a curved sheet inside a closed surface, all three bounded by one loop of 4
//                 curved edges, each edge on 3 patches (non-manifold; Fig. 21) -> 12 cubics
#pragma once

#include <string>
#include <vector>

#include "generators/patch_net.h"

namespace bzg::patchgen {

inline const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names{"rounded-cube", "roof", "torus", "interface"};
  return names;
}

// A kind-4 record of degree (d, d) from a row-major grid (rows along u).
inline RawPatch tensor_record(int d, std::vector<Point> grid) {
  RawPatch r;
  r.kind = PatchKind::TensorSquare;
  r.degree_u = d;
  r.degree_v = d;
  r.points = std::move(grid);
  return r;
}

// The cube [-1, 1]^3 with face (axis a, side s) a biquadratic patch: the grid point p with
// entries in {-1, 0, 1} and z zero entries is p (1 + push[z]): corners stay, edge midpoints go
// out by 1/4 along their own direction (the same point for both faces of the edge: conforming),
// face centres by 1/2. Faces are oriented outward.
inline std::vector<RawPatch> rounded_cube() {
  const mpq_class push[3] = {0, rational(1, 4), rational(1, 2)};
  std::vector<RawPatch> out;
  for (int a = 0; a < 3; ++a)
    for (int side : {1, -1}) {
      const int b = side > 0 ? (a + 1) % 3 : (a + 2) % 3, c = side > 0 ? (a + 2) % 3 : (a + 1) % 3;
      std::vector<Point> grid;
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j) {
          Point p{0, 0, 0};
          p[static_cast<std::size_t>(a)] = side;
          p[static_cast<std::size_t>(b)] = i;
          p[static_cast<std::size_t>(c)] = j;
          const int zeros = (i == 0) + (j == 0);
          grid.push_back((1 + push[zeros]) * p);
        }
      out.push_back(tensor_record(2, std::move(grid)));
    }
  return out;
}

// z = f(x, y) over [0, 3] x [0, 2], control points on the lattice (i/3, j/3): a gable-like
// ridge y (2 - y) with a ripple along x; patch (P, Q) takes rows 3P..3P+3, columns 3Q..3Q+3,
// so neighbours share their boundary rows exactly. A graph over a lattice: regular, injective.
inline std::vector<RawPatch> roof() {
  const auto z = [](int i, int j) -> mpq_class {
    const mpq_class y = rational(j, 3);
    const int ripple[3] = {0, 1, -1};
    return y * (2 - y) + rational(ripple[i % 3], 8);
  };
  std::vector<RawPatch> out;
  for (int P = 0; P < 3; ++P)
    for (int Q = 0; Q < 2; ++Q) {
      std::vector<Point> grid;
      for (int i = 3 * P; i <= 3 * P + 3; ++i)
        for (int j = 3 * Q; j <= 3 * Q + 3; ++j)
          grid.push_back(Point{rational(i, 3), rational(j, 3), z(i, j)});
      out.push_back(tensor_record(3, std::move(grid)));
    }
  return out;
}

// Quarter q of a closed polynomial curve near the unit circle: the quadratic arc (1, 0) (1, 1)
// (0, 1) (a parabola; a circle would need rational weights), turned by q * 90 degrees exactly.
// Quadratics rather than cubics keep the torus at degree 4 (validation is 10x faster).
inline std::array<std::array<mpq_class, 2>, 3> quarter_arc(int q) {
  std::array<std::array<mpq_class, 2>, 3> a{{{1, 0}, {1, 1}, {0, 1}}};
  for (int t = 0; t < q; ++t)
    for (auto& p : a) p = {-p[1], p[0]};
  return a;
}

// P(s, t) = ((R + r Y(t)) X(s), (R + r Y(t)) S(s), r Z(t)) with (X, S), (Y, Z) the polynomial
// curves: a product f(s) g(t) has the products of the control points as tensor coefficients,
// so each quarter-by-quarter piece is exactly a biquadratic patch. R = 3, r = 1.
inline std::vector<RawPatch> torus() {
  const mpq_class R = 3, r = 1;
  std::vector<RawPatch> out;
  for (int qs = 0; qs < 4; ++qs)
    for (int qt = 0; qt < 4; ++qt) {
      const auto big = quarter_arc(qs), small = quarter_arc(qt);
      std::vector<Point> grid;
      for (const auto& b : big)
        for (const auto& c : small) {
          const mpq_class radius = R + r * c[0];
          grid.push_back(Point{radius * b[0], radius * b[1], r * c[1]});
        }
      out.push_back(tensor_record(2, std::move(grid)));
    }
  return out;
}

// Three surfaces over one plane fan: the loop v_0..v_3 = (+-1, +-1, 0) with cubic edges bulged
// out by 1/8 of their midpoint in the plane z = 0, the centre (0, 0); each surface is 4 cubic
// triangles (centre, v_q, v_q+1) with heights sigma (lambda_c + bonus at p_11), lambda_c the
// lattice barycentric of the centre (0 on the loop, positive inside), sigma = 1 (top), 1/3 (the
// sheet), -1 (bottom). Over the same (x, y) parametrization the three heights differ wherever they
// are not 0, i.e. off the loop: the surfaces meet exactly along the loop. Each surface has two
// triangles at every loop corner, so the three tangent planes there differ (no zero angle).
inline std::vector<RawPatch> interface_model() {
  const std::array<Point, 4> v{Point{1, -1, 0}, Point{1, 1, 0}, Point{-1, 1, 0}, Point{-1, -1, 0}};
  std::vector<RawPatch> out;
  const mpq_class sigmas[3] = {1, rational(1, 3), -1};
  const mpq_class bonus[3] = {rational(1, 4), rational(-1, 8), rational(1, 2)};
  for (int surface = 0; surface < 3; ++surface)
    for (std::size_t q = 0; q < 4; ++q) {
      const std::array<Point, 3> c{Point{0, 0, 0}, v[q], v[(q + 1) % 4]};
      const Point mid = rational(1, 2) * (c[1] + c[2]);
      const Point out_dir = rational(1, 8) * mid;  // outward, in the plane
      Triangle t = Triangle::filled(3);
      for_each_index(3, [&](int i, int j) {
        Point p = lattice_point(c, 3, i, j);
        if (i + j == 3 && i > 0 && j > 0) p = p + out_dir;
        const mpq_class lambda = rational(3 - i - j, 3);
        p[2] = sigmas[surface] * (lambda + (i == 1 && j == 1 ? bonus[surface] : mpq_class(0)));
        t.at(i, j) = p;
      });
      out.push_back(to_raw_patch(t));
    }
  return out;
}

// Precondition: name is one of model_names().
inline std::vector<RawPatch> model(const std::string& name) {
  if (name == "rounded-cube") return rounded_cube();
  if (name == "roof") return roof();
  if (name == "torus") return torus();
  return interface_model();
}

}  // namespace bzg::patchgen
