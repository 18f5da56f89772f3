// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "certify/io/patch_file.h"
#include "generators/core_generators.h"
#include "reference/core/subdivision.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"

using namespace bzg;

namespace {
std::vector<BezierTriangle> fixture_nets(const std::string& name) {
  std::vector<BezierTriangle> nets;
  for (const InputPatch& p :
       input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + name)).patches)
    nets.push_back(p.net);
  return nets;
}
}  // namespace

TEST_CASE("the curved octahedron is a closed manifold of Euler characteristic 2") {
  const PatchMesh m = build_patch_mesh(fixture_nets("octahedron_quadratic.bv"));
  const EdgeCounts c = count_edges(m);
  CHECK(m.vertices.size() == 6);
  CHECK(c.manifold == 12);
  CHECK(c.boundary == 0);
  CHECK(c.non_manifold == 0);
  CHECK(euler_characteristic(m) == 2);
  CHECK(is_closed(m));
  // Consistently oriented: each manifold edge is run once in each direction.
  for (const MeshEdge& e : m.edges) CHECK(e.uses[0].reversed != e.uses[1].reversed);
}

TEST_CASE("two adjacent quadratic patches share one edge (Fig. 2)") {
  const PatchMesh m = build_patch_mesh(fixture_nets("two_quadratic.bv"));
  const EdgeCounts c = count_edges(m);
  CHECK(c.manifold == 1);
  CHECK(c.boundary == 4);
  CHECK_FALSE(is_closed(m));
  CHECK(euler_characteristic(m) == 1);
}

TEST_CASE("three patches on one edge make a non-manifold edge (Fig. 21)") {
  const PatchMesh m = build_patch_mesh(fixture_nets("three_on_an_edge.bv"));
  CHECK(count_edges(m).non_manifold == 1);
  CHECK(count_edges(m).boundary == 6);
  for (const MeshEdge& e : m.edges)
    if (e.kind() == EdgeKind::NonManifold) CHECK(e.uses.size() == 3);
}

TEST_CASE("same corners, different inner control points: an error naming both patches") {
  const auto nets = fixture_nets("invalid/mismatched_edge.bv");
  try {
    build_patch_mesh(nets);
    FAIL("expected an AdjacencyError");
  } catch (const AdjacencyError& e) {
    CHECK(e.first_patch() == 0);
    CHECK(e.second_patch() == 1);
  }
  const PatchMesh m = build_patch_mesh(nets, LensPolicy::AllowLenses);
  CHECK(lens_edges(m).size() == 1);
  CHECK(count_edges(m).boundary == 6);
}

TEST_CASE("the teapot's handle ends are lenses; its body patches form a tube") {
  const auto nets = fixture_nets("teapot.bpt");
  CHECK_THROWS_AS(build_patch_mesh(nets), AdjacencyError);
  const std::vector<BezierTriangle> body(nets.begin() + 8, nets.begin() + 24);  // records 4-11
  const PatchMesh m = build_patch_mesh(body);
  CHECK(count_edges(m).non_manifold == 0);
  CHECK(count_edges(m).boundary == 8);  // two boundary circles of 4 cubic arcs each
  CHECK(euler_characteristic(m) == 0);  // an open tube (annulus)
}

TEST_CASE("the pieces of a 1:4 split form a conforming patch mesh") {
  CHECK(rc::check("4 triangles, 3 interior edges, 6 boundary edges, chi = 1",
                  [](BezierTriangle p) {
                    const int n = p.degree();  // distinct corners, by construction
                    p.at(0, 0) = Vec3(0, 0, 0);
                    p.at(n, 0) = Vec3(1, 0, 0);
                    p.at(0, n) = Vec3(0, 1, 0);
                    std::vector<BezierTriangle> nets;
                    for (const SubPatch& s : split_1to4(whole_patch(0, p))) nets.push_back(s.net);
                    const PatchMesh m = build_patch_mesh(nets, LensPolicy::AllowLenses);
                    const EdgeCounts c = count_edges(m);
                    RC_ASSERT(c.manifold == 3u);
                    RC_ASSERT(c.boundary == 6u);
                    RC_ASSERT(euler_characteristic(m) == 1);
                  }));
}
