// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/certify/gmsh_meshes.h"

#include <gmsh.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace bzg::test {

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::Sphere:
      return "sphere";
    case Shape::Torus:
      return "torus";
    case Shape::SphericalShell:
      return "spherical shell";
    case Shape::FilletedBox:
      return "filleted box";
  }
  return "?";
}

namespace {
void add_shape(Shape s) {
  namespace occ = gmsh::model::occ;
  switch (s) {
    case Shape::Sphere:
      occ::addSphere(0, 0, 0, 1);
      break;
    case Shape::Torus:
      occ::addTorus(0, 0, 0, 1, 0.3);
      break;
    case Shape::SphericalShell: {
      const int outer = occ::addSphere(0, 0, 0, 1);
      const int inner = occ::addSphere(0, 0, 0, 0.7);
      std::vector<std::pair<int, int>> out;
      std::vector<std::vector<std::pair<int, int>>> map;
      occ::cut({{3, outer}}, {{3, inner}}, out, map);
      break;
    }
    case Shape::FilletedBox: {
      const int box = occ::addBox(0, 0, 0, 1, 1, 1);
      occ::synchronize();
      std::vector<std::pair<int, int>> edges;
      gmsh::model::getEntities(edges, 1);
      std::vector<int> curves;
      for (const auto& [dim, tag] : edges) curves.push_back(tag);
      std::vector<std::pair<int, int>> out;
      occ::fillet({box}, curves, {0.2}, out);
      break;
    }
  }
  occ::synchronize();
}
}  // namespace

void make_mesh(const MeshSpec& spec) {
  gmsh::clear();
  gmsh::model::add(shape_name(spec.shape));
  add_shape(spec.shape);
  gmsh::option::setNumber("Mesh.MeshSizeMax", spec.size);
  gmsh::option::setNumber("Mesh.SecondOrderIncomplete", spec.incomplete ? 1 : 0);
  gmsh::model::mesh::generate(3);
  gmsh::model::mesh::setOrder(spec.order);
  if (!spec.optimize) return;
  // Gmsh's high-order optimizer now and then stops short of its target and throws ("Failed to
  // reach critical value in pass 1 for measure(s): ScaledJac": the order-2 torus of test_gmsh,
  // about one run in ten on a loaded machine). It is run again from where it stopped, up to
  // kOptimizerTries times; after that the mesh is as far as the optimizer took it, still a mesh
  // to compare verdicts on. Anything else is an error. Gmsh 4.8 reports errors by throwing the
  // message as a std::string, not a std::exception.
  constexpr int kOptimizerTries = 3;
  for (int attempt = 1; attempt <= kOptimizerTries; ++attempt) {
    try {
      gmsh::model::mesh::optimize("HighOrder");
      return;
    } catch (const std::string& message) {
      if (message.find("Failed to reach critical value") == std::string::npos) throw;
    }
  }
}

void add_shifted_copy(double dx, double dy, double dz) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, false, false);
  std::size_t node_offset = 0, element_offset = 0;
  for (std::size_t t : node_tags) node_offset = std::max(node_offset, t);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes);
  for (const auto& block : tags)
    for (std::size_t t : block) element_offset = std::max(element_offset, t);
  gmsh::model::mesh::getElements(types, tags, nodes, 3);
  const int entity = gmsh::model::addDiscreteEntity(3);
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    node_tags[i] += node_offset;
    coords[3 * i] += dx;
    coords[3 * i + 1] += dy;
    coords[3 * i + 2] += dz;
  }
  gmsh::model::mesh::addNodes(3, entity, node_tags, coords);
  for (std::size_t b = 0; b < types.size(); ++b) {
    for (std::size_t& t : tags[b]) t += element_offset;
    for (std::size_t& n : nodes[b]) n += node_offset;
    gmsh::model::mesh::addElementsByType(entity, types[b], tags[b], nodes[b]);
  }
}

std::map<std::size_t, double> gmsh_jacobian_ratio() {
  std::vector<int> before;
  gmsh::view::getTags(before);
  for (int v : before) gmsh::view::remove(v);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "JacobianDeterminant", 1);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "CreateView", 1);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "Recompute", 1);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "DimensionOfElements", 3);
  gmsh::plugin::run("AnalyseMeshQuality");
  std::vector<int> views;
  gmsh::view::getTags(views);
  if (views.empty()) throw std::runtime_error("AnalyseMeshQuality created no view");
  std::string type;
  std::vector<std::size_t> tags;
  std::vector<std::vector<double>> data;
  double time = 0;
  int components = 0;
  gmsh::view::getModelData(views.front(), 0, type, tags, data, time, components);
  std::map<std::size_t, double> out;
  for (std::size_t i = 0; i < tags.size(); ++i) out[tags[i]] = data[i].front();
  gmsh::view::remove(views.front());
  return out;
}

void write_msh(const std::string& path, double version, bool binary) {
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::write(path);
}

}  // namespace bzg::test
