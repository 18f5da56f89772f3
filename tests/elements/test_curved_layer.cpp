// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg curved-layer`: the .msh it writes, read back with the Gmsh SDK, holds every face and
// edge element of the layer (exact Lagrange nodes rounded to doubles, Gmsh's node order),
// grouped by kind; every element is regular for the certifier and for Gmsh's own Jacobian
// check (AnalyseMeshQuality).
#include <doctest/doctest.h>
#include <unistd.h>
#include <rapidcheck.h>
#include <gmsh.h>

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "certify/checks/mesh_regularity.h"
#include "certify/io/msh_gmsh.h"
#include "certify/io/msh_writer.h"
#include "reference/cli/curved_layer_command.h"
#include "reference/elements/curved_layer.h"
#include "reference/elements/lagrange_nodes.h"
#include "reference/patches/input_patches.h"
#include "tests/certify/gmsh_meshes.h"

using namespace bzg;

namespace {

// The files a run writes (PREFIX.msh, PREFIX.bzg), removed when the last copy of its
// Written goes, whether the test case passed or not.
struct RemovedAtEnd {
  std::string prefix;
  ~RemovedAtEnd() {
    std::error_code ignored;
    for (const char* extension : {".msh", ".bzg"})
      std::filesystem::remove(prefix + extension, ignored);
  }
};

struct Written {
  CurvedLayer layer;
  std::string out;
  std::string path;
  int degree = 0;
  std::shared_ptr<RemovedAtEnd> files;
};

Written run(const std::string& fixture) {
  const std::string input = std::string(BZG_FIXTURES) + "/" + fixture;
  const std::string prefix =
      (std::filesystem::temp_directory_path() / ("bzg_test_layer_" + std::to_string(::getpid()) + "_" + fixture)).string();
  const auto files = std::make_shared<RemovedAtEnd>(RemovedAtEnd{prefix});
  std::ostringstream out, err;
  CurvedLayerOptions command;
  command.input = input;
  command.prefix = prefix;
  command.no_subdivision = true;  // the layer of the input as it stands, as build_curved_layer makes it
  command.skip_validation = true;
  command.quiet = true;
  // Exit 0 when the layer as it stands is complete, 1 when something is missing; written both ways.
  const ExitCode code = run_curved_layer(command, out, err);
  REQUIRE((code == ExitCode::Success || code == ExitCode::CheckFailed));
  CHECK(err.str().empty());
  const InputPatches in = input_patches(read_patch_file(input));
  const std::vector<BezierTriangle> nets = patch_nets(in);
  const FaceElementOptions options{1, input_length_unit(nets)};
  return {build_curved_layer(nets, build_patch_mesh(nets, LensPolicy::AllowLenses), options),
          out.str(), prefix + ".msh", in.degree, files};
}

// Element tag -> physical group name, from the file.
std::map<std::size_t, std::string> groups_by_tag(const std::string& path) {
  GmshSession session;
  gmsh::open(path);
  std::map<std::size_t, std::string> out;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 3);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> tags, nodes;
      gmsh::model::mesh::getElements(types, tags, nodes, 3, entity);
      for (const auto& block : tags)
        for (std::size_t t : block) out[t] = name;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("curved-layer writes the whole layer of two quadratic patches, exactly rounded, by kind") {
  const Written w = run("two_quadratic.bv");
  // Two patches, one shared edge and four boundary edges, all coverable.
  REQUIRE(w.layer.uncovered.empty());
  REQUIRE(w.layer.face_elements.size() == 4u);
  const std::size_t total = w.layer.face_elements.size() + w.layer.edge_elements.size();
  const MshFile mesh = read_msh(w.path);
  REQUIRE(mesh.tetrahedra.size() == 1);
  const MshTetrahedra& block = mesh.tetrahedra.front();
  CHECK(block.type.gmsh_type == 11);  // 10-node tetrahedron
  REQUIRE(block.tags.size() == total);
  std::map<std::size_t, std::size_t> position;
  for (std::size_t i = 0; i < block.tags.size(); ++i) position[block.tags[i]] = i;

  // Tag t + 1 is element t of the layer: face elements, then edge elements.
  const auto lattice = gmsh_tetrahedron_lattice(w.degree);
  std::vector<const BezierTet*> nets;
  for (const FaceElement& f : w.layer.face_elements) nets.push_back(&f.net);
  for (const EdgeElement& e : w.layer.edge_elements) nets.push_back(&e.net);
  for (std::size_t t = 0; t < nets.size(); ++t) {
    const auto expected = rounded(lagrange_nodes(*nets[t], lattice));
    for (std::size_t k = 0; k < expected.size(); ++k)
      CHECK(mesh.coordinates[block.nodes[position.at(t + 1) * expected.size() + k]] == expected[k]);
  }
  const auto names = groups_by_tag(w.path);
  REQUIRE(names.size() == total);
  std::map<std::string, std::size_t> per_group;
  for (const auto& [tag, name] : names) ++per_group[name];
  CHECK(per_group["Face +n"] == 2u);
  CHECK(per_group["Face -n"] == 2u);
  std::size_t inner = 0, aux = 0;
  for (const EdgeElement& e : w.layer.edge_elements) {
    inner += e.kind == ElementKind::InnerEdge;
    aux += e.role == EdgeElementRole::Auxiliary;
  }
  CHECK(per_group["InnerEdge"] == inner);
  CHECK(per_group["BoundaryEdge auxiliary"] == aux);
  CHECK(aux == 8u);  // K and K' on each of the four boundary edges (Algorithm 4)
  CHECK(per_group["BoundaryEdge"] == w.layer.edge_elements.size() - inner - aux);

  const auto r = certify::certify_mesh_regularity(mesh, {});
  CHECK(r.regular == total);
}

TEST_CASE("curved-layer: Gmsh's own Jacobian check finds every element of the layers valid") {
  for (const char* fixture : {"two_quadratic.bv", "cubic_triangle.bv", "three_on_an_edge.bv", "bicubic.bv"}) {
    CAPTURE(fixture);
    const Written w = run(fixture);
    GmshSession session;
    gmsh::open(w.path);
    const auto ratio = test::gmsh_jacobian_ratio();
    CHECK(ratio.size() == w.layer.face_elements.size() + w.layer.edge_elements.size());
    for (const auto& [tag, r] : ratio) {
      CAPTURE(tag);
      CHECK(r > 0);
    }
  }
}

TEST_CASE("curved-layer lists uncovered edges with their reason") {
  // The octahedron's face elements (mu = 1) are tall enough that the two of each inner sector
  // overlap: no edge is coverable before subdivision (Algorithm 1 would split; Lemma 12).
  const Written w = run("octahedron_quadratic.bv");
  CHECK(w.layer.uncovered.size() == 12u);
  CHECK(w.out.find("uncovered edges        12") != std::string::npos);
  CHECK(w.out.find("face elements of the sector overlap") != std::string::npos);
}

TEST_CASE("lagrange_nodes (integer Bernstein sums) = evaluate at every lattice point, exactly") {
  CHECK(rc::check("the same canonical rationals as rational de Casteljau", [] {
    const int n = *rc::gen::inRange(1, 7);
    std::vector<Vec3> points;
    const auto coordinate = [] {
      // Denominators differ per point and coordinate, so the common scale D_c matters.
      return rational(*rc::gen::inRange(-50, 51), *rc::gen::inRange(1, 40));
    };
    for (std::size_t i = 0; i < static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6); ++i)
      points.push_back(Vec3(coordinate(), coordinate(), coordinate()));
    const BezierTet h(n, points);
    std::vector<std::array<int, 3>> lattice;
    for_each_tet_index(n, [&](int i, int j, int k) { lattice.push_back({i, j, k}); });
    const std::vector<Vec3> nodes = lagrange_nodes(h, lattice);
    RC_TAG(n);
    RC_ASSERT(nodes.size() == lattice.size());
    for (std::size_t t = 0; t < lattice.size(); ++t) {
      const auto& a = lattice[t];
      RC_ASSERT(nodes[t] == evaluate(h, rational(a[0], n), rational(a[1], n), rational(a[2], n)));
    }
    // The output path rounds the unreduced fractions: the same doubles as the exact nodes.
    const auto doubles = rounded_lagrange_nodes(h, lattice);
    RC_ASSERT(doubles.size() == nodes.size());
    for (std::size_t t = 0; t < nodes.size(); ++t)
      RC_ASSERT((doubles[t] == std::array<double, 3>{nearest_double_reference(nodes[t].x),
                                                     nearest_double_reference(nodes[t].y),
                                                     nearest_double_reference(nodes[t].z)}));
  }));
}
