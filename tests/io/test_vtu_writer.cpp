// SPDX-License-Identifier: AGPL-3.0-or-later
// Units of the .vtu writer: VTK's point order where VTK's documentation states it, refused
// input, shared points. VTK itself reads the files back in tests/io/check_vtu.py.
#include <doctest/doctest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "certify/io/vtu_writer.h"

using namespace bzg;
using Lattice = std::vector<std::array<int, 3>>;

namespace {

const std::vector<std::string> kKinds = {"face", "straight"};

std::size_t count(int n) {
  return static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6);
}

// The lattice points (i, j, k) / n of a unit tetrahedron, in bzg's storage order.
VtuCell unit_cell(int n, double dz = 0) {
  VtuCell cell;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j + k <= n; ++j)
      for (int i = 0; i + j + k <= n; ++i)
        cell.control_points.push_back({double(i) / n, double(j) / n, dz * k / n});
  return cell;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bzg_test_vtu_" + name)).string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string refusal(int degree, const std::vector<VtuCell>& cells,
                    const std::vector<std::string>& kinds = kKinds) {
  const std::string path = temp_path("refused.vtu");
  std::filesystem::remove(path);
  try {
    write_vtu_bezier_tetrahedra(path, degree, cells, kinds);
  } catch (const std::invalid_argument& e) {
    CHECK_FALSE(std::filesystem::exists(path));
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("vtk_tetrahedron_lattice: the quadratic order VTK documents for vtkQuadraticTetra") {
  // vtkQuadraticTetra's documentation: corners 0-3, then the mid-edge nodes of (0,1), (1,2),
  // (2,0), (0,3), (1,3), (2,3); corners at (0,0,0), (1,0,0), (0,1,0), (0,0,1), times n = 2.
  const Lattice expected = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 0, 0},
                            {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  CHECK(vtk_tetrahedron_lattice(2) == expected);
  CHECK(vtk_tetrahedron_lattice(1) == Lattice{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  CHECK_THROWS_AS(vtk_tetrahedron_lattice(0), std::invalid_argument);
}

TEST_CASE(
    "vtk_tetrahedron_lattice: every lattice point once, corners first, boundary before interior") {
  for (int n = 1; n <= 9; ++n) {
    CAPTURE(n);
    const Lattice l = vtk_tetrahedron_lattice(n);
    REQUIRE(l.size() == count(n));
    const std::set<std::array<int, 3>> distinct(l.begin(), l.end());
    CHECK(distinct.size() == l.size());
    for (const auto& p : l) CHECK((p[0] >= 0 && p[1] >= 0 && p[2] >= 0 && p[0] + p[1] + p[2] <= n));
    CHECK(l[1] == std::array<int, 3>{n, 0, 0});
    CHECK(l[3] == std::array<int, 3>{0, 0, n});
    // The boundary (some barycentric weight 0) takes the first 2n^2 + 2 places.
    const std::size_t boundary = static_cast<std::size_t>(2 * n * n + 2);
    for (std::size_t p = 0; p < l.size(); ++p) {
      const auto& x = l[p];
      const bool on_boundary = x[0] == 0 || x[1] == 0 || x[2] == 0 || x[0] + x[1] + x[2] == n;
      CHECK(on_boundary == (p < boundary));
    }
  }
}

TEST_CASE("write_vtu_bezier_tetrahedra refuses bad input and writes nothing") {
  CHECK(refusal(0, {}).find("degree must be at least 1") != std::string::npos);
  VtuCell short_cell = unit_cell(2);
  short_cell.control_points.pop_back();
  CHECK(refusal(2, {unit_cell(2), short_cell})
            .find("cell 1: degree 2 needs 10 control points, got 9") != std::string::npos);
  VtuCell nan_cell = unit_cell(2);
  nan_cell.control_points[4][1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(refusal(2, {nan_cell}).find("cell 0: a non-finite coordinate") != std::string::npos);
  VtuCell inf_cell = unit_cell(1);
  inf_cell.control_points[0][0] = std::numeric_limits<double>::infinity();
  CHECK(refusal(1, {inf_cell}).find("non-finite") != std::string::npos);
  VtuCell kind_cell = unit_cell(1);
  kind_cell.kind = 2;
  CHECK(refusal(1, {kind_cell}).find("kind 2 has no name (2 kind names)") != std::string::npos);
  kind_cell.kind = -1;
  CHECK(refusal(1, {kind_cell}).find("kind -1 has no name") != std::string::npos);
  VtuCell patch_cell = unit_cell(1);
  patch_cell.patch = -2;
  CHECK(refusal(1, {patch_cell}).find("patch -2") != std::string::npos);
  patch_cell.patch = 2147483648LL;
  CHECK(refusal(1, {patch_cell}).find("patch 2147483648") != std::string::npos);
  for (const std::string bad : {"", "a--b", "edge-", "a<b", "tab\there"})
    CHECK(refusal(1, {unit_cell(1)}, {bad, "straight"}).find("kind name") != std::string::npos);
}

TEST_CASE("write_vtu_bezier_tetrahedra: an unwritable path is a runtime_error naming it") {
  const std::string path = "/nonexistent/dir/x.vtu";
  try {
    write_vtu_bezier_tetrahedra(path, 1, {unit_cell(1)}, kKinds);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("cannot write /nonexistent/dir/x.vtu") == 0);
  }
}

TEST_CASE("write_vtu_bezier_tetrahedra: equal control points are written once") {
  // Two cubic cells on either side of the base facet share its 10 control points: 30 points.
  // The second cell's base has -0.0 where the first has 0.0: equal values, still shared.
  VtuCell below = unit_cell(3, -1.0);
  below.kind = 1;
  below.patch = 4;
  for (auto& p : below.control_points)
    if (p[2] == 0) p[2] = -0.0;
  const std::string path = temp_path("shared.vtu");
  write_vtu_bezier_tetrahedra(path, 3, {unit_cell(3, 1.0), below}, kKinds);
  const std::string text = read_text(path);
  CHECK(text.find("<Piece NumberOfPoints=\"30\" NumberOfCells=\"2\">") != std::string::npos);
  CHECK(text.find("type=\"Int32\" Name=\"kind\"") != std::string::npos);
  CHECK(text.find("78\n          78\n") != std::string::npos);
  CHECK(text.find("0 face, 1 straight") != std::string::npos);
  // 1/3 to max_digits10 = 17 significant digits: 0.33333333333333331 (the double nearest 1/3
  // is 0.333333333333333314829616256247...).
  CHECK(text.find("0.33333333333333331 ") != std::string::npos);
  std::filesystem::remove(path);
}
