// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/vtu_writer.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

namespace bzg {

namespace {

// Weights (w0, w1, w2) on a triangle's corners 0, 1, 2, summing to m, for each point of a
// triangle of degree m in VTK's order (vtkHigherOrderTriangle): corners, the inner points of
// the edges (0,1), (1,2), (2,0) from the first corner on, then the inner triangle of degree
// m - 3 (every weight one more), recursively.
std::vector<std::array<int, 3>> vtk_triangle_weights(int m) {
  if (m < 0) return {};
  if (m == 0) return {{0, 0, 0}};
  std::vector<std::array<int, 3>> out;
  for (int c = 0; c < 3; ++c) {
    std::array<int, 3> w{};
    w[c] = m;
    out.push_back(w);
  }
  for (int e = 0; e < 3; ++e)
    for (int t = 1; t < m; ++t) {
      std::array<int, 3> w{};
      w[e] = m - t;
      w[(e + 1) % 3] = t;
      out.push_back(w);
    }
  for (std::array<int, 3> w : vtk_triangle_weights(m - 3)) {
    for (int& x : w) ++x;
    out.push_back(w);
  }
  return out;
}

// VTK's tetrahedron edges and faces (vtkHigherOrderTetra), as corners 0..3; a face's corner
// order is the order of its inner triangle's corners.
constexpr int kEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
constexpr int kFaces[4][3] = {{0, 1, 3}, {2, 3, 1}, {0, 3, 2}, {0, 2, 1}};

// Weights on the tetrahedron's corners 0..3, summing to m, in VTK's point order.
std::vector<std::array<int, 4>> vtk_tetrahedron_weights(int m) {
  if (m < 0) return {};
  if (m == 0) return {{0, 0, 0, 0}};
  std::vector<std::array<int, 4>> out;
  for (int c = 0; c < 4; ++c) {
    std::array<int, 4> w{};
    w[c] = m;
    out.push_back(w);
  }
  for (const auto& e : kEdges)
    for (int t = 1; t < m; ++t) {
      std::array<int, 4> w{};
      w[e[0]] = m - t;
      w[e[1]] = t;
      out.push_back(w);
    }
  for (const auto& f : kFaces)
    for (const std::array<int, 3>& tw : vtk_triangle_weights(m - 3)) {
      std::array<int, 4> w{};
      for (int c = 0; c < 3; ++c) w[f[c]] = tw[c] + 1;
      out.push_back(w);
    }
  for (std::array<int, 4> w : vtk_tetrahedron_weights(m - 4)) {
    for (int& x : w) ++x;
    out.push_back(w);
  }
  return out;
}

std::size_t tetrahedron_point_count(int n) {
  return static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n + 2) *
         static_cast<std::size_t>(n + 3) / 6;
}

// For each VTK local point, the position of its control point in bzg's storage order.
std::vector<std::size_t> vtk_to_storage(int n) {
  std::map<std::array<int, 3>, std::size_t> storage;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j + k <= n; ++j)
      for (int i = 0; i + j + k <= n; ++i)
        storage.emplace(std::array<int, 3>{i, j, k}, storage.size());
  std::vector<std::size_t> out;
  for (const std::array<int, 3>& ijk : vtk_tetrahedron_lattice(n)) out.push_back(storage.at(ijk));
  return out;
}

// Printable ASCII that stands as it is in XML text and in an XML comment.
void check_kind_name(const std::string& name) {
  bool ok = !name.empty() && name.find("--") == std::string::npos && name.back() != '-';
  for (char c : name)
    ok = ok && c >= ' ' && c <= '~' && c != '<' && c != '>' && c != '&' && c != '"';
  if (!ok)
    throw std::invalid_argument("write_vtu_bezier_tetrahedra: kind name '" + name +
                                "' must be non-empty printable ASCII without <, >, &, \" or --");
}

void check_input(int degree, const std::vector<VtuCell>& cells,
                 const std::vector<std::string>& kind_names) {
  const std::string where = "write_vtu_bezier_tetrahedra: ";
  if (degree < 1) throw std::invalid_argument(where + "degree must be at least 1");
  for (const std::string& name : kind_names) check_kind_name(name);
  const std::size_t count = tetrahedron_point_count(degree);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const VtuCell& cell = cells[c];
    const std::string which = where + "cell " + std::to_string(c) + ": ";
    if (cell.control_points.size() != count)
      throw std::invalid_argument(which + "degree " + std::to_string(degree) + " needs " +
                                  std::to_string(count) + " control points, got " +
                                  std::to_string(cell.control_points.size()));
    for (const auto& p : cell.control_points)
      for (double x : p)
        if (!std::isfinite(x)) throw std::invalid_argument(which + "a non-finite coordinate");
    if (cell.kind < 0 || static_cast<std::size_t>(cell.kind) >= kind_names.size())
      throw std::invalid_argument(which + "kind " + std::to_string(cell.kind) + " has no name (" +
                                  std::to_string(kind_names.size()) + " kind names)");
    if (cell.patch < -1 || cell.patch > std::numeric_limits<std::int32_t>::max())
      throw std::invalid_argument(which + "patch " + std::to_string(cell.patch) +
                                  " is not -1 or a patch index that fits Int32");
  }
}

// The points once each (equal coordinates shared; -0.0 and 0.0 are equal), and per cell its
// point ids in VTK's order.
struct SharedPoints {
  std::vector<std::array<double, 3>> points;
  std::vector<std::int64_t> connectivity;
};

SharedPoints share_points(int degree, const std::vector<VtuCell>& cells) {
  const std::vector<std::size_t> order = vtk_to_storage(degree);
  SharedPoints out;
  std::map<std::array<double, 3>, std::int64_t> ids;
  for (const VtuCell& cell : cells)
    for (std::size_t s : order) {
      const std::array<double, 3>& p = cell.control_points[s];
      const auto [it, added] = ids.emplace(p, static_cast<std::int64_t>(out.points.size()));
      if (added) out.points.push_back(p);
      out.connectivity.push_back(it->second);
    }
  return out;
}

// Shortest is not asked for: max_digits10 significant digits always read back exactly.
std::string format_double(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general,
                               std::numeric_limits<double>::max_digits10);
  return std::string(buf, r.ptr);
}

void write_kind_names(std::ostream& out, const std::vector<std::string>& kind_names) {
  out << "    <FieldData>\n"
      << "      <Array type=\"String\" Name=\"kind_names\" NumberOfTuples=\"" << kind_names.size()
      << "\" format=\"ascii\">\n";
  // VTK's ASCII string arrays: each string as its character codes, ended by a 0.
  for (const std::string& name : kind_names) {
    out << "       ";
    for (unsigned char c : name) out << ' ' << static_cast<int>(c);
    out << " 0\n";
  }
  out << "      </Array>\n    </FieldData>\n";
}

void write_cell_data(std::ostream& out, const std::vector<VtuCell>& cells) {
  out << "      <CellData Scalars=\"kind\">\n";
  for (const bool kind : {true, false}) {
    out << "        <DataArray type=\"Int32\" Name=\"" << (kind ? "kind" : "patch")
        << "\" format=\"ascii\">\n";
    for (const VtuCell& cell : cells)
      out << "          " << (kind ? cell.kind : cell.patch) << '\n';
    out << "        </DataArray>\n";
  }
  out << "      </CellData>\n";
}

void write_points(std::ostream& out, const std::vector<std::array<double, 3>>& points) {
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (const auto& p : points)
    out << "          " << format_double(p[0]) << ' ' << format_double(p[1]) << ' '
        << format_double(p[2]) << '\n';
  out << "        </DataArray>\n      </Points>\n";
}

void write_cells(std::ostream& out, std::size_t cells, std::size_t per_cell,
                 const std::vector<std::int64_t>& connectivity) {
  out << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < cells; ++c) {
    out << "         ";
    for (std::size_t p = 0; p < per_cell; ++p) out << ' ' << connectivity[c * per_cell + p];
    out << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 1; c <= cells; ++c) out << "          " << c * per_cell << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < cells; ++c) out << "          " << kVtkBezierTetrahedron << '\n';
  out << "        </DataArray>\n      </Cells>\n";
}

}  // namespace

std::vector<std::array<int, 3>> vtk_tetrahedron_lattice(int degree) {
  if (degree < 1) throw std::invalid_argument("vtk_tetrahedron_lattice: degree must be at least 1");
  std::vector<std::array<int, 3>> out;
  // VTK's corners 1, 2, 3 are p_n00, p_0n0, p_00n: their weights are bzg's i, j, k.
  for (const std::array<int, 4>& w : vtk_tetrahedron_weights(degree))
    out.push_back({w[1], w[2], w[3]});
  return out;
}

void write_vtu_bezier_tetrahedra(const std::string& path, int degree,
                                 const std::vector<VtuCell>& cells,
                                 const std::vector<std::string>& kind_names) {
  check_input(degree, cells, kind_names);
  const SharedPoints shared = share_points(degree, cells);
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  out << "<?xml version=\"1.0\"?>\n<!-- bzg: Bezier tetrahedra of degree " << degree
      << " (VTK_BEZIER_TETRAHEDRON). Cell data kind:";
  for (std::size_t k = 0; k < kind_names.size(); ++k)
    out << (k == 0 ? " " : ", ") << k << ' ' << kind_names[k];
  out << "; patch: the input patch (0-based), -1 for none. -->\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n";
  write_kind_names(out, kind_names);
  out << "    <Piece NumberOfPoints=\"" << shared.points.size() << "\" NumberOfCells=\""
      << cells.size() << "\">\n";
  write_cell_data(out, cells);
  write_points(out, shared.points);
  write_cells(out, cells.size(), tetrahedron_point_count(degree), shared.connectivity);
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.close();
  if (!out) {
    const int err = errno;
    std::remove(path.c_str());
    throw std::runtime_error("cannot write " + path + ": " +
                             (err != 0 ? std::strerror(err) : "write failed"));
  }
}

}  // namespace bzg
