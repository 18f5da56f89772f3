// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_element_types.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace bzg {

namespace {
// Gmsh 4.8's element types (getElementProperties on every number up to 200), sorted by number.
constexpr GmshElementType kTypes[] = {
    {1, 1, 1, 2, "Line 2"},
    {2, 2, 1, 3, "Triangle 3"},
    {3, 2, 1, 4, "Quadrilateral 4"},
    {4, 3, 1, 4, "Tetrahedron 4"},
    {5, 3, 1, 8, "Hexahedron 8"},
    {6, 3, 1, 6, "Prism 6"},
    {7, 3, 1, 5, "Pyramid 5"},
    {8, 1, 2, 3, "Line 3"},
    {9, 2, 2, 6, "Triangle 6"},
    {10, 2, 2, 9, "Quadrilateral 9"},
    {11, 3, 2, 10, "Tetrahedron 10"},
    {12, 3, 2, 27, "Hexahedron 27"},
    {13, 3, 2, 18, "Prism 18"},
    {14, 3, 2, 14, "Pyramid 14"},
    {15, 0, 0, 1, "Point"},
    {16, 2, 2, 8, "Quadrilateral 8"},
    {17, 3, 2, 20, "Hexahedron 20"},
    {18, 3, 2, 15, "Prism 15"},
    {19, 3, 2, 13, "Pyramid 13"},
    {20, 2, 3, 9, "Triangle 9"},
    {21, 2, 3, 10, "Triangle 10"},
    {22, 2, 4, 12, "Triangle 12"},
    {23, 2, 4, 15, "Triangle 15"},
    {24, 2, 5, 15, "Triangle 15I"},
    {25, 2, 5, 21, "Triangle 21"},
    {26, 1, 3, 4, "Line 4"},
    {27, 1, 4, 5, "Line 5"},
    {28, 1, 5, 6, "Line 6"},
    {29, 3, 3, 20, "Tetrahedron 20"},
    {30, 3, 4, 35, "Tetrahedron 35"},
    {31, 3, 5, 56, "Tetrahedron 56"},
    {32, 3, 4, 22, "Tetrahedron 22"},
    {33, 3, 5, 28, "Tetrahedron 28"},
    {34, 2, 1, 0, "Polygon"},
    {35, 3, 1, 0, "Polyhedron"},
    {36, 2, 3, 16, "Quadrilateral 16"},
    {37, 2, 4, 25, "Quadrilateral 25"},
    {38, 2, 5, 36, "Quadrilateral 36"},
    {39, 2, 3, 12, "Quadrilateral 12"},
    {40, 2, 4, 16, "Quadrilateral 16I"},
    {41, 2, 5, 20, "Quadrilateral 20"},
    {42, 2, 6, 28, "Triangle 28"},
    {43, 2, 7, 36, "Triangle 36"},
    {44, 2, 8, 45, "Triangle 45"},
    {45, 2, 9, 55, "Triangle 55"},
    {46, 2, 10, 66, "Triangle 66"},
    {47, 2, 6, 49, "Quadrilateral 49"},
    {48, 2, 7, 64, "Quadrilateral 64"},
    {49, 2, 8, 81, "Quadrilateral 81"},
    {50, 2, 9, 100, "Quadrilateral 100"},
    {51, 2, 10, 121, "Quadrilateral 121"},
    {52, 2, 6, 18, "Triangle 18"},
    {53, 2, 7, 21, "Triangle 21I"},
    {54, 2, 8, 24, "Triangle 24"},
    {55, 2, 9, 27, "Triangle 27"},
    {56, 2, 10, 30, "Triangle 30"},
    {57, 2, 6, 24, "Quadrilateral 24"},
    {58, 2, 7, 28, "Quadrilateral 28"},
    {59, 2, 8, 32, "Quadrilateral 32"},
    {60, 2, 9, 36, "Quadrilateral 36I"},
    {61, 2, 10, 40, "Quadrilateral 40"},
    {62, 1, 6, 7, "Line 7"},
    {63, 1, 7, 8, "Line 8"},
    {64, 1, 8, 9, "Line 9"},
    {65, 1, 9, 10, "Line 10"},
    {66, 1, 10, 11, "Line 11"},
    {69, 2, 1, 0, "Polygon Border"},
    {71, 3, 6, 84, "Tetrahedron 84"},
    {72, 3, 7, 120, "Tetrahedron 120"},
    {73, 3, 8, 165, "Tetrahedron 165"},
    {74, 3, 9, 220, "Tetrahedron 220"},
    {75, 3, 10, 286, "Tetrahedron 286"},
    {79, 3, 6, 34, "Tetrahedron 34"},
    {80, 3, 7, 40, "Tetrahedron 40"},
    {81, 3, 8, 46, "Tetrahedron 46"},
    {82, 3, 9, 52, "Tetrahedron 52"},
    {83, 3, 10, 58, "Tetrahedron 58"},
    {84, 1, 0, 1, "Line 1"},
    {85, 2, 0, 1, "Triangle 1"},
    {86, 2, 0, 1, "Quadrilateral 1"},
    {87, 3, 0, 1, "Tetrahedron 1"},
    {88, 3, 0, 1, "Hexahedron 1"},
    {89, 3, 0, 1, "Prism 1"},
    {92, 3, 3, 64, "Hexahedron 64"},
    {93, 3, 4, 125, "Hexahedron 125"},
    {94, 3, 5, 216, "Hexahedron 216"},
    {95, 3, 6, 343, "Hexahedron 343"},
    {96, 3, 7, 512, "Hexahedron 512"},
    {97, 3, 8, 729, "Hexahedron 729"},
    {98, 3, 9, 1000, "Hexahedron 1000"},
    {99, 3, 3, 32, "Hexahedron 32"},
    {100, 3, 4, 44, "Hexahedron 44"},
    {101, 3, 5, 56, "Hexahedron 56"},
    {102, 3, 6, 68, "Hexahedron 68"},
    {103, 3, 7, 80, "Hexahedron 80"},
    {104, 3, 8, 92, "Hexahedron 92"},
    {105, 3, 9, 104, "Hexahedron 104"},
    {118, 3, 3, 30, "Pyramid 30"},
    {119, 3, 4, 55, "Pyramid 55"},
    {120, 3, 5, 91, "Pyramid 91"},
    {121, 3, 6, 140, "Pyramid 140"},
    {122, 3, 7, 204, "Pyramid 204"},
    {123, 3, 8, 285, "Pyramid 285"},
    {124, 3, 9, 385, "Pyramid 385"},
    {125, 3, 3, 21, "Pyramid 21"},
    {126, 3, 4, 29, "Pyramid 29"},
    {127, 3, 5, 37, "Pyramid 37"},
    {128, 3, 6, 45, "Pyramid 45"},
    {129, 3, 7, 53, "Pyramid 53"},
    {130, 3, 8, 61, "Pyramid 61"},
    {131, 3, 9, 69, "Pyramid 69"},
    {132, 3, 0, 1, "Pyramid 1"},
    {133, 0, 1, 0, "Point Xfem"},
    {134, 1, 1, 0, "Line Xfem"},
    {135, 2, 1, 0, "Triangle Xfem"},
    {136, 3, 1, 0, "Tetrahedron Xfem"},
    {137, 3, 3, 16, "Tetrahedron 16"},
};

using Lattice = std::vector<std::array<int, 3>>;
using Point4 = std::array<int, 4>;  // barycentric lattice weights of the corners 0, 1, 2, 3

// Gmsh's complete triangle of order m as lattice weights (w0, w1, w2): corners, the edges 01,
// 12, 20 (each from its first corner), then the interior, a triangle of order m - 3 with every
// weight one more, recursively.
std::vector<std::array<int, 3>> triangle_lattice(int m) {
  std::vector<std::array<int, 3>> out;
  if (m < 0) return out;
  if (m == 0) return {{0, 0, 0}};
  out = {{m, 0, 0}, {0, m, 0}, {0, 0, m}};
  for (int corner = 0; corner < 3; ++corner)
    for (int k = 1; k < m; ++k) {
      std::array<int, 3> w{0, 0, 0};
      w[corner] = m - k;
      w[(corner + 1) % 3] = k;
      out.push_back(w);
    }
  for (auto w : triangle_lattice(m - 3)) out.push_back({w[0] + 1, w[1] + 1, w[2] + 1});
  return out;
}

std::vector<Point4> tetrahedron_weights(int n) {
  if (n < 0) return {};
  if (n == 0) return {{0, 0, 0, 0}};
  std::vector<Point4> out;
  for (int corner = 0; corner < 4; ++corner) {
    Point4 w{0, 0, 0, 0};
    w[corner] = n;
    out.push_back(w);
  }
  constexpr int kEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};
  for (const auto& e : kEdges)
    for (int k = 1; k < n; ++k) {
      Point4 w{0, 0, 0, 0};
      w[e[0]] = n - k;
      w[e[1]] = k;
      out.push_back(w);
    }
  constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {3, 1, 2}};
  const auto face_nodes = triangle_lattice(n - 3);
  for (const auto& f : kFaces)
    for (const auto& t : face_nodes) {
      Point4 w{0, 0, 0, 0};
      for (int c = 0; c < 3; ++c) w[f[c]] = t[c] + 1;
      out.push_back(w);
    }
  for (Point4 w : tetrahedron_weights(n - 4)) {
    for (int& x : w) ++x;
    out.push_back(w);
  }
  return out;
}
}  // namespace

const GmshElementType* gmsh_element_type(int type) {
  const auto* it = std::lower_bound(std::begin(kTypes), std::end(kTypes), type,
                                    [](const GmshElementType& t, int x) { return t.type < x; });
  return it != std::end(kTypes) && it->type == type ? it : nullptr;
}

std::vector<std::array<int, 3>> gmsh_tetrahedron_lattice(int order) {
  if (order < 1)
    throw std::invalid_argument("no complete tetrahedron of order " + std::to_string(order));
  Lattice out;
  // (u, v, w) are the weights of corners 1, 2, 3 (corner 0 is the reference origin).
  for (const Point4& w : tetrahedron_weights(order)) out.push_back({w[1], w[2], w[3]});
  return out;
}

}  // namespace bzg
