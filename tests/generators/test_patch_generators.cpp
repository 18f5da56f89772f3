// SPDX-License-Identifier: AGPL-3.0-or-later
// The installed generators' own properties (issue 15): every generated valid input validates,
// every invalid one is rejected for its intended reason, and every mode holds, all decided by
// the reference's exact validator (Sec. 3.2) and guardability tests (Defs. 3-5).
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <algorithm>

#include "certify/io/input_error.h"

#include "generators/patch_generators.h"
#include "reference/guard/guardability.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/validate.h"

using namespace bzg;
using patchgen::Defect;
using patchgen::Mode;

namespace {

BezierTriangle to_net(const patchgen::Triangle& t) {
  std::vector<Vec3> pts;
  for (const auto& p : t.points) pts.emplace_back(p[0], p[1], p[2]);
  return BezierTriangle(t.degree, std::move(pts));
}

// The patches at one degree (the validator's precondition), validated exactly.
Validation validate(const std::vector<patchgen::Triangle>& ts) {
  int n = 1;
  for (const auto& t : ts) n = std::max(n, t.degree);
  std::vector<BezierTriangle> nets;
  for (const auto& t : ts) nets.push_back(to_net(patchgen::elevated_to(t, n)));
  return validate_patches(nets, build_patch_mesh(nets, LensPolicy::AllowLenses),
                          ValidationOptions{6, 1, nullptr});
}

std::string problems_text(const Validation& v) {
  std::string s;
  for (const InputProblem& p : v.problems)
    s += std::string(to_string(p.check)) + " (" + to_string(p.verdict) + "): " + p.location + '\n';
  return s;
}

}  // namespace

TEST_CASE("generators: each mode holds and the patch is valid or irregular as intended") {
  for (Mode mode : {Mode::StronglyGuardable, Mode::Guardable, Mode::Regular, Mode::NotGuardable,
                    Mode::Irregular}) {
    CHECK(rc::check(std::string("mode ") + to_string(mode), [mode] {
      const auto c = *patchgen::patch_case(mode, 1, 6);
      const BezierTriangle net = to_net(c.net);
      RC_TAG(c.family, "degree " + std::to_string(c.net.degree));
      const Validation v = validate({c.net});
      if (mode == Mode::Irregular) {
        RC_ASSERT(v.verdict == Validity::Invalid);
        RC_ASSERT(std::any_of(v.problems.begin(), v.problems.end(), [](const InputProblem& p) {
          return p.check == InputCheck::Irregularity && p.verdict == Validity::Invalid;
        }));
        return;
      }
      if (v.verdict != Validity::Valid) RC_FAIL(problems_text(v));
      if (mode == Mode::StronglyGuardable) RC_ASSERT(is_strongly_guardable(net));
      if (mode == Mode::Guardable) {
        RC_ASSERT(is_guardable(net));
        RC_TAG(is_strongly_guardable(net) ? "also strongly guardable" : "not strongly guardable");
      }
      if (mode == Mode::NotGuardable) RC_ASSERT(!is_guardable(net));
      if (mode == Mode::Regular) RC_TAG(is_guardable(net) ? "guardable" : "not guardable");
    }));
  }
}

TEST_CASE("generators: fans of k patches on one edge are valid, the edge shared by all k") {
  CHECK(rc::check("fan valid", [] {
    const auto f = *patchgen::fan_gen(1, 5, 3);
    RC_TAG("k " + std::to_string(f.patches.size()),
           "degree " + std::to_string(f.patches[0].degree));
    const Validation v = validate(f.patches);
    if (v.verdict != Validity::Valid) RC_FAIL(problems_text(v));
    std::vector<BezierTriangle> nets;
    for (const auto& t : f.patches) nets.push_back(to_net(t));
    const PatchMesh mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
    const auto k = f.patches.size();
    const auto on_k = std::count_if(mesh.edges.begin(), mesh.edges.end(),
                                    [&](const MeshEdge& e) { return e.uses.size() == k; });
    const long expected = k == 1 ? 3 : 1;
    RC_ASSERT(on_k == expected);
  }));
}

TEST_CASE("generators: closed meshes are valid and closed") {
  CHECK(rc::check("closed mesh valid", [] {
    const auto c = *patchgen::closed_mesh_gen(3);
    RC_TAG("m " + std::to_string(c.subdivision), "degree " + std::to_string(c.patches[0].degree));
    const Validation v = validate(c.patches);
    if (v.verdict != Validity::Valid) RC_FAIL(problems_text(v));
    std::vector<BezierTriangle> nets;
    for (const auto& t : c.patches) nets.push_back(to_net(t));
    const PatchMesh mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
    RC_ASSERT(std::all_of(mesh.edges.begin(), mesh.edges.end(),
                          [](const MeshEdge& e) { return e.uses.size() == 2; }));
  }));
}

TEST_CASE("generators: every invalid input is rejected for its intended reason") {
  for (Defect d : patchgen::all_defects()) {
    CHECK(rc::check(std::string("invalid ") + to_string(d), [d] {
      const auto c = *patchgen::invalid_gen(d);
      RC_TAG("degree " + std::to_string(c.patches[0].degree));
      const Validation v = validate(c.patches);
      RC_ASSERT(v.verdict != Validity::Valid);
      const bool found =
          std::any_of(v.problems.begin(), v.problems.end(), [&](const InputProblem& p) {
            return std::string(to_string(p.check)) == patchgen::expected_check(d);
          });
      if (!found)
        RC_FAIL("expected " + std::string(patchgen::expected_check(d)) + ", got\n" +
                problems_text(v));
      RC_TAG(v.verdict == Validity::Invalid ? "proven invalid" : "inconclusive");
    }));
  }
}

TEST_CASE("generators: Cayley rotations are exact rotations") {
  CHECK(rc::check("R^T R = I, det R = 1", [] {
    const auto r = *patchgen::rotation_gen();
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) {
        mpq_class dot = 0;
        for (std::size_t k = 0; k < 3; ++k) dot += r[a][k] * r[b][k];
        RC_ASSERT(dot == (a == b ? 1 : 0));
      }
    const mpq_class det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                          r[1][0] * (r[0][1] * r[2][2] - r[0][2] * r[2][1]) +
                          r[2][0] * (r[0][1] * r[1][2] - r[0][2] * r[1][1]);
    RC_ASSERT(det == 1);
    RC_TAG(r[0][0].get_den() == 1 && r[1][1].get_den() == 1 ? "lattice" : "non-lattice");
  }));
}

TEST_CASE(
    "generators: .bv text reads back to the same exact patches, and each text defect is refused") {
  CHECK(rc::check("round trip and defects", [] {
    const auto c = *patchgen::patch_case(Mode::Regular, 1, 4);
    const std::string text = patchgen::bv_text(std::vector<patchgen::Triangle>{c.net});
    const PatchFile f = parse_bv(text, "gen.bv");
    RC_ASSERT(f.records.size() == 1u);
    RC_ASSERT(f.records[0].points == c.net.points);
    const auto which = static_cast<std::size_t>(
        *rc::gen::inRange<int>(0, static_cast<int>(patchgen::text_defect_names().size())));
    const auto bad =
        patchgen::text_defect(text, which, static_cast<std::size_t>(*rc::gen::inRange(0, 100)));
    RC_TAG(bad.name);
    try {
      parse_bv(bad.text, "bad.bv");
      RC_FAIL("accepted: " + bad.name);
    } catch (const InputError& e) {
      if (std::string(e.what()).find(bad.expected) == std::string::npos)
        RC_FAIL(bad.name + ": '" + e.what() + "' lacks '" + bad.expected + "'");
    }
  }));
}
