// SPDX-License-Identifier: AGPL-3.0-or-later
// make_render_fixture DIR writes two meshes of quadratic tetrahedra in named physical groups.
//
// DIR/render_kinds.msh: 16 tetrahedra of one shape on a 4 by 4 grid in the plane z = 0:
//   columns 0-1 (x < 2.6): 5 "Face +n", 3 "Face -n"
//   columns 2-3 (x > 2.9): 1 "Face +n", 1 "face_-n", 3 "Straight", 2 "InnerEdge",
//                          1 "boundary-edge"
// Seen from above (--view 0,90) every element covers the same area, so the kinds' pixels
// come in the order of their counts: face +n 6 > face -n 4 > inner edge 2 > boundary edge 1;
// a slice x = 2.75 keeps columns 0-1 only (no red, no purple). The curved ones bend along z
// only, which keeps the areas seen from above equal; the straight ones are straight.
//
// DIR/render_behind.msh: one "InnerEdge" tetrahedron inside a large "Straight" one (even both
// shrunk by 0.8): it shows only if straight elements are see-through.
#include <gmsh.h>

#include <array>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Point = std::array<double, 3>;

struct Tetrahedron {
  Point origin;
  double size = 1;
  bool curved = true;
};

struct Group {
  std::string name;
  std::vector<Tetrahedron> elements;
};

// The corner tetrahedron origin + size (e1, e2, e3), curved by z += 0.3 size u v (u, v the
// first two coordinates of Gmsh's reference element).
Point node(const Tetrahedron& t, double u, double v, double w) {
  const double bend = t.curved ? 0.3 * u * v : 0;
  return {t.origin[0] + t.size * u, t.origin[1] + t.size * v, t.origin[2] + t.size * (w + bend)};
}

void write_mesh(const std::string& path, const std::vector<Group>& groups) {
  gmsh::model::add(path);
  const int type = gmsh::model::mesh::getElementType("Tetrahedron", 2);
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
  std::size_t next_node = 1, next_element = 1;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int entity = static_cast<int>(g) + 1;
    gmsh::model::addDiscreteEntity(3, entity);
    std::vector<std::size_t> node_tags, element_tags, element_nodes;
    std::vector<double> coords;
    for (const Tetrahedron& t : groups[g].elements) {
      element_tags.push_back(next_element++);
      for (int k = 0; k < num_nodes; ++k) {
        const Point p = node(t, local[3 * k], local[3 * k + 1], local[3 * k + 2]);
        coords.insert(coords.end(), p.begin(), p.end());
        node_tags.push_back(next_node++);
        element_nodes.push_back(node_tags.back());
      }
    }
    gmsh::model::mesh::addNodes(3, entity, node_tags, coords);
    gmsh::model::mesh::addElementsByType(entity, type, element_tags, element_nodes);
    gmsh::model::addPhysicalGroup(3, {entity}, entity);
    gmsh::model::setPhysicalName(3, entity, groups[g].name);
  }
  gmsh::write(path);
  gmsh::model::remove();
}

// The tetrahedra in the cells (4 * row + column) of the grid.
std::vector<Tetrahedron> cells(const std::vector<int>& indices, bool curved = true) {
  std::vector<Tetrahedron> out;
  for (int c : indices) out.push_back({{1.5 * (c % 4), 1.5 * (c / 4), 0}, 1, curved});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_render_fixture DIR\n";
    return 2;
  }
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  const std::string dir = argv[1];
  write_mesh(dir + "/render_kinds.msh", {{"Face +n", cells({0, 1, 4, 5, 8, 2})},
                                         {"Face -n", cells({9, 12, 13})},
                                         {"face_-n", cells({3})},
                                         {"Straight", cells({6, 7, 10}, false)},
                                         {"InnerEdge", cells({11, 14})},
                                         {"boundary-edge", cells({15})}});
  write_mesh(dir + "/render_behind.msh",
             {{"InnerEdge", {{{0, 0, 0}, 1, true}}}, {"Straight", {{{-2, -2, -2}, 8, false}}}});
  gmsh::finalize();
  return 0;
}
