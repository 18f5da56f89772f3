// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg curved-layer`: the .msh it writes, read back with the Gmsh SDK, holds the face elements'
// exact Lagrange nodes rounded to doubles, in Gmsh's node order, and certifies.
#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "certify/checks/mesh_regularity.h"
#include "certify/io/msh_file.h"
#include "certify/io/msh_writer.h"
#include "reference/cli/curved_layer_command.h"
#include "reference/elements/face_element.h"
#include "reference/elements/lagrange_nodes.h"
#include "reference/patches/input_patches.h"

using namespace bzg;

TEST_CASE("curved-layer writes every face element of the octahedron, exactly rounded") {
  const std::string fixture = std::string(BZG_FIXTURES) + "/octahedron_quadratic.bv";
  const std::string prefix = (std::filesystem::temp_directory_path() / "bzg_test_layer").string();
  std::ostringstream out, err;
  REQUIRE(run_curved_layer(CurvedLayerOptions{fixture, prefix, "1"}, out, err) == ExitCode::Success);
  CHECK(err.str().empty());
  CHECK(out.str().find("16 (both sides)") != std::string::npos);

  const MshFile mesh = read_msh(prefix + ".msh");
  std::filesystem::remove(prefix + ".msh");
  REQUIRE(mesh.tetrahedra.size() == 1);
  const MshTetrahedra& block = mesh.tetrahedra.front();
  CHECK(block.type.gmsh_type == 11);  // 10-node tetrahedron
  REQUIRE(block.tags.size() == 16);

  // Element tag e + 1 is side e % 2 of patch e / 2 (the file holds them by side group).
  std::map<std::size_t, std::size_t> position;
  for (std::size_t i = 0; i < block.tags.size(); ++i) position[block.tags[i]] = i;

  // The same elements computed here, nodes rounded the same way, in Gmsh's order.
  const InputPatches in = input_patches(read_patch_file(fixture));
  const auto lattice = gmsh_tetrahedron_lattice(2);
  std::size_t e = 0;
  for (const InputPatch& p : in.patches) {
    for (const BezierTriangle& side : {p.net, reverse(p.net)}) {
      const auto h = strong_face_element(side);
      REQUIRE(h);
      const auto expected = rounded(lagrange_nodes(h->net, lattice));
      for (std::size_t k = 0; k < expected.size(); ++k)
        CHECK(mesh.coordinates[block.nodes[position.at(e + 1) * 10 + k]] == expected[k]);
      ++e;
    }
  }
  const auto r = certify::certify_mesh_regularity(mesh, {});
  CHECK(r.regular == 16);
}
