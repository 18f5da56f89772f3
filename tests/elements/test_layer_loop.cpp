// SPDX-License-Identifier: AGPL-3.0-or-later
// Algorithm 1's loop (Sec. 3.3, 4.5-4.6; Theorem 1): on valid fixtures and random valid
// inputs it finishes within the limits, and the certifier (the oracle, tests/support/
// layer_oracle.h) finds the written layer regular, conforming, free of overlaps and exactly
// tiling every input patch, with a free boundary of flat triangles forming a closed surface
// (Lemma 6). Iterations and subdivisions per cause are printed per case.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <iostream>
#include <string>

#include "generators/edge_generators.h"
#include "generators/guard_generators.h"
#include "generators/layer_generators.h"
#include "reference/cli/layer_output.h"
#include "reference/elements/layer_loop.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/validate.h"
#include "tests/support/layer_oracle.h"
#include "tests/support/rapidcheck_cases.h"

using namespace bzg;

namespace {

LoopLimits test_limits() {
  LoopLimits l;
  l.max_triangles = 4000;
  l.time_limit = std::chrono::seconds(120);
  return l;
}

LayerResult run_loop(const std::vector<BezierTriangle>& nets, const LoopLimits& limits = test_limits()) {
  return curved_layer_loop(nets, FaceElementOptions{1, input_length_unit(nets)}, limits);
}

std::string table_row(const LayerResult& r) {
  const LoopStats& s = r.stats;
  std::size_t inner = 0;
  for (const EdgeElement& e : r.layer.edge_elements) inner += e.kind == ElementKind::InnerEdge;
  return "T in " + std::to_string(s.triangles_in) + ", T out " + std::to_string(s.triangles_out) + ", FE " +
         std::to_string(r.layer.face_elements.size()) + ", IEE " + std::to_string(inner) + ", BEE " +
         std::to_string(r.layer.edge_elements.size() - inner) + "; rounds " + std::to_string(s.rounds) +
         ", edges popped " + std::to_string(s.edges_popped) + "; subdivisions: not strongly guardable " +
         std::to_string(s.subdivisions[0]) + ", uncoverable " + std::to_string(s.subdivisions[1]) + ", overlap " +
         std::to_string(s.subdivisions[2]);
}

std::vector<BezierTriangle> fixture_nets(const std::string& name) {
  return patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + name)));
}

// The layer of a complete loop, certified; returns the certificate for the report.
test::LayerCertificate certified(const LayerResult& r, const std::vector<BezierTriangle>& nets) {
  return test::certify_layer(exact_layer(r.layer, nets.front().degree()), nets);
}

}  // namespace

TEST_CASE("Algorithm 1 on the valid fixtures: a complete layer that the certifier certifies") {
  for (const std::string fixture : {"two_quadratic.bv", "cubic_triangle.bv", "three_on_an_edge.bv", "flat_square.bv",
                                    "corner_only.bv", "octahedron_quadratic.bv"}) {
    CAPTURE(fixture);
    const auto nets = fixture_nets(fixture);
    const LayerResult r = run_loop(nets);
    REQUIRE(r.outcome == LoopOutcome::Complete);
    MESSAGE(fixture << ": " << table_row(r));
    const auto c = certified(r, nets);
    CAPTURE(c);
    CHECK(c.ok());
    CHECK(c.elements == r.layer.face_elements.size() + r.layer.edge_elements.size());
    CHECK(r.layer.face_elements.size() == 2 * r.stats.triangles_out);
  }
}

TEST_CASE("regression: two patches sharing only a vertex, one edge hovering over the other's") {
  // Their boundary edges leave the shared vertex 0.57 degrees apart, in base planes 0.57
  // degrees apart: before each auxiliary triangle was kept off the other edge's cap wedge
  // (endpoint_constraints), the two triangles crossed at every level and the loop never ended.
  const auto nets = fixture_nets("vertex_near.bv");
  const LayerResult r = run_loop(nets);
  REQUIRE(r.outcome == LoopOutcome::Complete);
  MESSAGE("vertex_near.bv: " << table_row(r));
  CHECK(certified(r, nets).ok());
}

TEST_CASE("the octahedron needs subdivision, and every cause but one is counted where it happens") {
  // Its face elements (mu = 1) are tall enough that the two of each inner sector overlap, so
  // no edge is coverable before subdivision (test_curved_layer.cpp); the loop subdivides.
  const LayerResult r = run_loop(fixture_nets("octahedron_quadratic.bv"));
  REQUIRE(r.outcome == LoopOutcome::Complete);
  CHECK(r.stats.subdivisions[static_cast<std::size_t>(SubdivisionCause::Uncoverable)] > 0);
  CHECK(r.stats.triangles_out > r.stats.triangles_in);
  CHECK(r.layer.uncovered.empty());
  CHECK(r.overlaps.empty());
}

TEST_CASE("Lemma 12, measured: two close parallel triangles stop overlapping after a few rounds") {
  // Two flat unit triangles at heights 0 and 1/10. Planar face elements have the height
  // area / L (face_element.h), L = |bbox diagonal|_1 = 1 + 1 + 1/10: 0.24 > 1/10 for the
  // whole triangle, so the upper element of the lower triangle crosses the upper triangle's
  // lower element; each 1:4 split divides the height by 4 (area), so two levels suffice
  // (0.24 / 16 = 0.015 < 1/20, half the gap).
  std::vector<BezierTriangle> nets;
  for (const Scalar& z : {Scalar(0), rational(1, 10)}) {
    auto p = BezierTriangle::filled(1, Vec3{});
    p.at(0, 0) = Vec3(0, 0, z);
    p.at(1, 0) = Vec3(1, 0, z);
    p.at(0, 1) = Vec3(0, 1, z);
    nets.push_back(p);
  }
  const LayerResult r = run_loop(nets);
  REQUIRE(r.outcome == LoopOutcome::Complete);
  MESSAGE("two parallel triangles 1/10 apart: " << table_row(r) << ", disjointness passes "
                                                << r.stats.disjointness_passes);
  CHECK(r.stats.subdivisions[static_cast<std::size_t>(SubdivisionCause::Overlap)] > 0);
  CHECK(r.stats.disjointness_passes >= 2);
  CHECK(certified(r, nets).ok());
}

TEST_CASE("--no-subdivision: one round, what stands, and what is missing") {
  const auto nets = fixture_nets("octahedron_quadratic.bv");
  LoopLimits l = test_limits();
  l.subdivide = false;
  const LayerResult r = run_loop(nets, l);
  CHECK(r.outcome == LoopOutcome::Incomplete);
  CHECK(r.stats.triangles_out == 8u);
  CHECK(r.layer.uncovered.size() == 12u);
  CHECK(r.stats.subdivisions == std::array<std::size_t, kSubdivisionCauses>{});
}

TEST_CASE("limits stop the loop and say how far it got") {
  const auto nets = fixture_nets("octahedron_quadratic.bv");
  LoopLimits l;
  l.max_triangles = 10;
  const LayerResult r = run_loop(nets, l);
  CHECK(r.outcome == LoopOutcome::TriangleLimit);
  CHECK(r.last.triangles > 10u);
  CHECK(r.layer.face_elements.empty());
  LoopLimits t;
  t.time_limit = std::chrono::duration<double>(0);
  CHECK(run_loop(nets, t).outcome == LoopOutcome::TimeLimit);
}

namespace {

// Counts per property: how many cases needed subdivision, and for which causes.
struct Branches {
  std::size_t cases = 0, subdivided = 0;
  std::array<std::size_t, kSubdivisionCauses> by_cause{};
  void record(const LayerResult& r) {
    ++cases;
    subdivided += r.stats.triangles_out > r.stats.triangles_in;
    for (std::size_t c = 0; c < kSubdivisionCauses; ++c) by_cause[c] += r.stats.subdivisions[c] > 0;
    std::cout << "  " << table_row(r) << '\n';
  }
  void print(const char* what) const {
    std::cout << what << ": " << cases << " cases, " << subdivided << " subdivided; cases with subdivisions because "
              << "not strongly guardable " << by_cause[0] << ", uncoverable " << by_cause[1] << ", overlap "
              << by_cause[2] << '\n';
  }
};

// Termination (Theorem 1) within the limits, and the certificate of the written layer.
void require_certified_layer(const std::vector<BezierTriangle>& nets, Branches& branches) {
  const LayerResult r = run_loop(nets);
  RC_LOG() << table_row(r) << '\n';
  RC_ASSERT(r.outcome == LoopOutcome::Complete);
  const auto c = certified(r, nets);
  RC_LOG() << c << '\n';
  RC_ASSERT(c.ok());
  branches.record(r);
}

}  // namespace

TEST_CASE("property: a single strongly curved triangle (Fig. 12's spirit) gives a certified layer") {
  test::limit_rapidcheck_cases(30);
  Branches b;
  CHECK(rc::check("complete and certified", [&] {
    // Graphs over a rotated lattice triangle (regular and injective: valid), heights up to 2.
    require_certified_layer({*gen::graph_triangle(2, 3, {rational(1, 4), rational(1, 2), Scalar(1), Scalar(2)})}, b);
  }));
  b.print("single curved triangles");
  // Some case is subdivided; which cause is left to the draw: these graphs are mostly strongly
  // guardable, and requiring "not strongly guardable" failed a clean-clone run (0 of 30 with
  // seed 14523676059495615392, where 6 were subdivided as uncoverable).
  CHECK(b.subdivided > 0);
}

TEST_CASE("property: a fan of 2 to 4 patches on one edge gives a certified layer") {
  test::limit_rapidcheck_cases(30);
  Branches b;
  CHECK(rc::check("complete and certified", [&] {
    const int k = *rc::gen::inRange(2, 5);
    require_certified_layer(gen::edge_fan_case(k, 2).operator*().patches, b);
  }));
  b.print("fans of k = 2..4 patches");
  CHECK(b.by_cause[1] > 0);
}

TEST_CASE("property: a closed curved octahedron gives a certified layer") {
  test::limit_rapidcheck_cases(8);
  Branches b;
  CHECK(rc::check("valid input; complete and certified", [&] {
    const gen::ClosedPolyhedron c = *gen::curved_octahedron();
    const PatchMesh mesh = build_patch_mesh(c.patches);
    RC_ASSERT(is_closed(mesh));
    RC_ASSERT(validate_patches(c.patches, mesh, {}).verdict == Validity::Valid);
    require_certified_layer(c.patches, b);
  }));
  b.print("closed curved octahedra");
  CHECK(b.subdivided > 0);
}

// Found by this property (seed 9891163686279492868): the second triangle's plane holds one of
// the first's boundary edges, and away from the shared vertex an S of angle pi / 3 on the
// second's hovering edge crossed that edge at every level; S now keeps the input vertex's
// angle along the input edge (EndpointConstraints::max_tan2), and a cap wedge that meets S's
// plane along S's own chord no longer blocks S.
TEST_CASE("property: two triangles sharing only a vertex, the second just above the first, give a certified layer") {
  test::limit_rapidcheck_cases(6);
  Branches b;
  CHECK(rc::check("complete and certified", [&] {
    // The first flat in z = 0; the second has its other corners strictly above z = 0, so the two
    // meet only at the origin (valid), its edge to (1, 0, h) hovering over the first's x-edge.
    const Scalar h = *rc::gen::elementOf(std::vector<Scalar>{rational(1, 100), rational(1, 30), rational(1, 8)});
    const Scalar y = rational(*rc::gen::inRange(-8, 9), 8), z = rational(*rc::gen::inRange(1, 9), 40);
    const auto rot = gen::rational_rotation(rational(*rc::gen::inRange(-6, 7), 5), rational(*rc::gen::inRange(-6, 7), 5),
                                            rational(*rc::gen::inRange(-6, 7), 5));
    std::vector<BezierTriangle> nets;
    for (const std::array<Vec3, 2>& c : {std::array<Vec3, 2>{Vec3(1, 0, 0), Vec3(0, 1, 0)},
                                         std::array<Vec3, 2>{Vec3(rational(1, 2), y, z), Vec3(1, 0, h)}}) {
      auto p = BezierTriangle::filled(1, Vec3{});
      p.at(1, 0) = gen::apply(rot, c[0]);
      p.at(0, 1) = gen::apply(rot, c[1]);
      nets.push_back(p);
    }
    require_certified_layer(nets, b);
  }));
  b.print("triangles sharing a vertex");
}
