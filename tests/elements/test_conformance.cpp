// SPDX-License-Identifier: AGPL-3.0-or-later
// Conformance (Certifier II): meshes whose facets are exact de Casteljau sub-patches of a
// fixture's patches certify against it; one facet from a different split fails. The elements
// are face elements built by reference/; the check is the certifier's own.
#include <doctest/doctest.h>

#include <filesystem>

#include "certify/checks/conformance.h"
#include "certify/io/exact_mesh.h"
#include "reference/core/subdivision.h"
#include "reference/elements/face_element.h"
#include "reference/patches/input_patches.h"
#include "tests/support/certify_oracle.h"

using namespace bzg;

namespace {

const std::string kFixture = std::string(BZG_FIXTURES) + "/cubic_triangle.bv";

std::array<std::array<mpq_class, 2>, 3> corners_of(const ParamTriangle& t) {
  return {std::array<mpq_class, 2>{t[0].u, t[0].v}, {t[1].u, t[1].v}, {t[2].u, t[2].v}};
}

// Face elements on the four 1:4 pieces of the cubic fixture, each base tagged with patch 0.
ExactMesh face_layer(const std::vector<SubPatch>& pieces) {
  ExactMesh m;
  m.degree = 3;
  std::size_t tag = 1;
  for (const SubPatch& s : pieces) {
    const auto h = face_element(s.net, {0});
    REQUIRE(h);
    ExactElement e{tag, "face", {}};
    for (const Vec3& p : h->net.points()) e.points.push_back(RawPoint{p.x, p.y, p.z});
    m.elements.push_back(e);
    m.facets.push_back(PatchFacet{tag, 2, 0, corners_of(s.domain)});
    ++tag;
  }
  return m;
}

certify::Conformance conformance(const ExactMesh& m) {
  std::vector<certify::ElementNet> nets;
  for (const ExactElement& e : m.elements) nets.push_back(certify::ElementNet{m.degree, e.points});
  return certify::check_conformance(m, nets, certify::patch_triangles(read_patch_file(kFixture)));
}

std::vector<SubPatch> split_pieces() {
  const InputPatches in = input_patches(read_patch_file(kFixture));
  const auto pieces = split_1to4(whole_patch(0, in.patches[0].net));
  return {pieces.begin(), pieces.end()};
}

}  // namespace

TEST_CASE("exact de Casteljau sub-patches of the fixture conform to it") {
  const ExactMesh m = face_layer(split_pieces());
  const auto c = conformance(m);
  CHECK(c.verdict == "ok");
  CHECK(c.problems.empty());
  for (const ExactElement& e : m.elements) {
    certify::ElementNet net{3, e.points};
    CHECK(certify::certify_regularity(net).verdict == certify::Verdict::Regular);
  }
}

TEST_CASE("one facet from a different split does not conform") {
  auto pieces = split_pieces();
  // Replace the middle piece by the first half of a 1:2 split of the whole patch.
  const InputPatches in = input_patches(read_patch_file(kFixture));
  pieces[3] = split_1to2(whole_patch(0, in.patches[0].net), 0)[0];
  const auto c = conformance(face_layer(pieces));
  CHECK(c.verdict == "failed");
}

TEST_CASE("a facet tagged with the wrong parameter triangle or patch, or missing, fails") {
  ExactMesh m = face_layer(split_pieces());
  SUBCASE("wrong parameter triangle") { std::swap(m.facets[0].corners, m.facets[1].corners); }
  SUBCASE("wrong patch") { m.facets[2].patch = 1; }
  SUBCASE("an element deleted") {
    m.elements.pop_back();
    m.facets.pop_back();
  }
  CHECK(conformance(m).verdict == "failed");
}

TEST_CASE("the exact format round-trips") {
  const ExactMesh m = face_layer(split_pieces());
  const std::string path = (std::filesystem::temp_directory_path() / "bzg_test_mesh.bzg").string();
  write_exact_mesh(path, m);
  const ExactMesh back = read_exact_mesh(path);
  std::filesystem::remove(path);
  REQUIRE(back.elements.size() == m.elements.size());
  CHECK(back.degree == 3);
  for (std::size_t i = 0; i < m.elements.size(); ++i) {
    CHECK(back.elements[i].points == m.elements[i].points);
    CHECK(back.elements[i].kind == "face");
  }
  REQUIRE(back.facets.size() == m.facets.size());
  CHECK(back.facets[3].corners == m.facets[3].corners);
  CHECK(conformance(back).verdict == "ok");
}
