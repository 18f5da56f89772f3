// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_file.h"

#include <gmsh.h>

#include <filesystem>
#include <unordered_map>

#include "certify/io/input_error.h"

namespace bzg {

namespace {
constexpr int kTetrahedronDim = 3;
constexpr int kTriangleDim = 2;

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
}  // namespace

// The Gmsh SDK is one process-wide state (initialize/finalize), and Gmsh 4.8 has no
// isInitialized(); so sessions nest through this count, and only the outermost one
// initializes and finalizes.
static int& open_sessions() {
  static int count = 0;
  return count;
}

GmshSession::GmshSession() {
  if (open_sessions()++ > 0) return;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
}

GmshSession::~GmshSession() {
  if (--open_sessions() == 0) gmsh::finalize();
}

MshFile current_gmsh_model(const std::string& name) {
  MshFile out;
  out.path = name;
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> index;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    index[node_tags[i]] = i;
    out.points.push_back(RawPoint{mpq_class(coords[3 * i]), mpq_class(coords[3 * i + 1]),
                                  mpq_class(coords[3 * i + 2])});
    out.coordinates.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
  }
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, kTetrahedronDim);
  for (std::size_t t = 0; t < types.size(); ++t) {
    MshTetrahedra block;
    block.type.gmsh_type = types[t];
    int dim = 0, primary = 0;
    gmsh::model::mesh::getElementProperties(types[t], block.type.name, dim, block.type.order,
                                            block.type.num_nodes, block.type.local_coords, primary);
    if (block.type.name.rfind("Tetrahedron", 0) != 0) continue;  // prisms, hexahedra: not ours
    block.tags = tags[t];
    for (std::size_t n : nodes[t]) block.nodes.push_back(index.at(n));
    out.tetrahedra.push_back(std::move(block));
  }
  gmsh::model::mesh::getElements(types, tags, nodes, kTriangleDim);
  for (std::size_t t = 0; t < types.size(); ++t) {
    std::string name;
    int dim = 0, order = 0, num_nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(types[t], name, dim, order, num_nodes, local, primary);
    if (name.rfind("Triangle", 0) == 0) out.surface_triangles += tags[t].size();
  }
  return out;
}

MshFile read_msh(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, 0, std::filesystem::exists(path, ec) ? "not a regular file"
                                                                 : "cannot open: No such file");
  GmshSession session;
  try {
    gmsh::open(path);
  } catch (const std::string& message) {
    throw InputError(path, 0, "Gmsh could not read it: " + one_line(message));
  } catch (...) {
    throw InputError(path, 0, "Gmsh could not read it");
  }
  MshFile out;
  try {
    out = current_gmsh_model(path);
  } catch (const std::string& message) {
    throw InputError(path, 0, "Gmsh could not read its mesh: " + one_line(message));
  }
  if (out.tetrahedra.empty()) throw InputError(path, 0, "no tetrahedra in the mesh");
  return out;
}

}  // namespace bzg
