// SPDX-License-Identifier: AGPL-3.0-or-later
// make_render_fixture DIR: writes DIR/render_kinds.msh, 16 curved quadratic tetrahedra of one
// shape on a 4 by 4 grid in the plane z = 0, each in a physical group named by kind:
//   columns 0-1 (x < 2.6): 5 "Face +n", 3 "Face -n"
//   columns 2-3 (x > 2.9): 1 "Face +n", 1 "face_-n", 3 "Straight", 2 "InnerEdge",
//                          1 "boundary-edge"
// Seen from above (--view 0,90) every element covers the same area, so the kinds' pixels
// come in the order of their counts: face +n 6 > face -n 4 > inner edge 2 > boundary edge 1;
// a slice x = 2.75 keeps columns 0-1 only (no red, no purple). The curving moves nodes along z
// only, which keeps the areas seen from above equal.
#include <gmsh.h>

#include <array>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Group {
  std::string name;
  std::vector<int> cells;  // 4 * row + column
};

const std::vector<Group>& groups() {
  static const std::vector<Group> g = {
      {"Face +n", {0, 1, 4, 5, 8, 2}}, {"Face -n", {9, 12, 13}}, {"face_-n", {3}},
      {"Straight", {6, 7, 10}},        {"InnerEdge", {11, 14}},  {"boundary-edge", {15}}};
  return g;
}

// The tetrahedron over cell (x0, y0): corners (x0, y0, 0) + e1, e2, e3 of a unit corner
// tetrahedron, curved by z += 0.3 u v (u, v the first two barycentric coordinates of Gmsh's
// reference element).
std::array<double, 3> node(double x0, double y0, double u, double v, double w) {
  return {x0 + u, y0 + v, w + 0.3 * u * v};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_render_fixture DIR\n";
    return 2;
  }
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("render_kinds");
  const int type = gmsh::model::mesh::getElementType("Tetrahedron", 2);
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
  std::size_t next_node = 1;
  for (std::size_t g = 0; g < groups().size(); ++g) {
    const int entity = static_cast<int>(g) + 1;
    gmsh::model::addDiscreteEntity(3, entity);
    std::vector<std::size_t> node_tags, element_tags, element_nodes;
    std::vector<double> coords;
    for (int cell : groups()[g].cells) {
      element_tags.push_back(static_cast<std::size_t>(cell) + 1);
      const double x0 = 1.5 * (cell % 4), y0 = 1.5 * (cell / 4);
      for (int k = 0; k < num_nodes; ++k) {
        const auto p = node(x0, y0, local[3 * k], local[3 * k + 1], local[3 * k + 2]);
        coords.insert(coords.end(), p.begin(), p.end());
        node_tags.push_back(next_node++);
        element_nodes.push_back(node_tags.back());
      }
    }
    gmsh::model::mesh::addNodes(3, entity, node_tags, coords);
    gmsh::model::mesh::addElementsByType(entity, type, element_tags, element_nodes);
    gmsh::model::addPhysicalGroup(3, {entity}, entity);
    gmsh::model::setPhysicalName(3, entity, groups()[g].name);
  }
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(std::string(argv[1]) + "/render_kinds.msh");
  gmsh::finalize();
  return 0;
}
