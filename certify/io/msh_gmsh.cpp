// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_gmsh.h"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>
#include <utility>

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

// Which of the two markers the file holds (section markers are ASCII in text and binary .msh
// alike): one pass in 1 MiB chunks, memmem on each, keeping an overlap for a marker that
// straddles two chunks.
std::array<bool, 2> file_contains(std::ifstream& in, const std::array<std::string, 2>& needles) {
  in.clear();
  in.seekg(0);
  std::array<bool, 2> found{false, false};
  const std::size_t overlap = std::max(needles[0].size(), needles[1].size()) - 1;
  std::vector<char> buffer, chunk(1 << 20);
  while (in && !(found[0] && found[1])) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    buffer.insert(buffer.end(), chunk.data(), chunk.data() + in.gcount());
    for (std::size_t k = 0; k < 2; ++k)
      found[k] = found[k] || memmem(buffer.data(), buffer.size(), needles[k].data(),
                                    needles[k].size()) != nullptr;
    if (buffer.size() > overlap)
      buffer.erase(buffer.begin(), buffer.end() - static_cast<long>(overlap));
  }
  return found;
}

// Empty and truncated files before Gmsh sees them: Gmsh reads a .msh cut after $EndNodes
// without complaint (and finds no elements), and an empty file as an empty model.
void check_complete(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open: Permission denied or unreadable");
  std::string head(16, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path, 0, "empty file");
  if (head.rfind("$MeshFormat", 0) != 0) return;  // another format Gmsh reads: Gmsh's checks
  const auto [elements, end_elements] = file_contains(in, {"$Elements", "$EndElements"});
  if (!elements) throw InputError(path, 0, "no $Elements section (truncated file?)");
  if (!end_elements)
    throw InputError(path, 0,
                     "truncated file: the $Elements section is not closed by $EndElements");
}

void check_finite(const std::string& name, std::size_t tag, const double* xyz) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(xyz[c]))
      throw InputError(name, 0,
                       "node " + std::to_string(tag) + " has a non-finite coordinate (" +
                           std::to_string(xyz[c]) + ")");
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
  // Node tag -> index: a table when the tags are dense (Gmsh numbers nodes 1..N), else a map.
  std::size_t max_tag = 0;
  for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
  constexpr std::size_t kNone = ~std::size_t{0};
  const bool dense = max_tag <= 2 * node_tags.size() + 16;
  std::vector<std::size_t> table(dense ? max_tag + 1 : 0, kNone);
  std::unordered_map<std::size_t, std::size_t> map;
  if (!dense) map.reserve(node_tags.size());
  out.coordinates.reserve(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    check_finite(name, node_tags[i], &coords[3 * i]);
    // Gmsh reads a node tag 0 (outside the format: tags start at 1) as a second node 1, so
    // element node lists become ambiguous: refuse rather than guess.
    const bool fresh = dense ? std::exchange(table[node_tags[i]], i) == kNone
                             : map.emplace(node_tags[i], i).second;
    if (!fresh)
      throw InputError(name, 0,
                       "node tag " + std::to_string(node_tags[i]) +
                           " occurs twice (a node tag 0 in the file? .msh node tags start at 1)");
    out.coordinates.push_back({coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]});
  }
  const auto index_of = [&](std::size_t tag) {
    const std::size_t i = dense            ? (tag < table.size() ? table[tag] : kNone)
                          : map.count(tag) ? map.at(tag)
                                           : kNone;
    if (i == kNone)
      throw InputError(
          name, 0, "an element uses node " + std::to_string(tag) + ", which is not in the file");
    return i;
  };
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, kTetrahedronDim);
  for (std::size_t t = 0; t < types.size(); ++t) {
    MshTetrahedra block;
    block.type.gmsh_type = types[t];
    int dim = 0, primary = 0;
    gmsh::model::mesh::getElementProperties(types[t], block.type.name, dim, block.type.order,
                                            block.type.num_nodes, block.type.local_coords, primary);
    if (block.type.name.rfind("Tetrahedron", 0) != 0) {  // prisms, hexahedra: reported, not checked
      out.other_volume_elements.emplace_back(block.type.name, tags[t].size());
      continue;
    }
    block.tags.assign(tags[t].begin(), tags[t].end());
    block.nodes.reserve(nodes[t].size());
    for (std::size_t n : nodes[t]) block.nodes.push_back(index_of(n));
    out.tetrahedra.push_back(std::move(block));
  }
  gmsh::model::mesh::getElementTypes(types, kTriangleDim);
  for (int type : types) {
    std::string name;
    int dim = 0, order = 0, num_nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
    if (name.rfind("Triangle", 0) != 0) continue;
    std::vector<std::size_t> count, no_nodes;  // sized by Gmsh, node lists not asked for
    gmsh::model::mesh::preallocateElementsByType(type, true, false, count, no_nodes);
    out.surface_triangles += count.size();
  }
  return out;
}

MshFile read_msh_with_gmsh(const std::string& path) {
  require_regular_file(path);
  check_complete(path);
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
  if (out.tetrahedra.empty()) {
    std::string others;
    for (const auto& [type, count] : out.other_volume_elements)
      others += (others.empty() ? " (only " : ", ") + std::to_string(count) + " " + type;
    throw InputError(path, 0,
                     "no tetrahedra in the mesh" + (others.empty() ? others : others + ")"));
  }
  return out;
}

}  // namespace bzg
