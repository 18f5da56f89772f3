// SPDX-License-Identifier: AGPL-3.0-or-later
// make_vtu_samples DIR: writes DIR/vtu_degreeN.vtu (N = 1..4) with write_vtu_bezier_tetrahedra,
// and next to each DIR/vtu_degreeN.json, what VTK must read back (tests/io/check_vtu.py):
// per cell its kind, patch and control points in bzg's storage order with their (i, j, k), and
// the cell evaluated at sample parameters (u, v, w) exactly, by reference/core's de Casteljau
// (TetNet, bzg's order) on the rationals equal to the doubles, then rounded to double.
// Also DIR/vtu_empty.vtu (no cells) and DIR/vtu_lattice.json, vtk_tetrahedron_lattice for degrees
// 1..10 (VTK's recursion into the interior goes two levels deep by degree 8). Prints its seed;
// exits 1 on any error.
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "certify/io/vtu_writer.h"
#include "reference/core/tet_net.h"
#include "reference/core/vec3.h"

using namespace bzg;
using Point = std::array<double, 3>;

namespace {

const std::vector<std::string> kKindNames = {"face", "inner-edge", "boundary-edge", "straight"};

// A rational-looking double a/b, |a/b| <= scale.
double rational_double(std::mt19937& rng, double scale) {
  std::uniform_int_distribution<int> den(3, 97);
  const int b = den(rng);
  std::uniform_int_distribution<int> num(-b * 1000, b * 1000);
  return scale * (static_cast<double>(num(rng)) / static_cast<double>(b)) / 1000.0;
}

// A curved, rotated, non-lattice tetrahedron: the affine image of the lattice (i, j, k) / n
// under a random well-conditioned map, every non-corner control point moved by at most a
// twentieth of the size, so the cell stays regular-looking and away from degenerate.
std::vector<Point> curved_tetrahedron(std::mt19937& rng, int n, double size, const Point& at) {
  std::array<Point, 3> axes{};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) axes[a][c] = (a == c ? size : 0.0) + rational_double(rng, size / 4);
  std::vector<Point> out;
  for_each_tet_index(n, [&](int i, int j, int k) {
    const bool corner = i == n || j == n || k == n || i + j + k == 0;
    Point p = at;
    for (int c = 0; c < 3; ++c) {
      p[c] += (i * axes[0][c] + j * axes[1][c] + k * axes[2][c]) / n;
      if (!corner) p[c] += rational_double(rng, size / 20);
    }
    out.push_back(p);
  });
  return out;
}

// The neighbour across the base facet {p_ij0}: the same base control points, the others
// moved by -2 (k / n) (p_00n - p_000), so its apex p_00n mirrors to p_000 - (p_00n - p_000)
// (the cell is oppositely oriented; the writer and VTK do not mind), and a little more.
std::vector<Point> neighbour_across_base(std::mt19937& rng, int n, const std::vector<Point>& h) {
  const Point apex = h.back(), origin = h.front();  // p_00n, p_000
  std::vector<Point> out = h;
  std::size_t s = 0;
  for_each_tet_index(n, [&](int, int, int k) {
    if (k > 0)
      for (int c = 0; c < 3; ++c)
        out[s][c] +=
            -2.0 * k / n * (apex[c] - origin[c]) + (k < n ? rational_double(rng, 0.01) : 0);
    ++s;
  });
  return out;
}

TetNet<Vec3> exact_net(int n, const std::vector<Point>& points) {
  std::vector<Vec3> v;
  for (const Point& p : points) v.emplace_back(Scalar(p[0]), Scalar(p[1]), Scalar(p[2]));
  return TetNet<Vec3>(n, std::move(v));
}

// Corners, an edge point, a facet point, the centroid and interior points, as doubles.
std::vector<Point> sample_parameters(std::mt19937& rng) {
  std::vector<Point> out = {{0, 0, 0},          {1, 0, 0},
                            {0, 1, 0},          {0, 0, 1},
                            {0.25, 0.25, 0.25}, {1.0 / 3, 2.0 / 3, 0},
                            {0.2, 0, 0.7},      {1.0 / 7, 2.0 / 9, 3.0 / 11}};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int s = 0; s < 4; ++s) {
    const double u = unit(rng), v = unit(rng) * (1 - u), w = unit(rng) * (1 - u - v);
    out.push_back({u, v, w});
  }
  return out;
}

nlohmann::json cell_json(int n, const VtuCell& cell, const std::vector<Point>& params) {
  nlohmann::json points = nlohmann::json::array();
  std::size_t s = 0;
  for_each_tet_index(n, [&](int i, int j, int k) {
    points.push_back({{"ijk", {i, j, k}}, {"xyz", cell.control_points[s++]}});
  });
  const TetNet<Vec3> net = exact_net(n, cell.control_points);
  nlohmann::json samples = nlohmann::json::array();
  for (const Point& uvw : params) {
    const Vec3 x = evaluate(net, Scalar(uvw[0]), Scalar(uvw[1]), Scalar(uvw[2]));
    samples.push_back({{"uvw", uvw}, {"xyz", {x.x.get_d(), x.y.get_d(), x.z.get_d()}}});
  }
  return {{"kind", cell.kind}, {"patch", cell.patch}, {"points", points}, {"samples", samples}};
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(1) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_degree(const std::string& dir, int n, std::mt19937& rng) {
  std::vector<VtuCell> cells;
  const std::vector<Point> first = curved_tetrahedron(rng, n, 1.0, {0.5, -1.25, 2.0 / 3});
  cells.push_back({first, 0, 7});
  cells.push_back({neighbour_across_base(rng, n, first), 1, -1});
  cells.push_back(
      {curved_tetrahedron(rng, n, 250.0, {-1234.5 / 7, 98.0 / 3, 1e3 / 11}), 3, 2147483647});
  cells.push_back({curved_tetrahedron(rng, n, 0.01, {1.0 / 3, 1.0 / 3, -2.0 / 9}), 2, 0});
  const std::string base = dir + "/vtu_degree" + std::to_string(n);
  write_vtu_bezier_tetrahedra(base + ".vtu", n, cells, kKindNames);
  const std::vector<Point> params = sample_parameters(rng);
  nlohmann::json cells_json = nlohmann::json::array();
  for (const VtuCell& cell : cells) cells_json.push_back(cell_json(n, cell, params));
  write_json(base + ".json", {{"degree", n}, {"kind_names", kKindNames}, {"cells", cells_json}});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_vtu_samples DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const unsigned seed = 20261213;
  std::cout << "make_vtu_samples: seed " << seed << '\n';
  std::mt19937 rng(seed);
  try {
    for (int n = 1; n <= 4; ++n) write_degree(dir, n, rng);
    write_vtu_bezier_tetrahedra(dir + "/vtu_empty.vtu", 3, {}, kKindNames);
    nlohmann::json lattices = nlohmann::json::object();
    for (int n = 1; n <= 10; ++n) lattices[std::to_string(n)] = vtk_tetrahedron_lattice(n);
    write_json(dir + "/vtu_lattice.json", lattices);
  } catch (const std::exception& e) {
    std::cerr << "make_vtu_samples: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
