// SPDX-License-Identifier: AGPL-3.0-or-later
// The straight part (Sec. 4.4, Algorithm 5, Lemma 7; Theorem 2): TetGen between the curved
// layer's free boundary and the box, mapped back exactly, then Algorithm 5's splits and control
// points. The certifier is the oracle: the whole mesh of every fixture is certified (every
// element regular, facets conforming, no overlaps, injective, conforming to the patches).
#include <doctest/doctest.h>

#include <iostream>

#include "certify/checks/conformance.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "reference/cli/mesh_output.h"
#include "reference/patches/input_patches.h"
#include "reference/straight/volume_mesh.h"
#include "tests/support/layer_oracle.h"

using namespace bzg;

namespace {

std::vector<BezierTriangle> fixture_nets(const std::string& name) {
  return patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + name)));
}

VolumeMesh mesh(const std::vector<BezierTriangle>& nets, bool interior_only = false) {
  VolumeMeshOptions o;
  o.interior_only = interior_only;
  o.face = FaceElementOptions{1, input_length_unit(nets)};
  o.limits.max_triangles = 4000;
  return mesh_volume(nets, o);
}

}  // namespace

TEST_CASE("bzg mesh's volume mesh of every valid fixture is certified by the certifier") {
  for (const std::string fixture : {"cubic_triangle.bv", "two_quadratic.bv", "three_on_an_edge.bv", "flat_square.bv",
                                    "corner_only.bv", "polyhedron_quad.bv", "mixed_degrees.bv"}) {
    CAPTURE(fixture);
    const auto nets = fixture_nets(fixture);
    const VolumeMesh m = mesh(nets);
    REQUIRE(m.complete());
    const ExactMesh exact = exact_volume_mesh(m, nets.front().degree());
    const auto c = test::certify_layer(exact, nets);
    CAPTURE(c);
    CHECK(c.regular == c.elements);
    CHECK(c.facet_failures == 0);
    CHECK(c.overlaps == 0);
    CHECK(c.conformance == "ok");
    // The straight part fills the box: the mesh's boundary is the box's 12 or more triangles.
    CHECK(c.boundary_facets >= 12);
    CHECK(c.curved_boundary_facets == 0);
    CHECK(c.open_boundary_edges == 0);
    MESSAGE(fixture << ": " << m.domain.tets.size() << " TetGen tetrahedra, " << m.straight.nets.size()
                    << " straight elements (2:6 " << m.straight.facet_splits << ", 1:4 " << m.straight.element_splits
                    << "), restricted " << m.straight.restricted << ", base not guardable (Lemma 7's premise) "
                    << m.straight.lemma7_unproven);
    CHECK(m.straight.lemma7_unproven == 0);
  }
}

TEST_CASE("--interior-only: the inside of the closed octahedron, with the inner half of its layer") {
  const auto nets = fixture_nets("octahedron_quadratic.bv");
  const VolumeMesh m = mesh(nets, true);
  REQUIRE(m.complete());
  // Half of the layer: one face element per triangle, the edge elements on the inner side.
  CHECK(m.mesh_layer.face_elements.size() * 2 == m.layer.layer.face_elements.size());
  CHECK(m.mesh_layer.edge_elements.size() < m.layer.layer.edge_elements.size());
  const ExactMesh exact = exact_volume_mesh(m, nets.front().degree());
  const auto c = test::certify_layer(exact, nets);
  CAPTURE(c);
  CHECK(c.regular == c.elements);
  CHECK(c.facet_failures == 0);
  CHECK(c.overlaps == 0);
  CHECK(c.conformance == "ok");
  // The boundary is the octahedron itself: the face elements' bases, curved, one per triangle.
  CHECK(c.boundary_facets == m.layer.stats.triangles_out);
  CHECK(c.open_boundary_edges == 0);
}
