// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_writer.h"

#include <gmsh.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "certify/io/msh_gmsh.h"

namespace bzg {

namespace {
constexpr int kVolume = 3;

int tetrahedron_type(int order) {
  const int type = gmsh::model::mesh::getElementType("Tetrahedron", order);
  if (type <= 0) throw std::invalid_argument("Gmsh has no tetrahedron of order " + std::to_string(order));
  return type;
}
}  // namespace

void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements) {
  MshGroup all;
  for (std::size_t e = 0; e < elements.size(); ++e) all.elements.push_back(e);
  write_msh_tetrahedra(path, order, elements, {all});
}

void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements,
                          const std::vector<MshGroup>& groups) {
  write_msh_tetrahedra(path, order, elements, groups, {});
}

void write_msh_tetrahedra(const std::string& path, int order, const std::vector<MshNodes>& elements,
                          const std::vector<MshGroup>& groups, const std::vector<MshPhysical>& physicals) {
  for (const MshPhysical& p : physicals)
    for (std::size_t g : p.entities)
      if (g >= groups.size()) throw std::invalid_argument("write_msh_tetrahedra: a physical group names no entity");
  std::vector<int> seen(elements.size(), 0);
  for (const MshGroup& g : groups)
    for (std::size_t e : g.elements)
      if (e >= elements.size() || seen[e]++ > 0)
        throw std::invalid_argument("write_msh_tetrahedra: groups must partition the elements");
  for (int n : seen)
    if (n != 1) throw std::invalid_argument("write_msh_tetrahedra: an element in no group");
  GmshSession session;
  try {
    gmsh::model::add("bzg");
    std::size_t next_node = 1;
    std::map<std::array<double, 3>, std::size_t> node_at;  // shared nodes, by coordinates
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const int entity = static_cast<int>(g) + 1;
      gmsh::model::addDiscreteEntity(kVolume, entity);
      std::vector<std::size_t> node_tags, element_tags, element_nodes;
      std::vector<double> coords;
      for (std::size_t e : groups[g].elements) {
        element_tags.push_back(e + 1);
        for (const auto& x : elements[e]) {
          const auto [at, fresh] = node_at.emplace(x, next_node);
          if (fresh) {
            node_tags.push_back(next_node++);
            coords.insert(coords.end(), x.begin(), x.end());
          }
          element_nodes.push_back(at->second);
        }
      }
      gmsh::model::mesh::addNodes(kVolume, entity, node_tags, coords);
      gmsh::model::mesh::addElementsByType(entity, tetrahedron_type(order), element_tags,
                                           element_nodes);
      if (!groups[g].name.empty()) {
        gmsh::model::addPhysicalGroup(kVolume, {entity}, entity);
        gmsh::model::setPhysicalName(kVolume, entity, groups[g].name);
      }
    }
    int physical_tag = static_cast<int>(groups.size());
    for (const MshPhysical& p : physicals) {
      std::vector<int> entities;
      for (std::size_t g : p.entities) entities.push_back(static_cast<int>(g) + 1);
      gmsh::model::addPhysicalGroup(kVolume, entities, ++physical_tag);
      gmsh::model::setPhysicalName(kVolume, physical_tag, p.name);
    }
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.SaveAll", 1);  // elements of unnamed groups too
    // Binary: Gmsh's ASCII writer prints 16 significant digits, which does not round-trip
    // every double; binary keeps the rounded Lagrange nodes bit for bit.
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::write(path);
    gmsh::model::remove();
  } catch (const std::string& message) {
    throw std::runtime_error("Gmsh could not write " + path + ": " + message);
  }
}

}  // namespace bzg
