// SPDX-License-Identifier: AGPL-3.0-or-later
// Writes the Gmsh meshes the bzg-certify command-line tests read, with the installed Gmsh,
// into the folder given as argv[1]:
//   torus_order3.msh            coarse order-3 torus, not optimized (has invalid elements)
//   torus_order3_optimized.msh  the same after Gmsh's high-order optimization
//   box_serendipity.msh         order-3 incomplete tetrahedra (Tetrahedron 16)
//   bump_order3.msh             one valid curved element whose Bernstein coefficients are
//                               not all positive (det J = (1 - 2u)^2 + 1/20): certified only
//                               after subdivision, Inconclusive with --max-depth 0
//   shell_order2.msh            a spherical shell (two boundary components), optimized
//   sphere_overlap_order1.msh   a sphere mesh and a copy moved by 1.6: boundaries cross
//   sphere_overlap_order2.msh   the same with curved (order-2) elements
#include <gmsh.h>

#include <iostream>
#include <string>
#include <vector>

#include "certify/io/msh_gmsh.h"
#include "tests/certify/gmsh_meshes.h"

namespace {

void write(const std::string& dir, const std::string& name) {
  bzg::test::write_msh(dir + "/" + name, 4.1, false);
}

// H(u, v, w) = (x(u), v, w) with x' = (1 - 2u)^2 + e, e = 1/20, as Lagrange nodes of order 3
// at the reference node positions Gmsh reports for type 29.
void bump_element() {
  gmsh::clear();
  gmsh::model::add("bump");
  gmsh::model::addDiscreteEntity(3, 1);
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(29, name, dim, order, num_nodes, local, primary);
  const double e = 1.0 / 20;
  std::vector<std::size_t> tags;
  std::vector<double> coords;
  for (int k = 0; k < num_nodes; ++k) {
    const double u = local[3 * k], v = local[3 * k + 1], w = local[3 * k + 2];
    tags.push_back(static_cast<std::size_t>(k + 1));
    coords.insert(coords.end(), {(1 + e) * u - 2 * u * u + 4.0 / 3 * u * u * u, v, w});
  }
  gmsh::model::mesh::addNodes(3, 1, tags, coords);
  gmsh::model::mesh::addElementsByType(1, 29, {1}, tags);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_gmsh_fixtures OUTDIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  bzg::GmshSession session;
  using bzg::test::MeshSpec;
  using bzg::test::Shape;
  bzg::test::make_mesh(MeshSpec{Shape::Torus, 3, false, 0.3, false});
  write(dir, "torus_order3.msh");
  bzg::test::make_mesh(MeshSpec{Shape::Torus, 3, true, 0.3, false});
  write(dir, "torus_order3_optimized.msh");
  bzg::test::make_mesh(MeshSpec{Shape::FilletedBox, 3, false, 0.5, true});
  write(dir, "box_serendipity.msh");
  bump_element();
  write(dir, "bump_order3.msh");
  bzg::test::make_mesh(MeshSpec{Shape::SphericalShell, 2, true, 0.5, false});
  write(dir, "shell_order2.msh");
  for (int order : {1, 2}) {
    bzg::test::make_mesh(MeshSpec{Shape::Sphere, order, order > 1, 1.0, false});
    bzg::test::add_shifted_copy(1.6, 0, 0);
    write(dir, "sphere_overlap_order" + std::to_string(order) + ".msh");
  }
  return 0;
}
