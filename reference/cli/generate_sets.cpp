// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/generate_sets.h"

#include <algorithm>

#include "certify/io/input_error.h"
#include "certify/io/patch_file.h"
#include "generators/bv_text.h"
#include "generators/patch_meshes.h"
#include "generators/patch_models.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/validate.h"

namespace bzg {

using patchgen::SplitMix64;
using patchgen::Triangle;

std::optional<GenerateKind> parse_generate_kind(const std::string& kind, const std::string& model) {
  if (kind == "set-a") return GenerateKind{SetKind::A, "", {}};
  if (kind == "set-b") return GenerateKind{SetKind::B, "", {}};
  if (kind == "set-c") return GenerateKind{SetKind::C, "", {}};
  if (kind == "set-d") return GenerateKind{SetKind::D, "", {}};
  if (kind == "invalid-text") return GenerateKind{SetKind::InvalidText, "", {}};
  if (kind == "model") {
    const auto& names = patchgen::model_names();
    if (std::find(names.begin(), names.end(), model) == names.end()) return std::nullopt;
    return GenerateKind{SetKind::Model, model, {}};
  }
  for (patchgen::Defect d : patchgen::all_defects())
    if (kind == std::string("invalid-") + patchgen::to_string(d))
      return GenerateKind{SetKind::Invalid, "", d};
  return std::nullopt;
}

namespace {

struct Checked {
  Validation validation;
  std::size_t patches = 0;
};

// The file as `bzg validate` reads it: text -> records -> triangles of one degree -> Sec. 3.2.
Checked validate_text(const std::string& text, unsigned threads) {
  const InputPatches in = input_patches(parse_bv(text, "generated.bv"));
  const std::vector<BezierTriangle> nets = patch_nets(in);
  return {validate_patches(nets, build_patch_mesh(nets, LensPolicy::AllowLenses),
                           ValidationOptions{6, threads, nullptr}),
          nets.size()};
}

// "valid", or the verdict and the distinct checks that reported problems, in order.
std::string summary(const Validation& v) {
  std::string s = to_string(v.verdict);
  std::vector<std::string> checks;
  for (const InputProblem& p : v.problems) {
    const std::string c = std::string(to_string(p.check)) +
                          (p.verdict == Validity::Inconclusive ? " (inconclusive)" : "");
    if (std::find(checks.begin(), checks.end(), c) == checks.end()) checks.push_back(c);
  }
  for (std::size_t i = 0; i < checks.size(); ++i) s += (i == 0 ? ": " : ", ") + checks[i];
  return s;
}

bool is_valid(const std::vector<Triangle>& ts, unsigned threads) {
  return validate_text(patchgen::bv_text(ts), threads).validation.verdict == Validity::Valid;
}

// Set A: a template (Fig. 12) with every control point moved by up to 1/18 of its box per
// coordinate, drawn until valid (at most 200 draws).
std::optional<Triangle> set_a_triangle(SplitMix64& s, std::string& name, int& attempts) {
  const auto& names = patchgen::template_names();
  for (attempts = 1; attempts <= 200; ++attempts) {
    name = names[static_cast<std::size_t>(s.in_range(0, static_cast<long>(names.size())))];
    Triangle t = patchgen::perturbed(s, patchgen::template_patch(name), patchgen::rational(1, 18));
    if (is_valid({t}, 1)) return t;
  }
  return std::nullopt;
}

bool boxes_overlap(const patchgen::Box& a, const patchgen::Box& b) {
  for (std::size_t k = 0; k < 3; ++k)
    if (a.max[k] < b.min[k] || b.max[k] < a.min[k]) return false;
  return true;
}

// Sets B and C: `count` Set A triangles, each rotated, scaled by 1/2..2 and placed in the box
// [0, side]^3, a placement redrawn (at most 100 times) while it meets a placed triangle: the
// exact check of the pair, only where their control boxes overlap.
std::optional<std::vector<Triangle>> placed_set(SplitMix64& s, int count, long side,
                                                std::string& note) {
  std::vector<Triangle> placed;
  std::vector<patchgen::Box> boxes;
  int redraws = 0;
  for (int i = 0; i < count; ++i) {
    SplitMix64 sub = SplitMix64::stream(s.next(), static_cast<std::uint64_t>(i));
    std::string name;
    int tries = 0;
    const auto t = set_a_triangle(sub, name, tries);
    if (!t) return std::nullopt;
    bool ok = false;
    for (int attempt = 0; attempt < 100 && !ok; ++attempt, ++redraws) {
      patchgen::Motion m = patchgen::random_motion(sub, 0);
      m.scale = patchgen::rational(sub.in_range(2, 9), 4);
      for (auto& x : m.shift) x = patchgen::rational(sub.in_range(0, 16 * side + 1), 16);
      const Triangle moved = m.apply(*t);
      const patchgen::Box box = patchgen::control_box({moved});
      ok = true;
      for (std::size_t j = 0; j < placed.size() && ok; ++j)
        ok = !boxes_overlap(box, boxes[j]) || is_valid({placed[j], moved}, 1);
      if (ok) {
        placed.push_back(moved);
        boxes.push_back(box);
      }
    }
    if (!ok) return std::nullopt;
  }
  note = std::to_string(count) + " Set A triangles in [0, " + std::to_string(side) + "]^3, " +
         std::to_string(redraws - count) + " placements redrawn";
  return placed;
}

GeneratedInstance finish(GeneratedInstance g, const std::string& text, unsigned threads) {
  g.text = text;
  const Checked c = validate_text(text, threads);
  g.patches = c.patches;
  g.validator = summary(c.validation);
  g.made = c.validation.verdict == Validity::Valid;
  return g;
}

GeneratedInstance valid_instance(const GenerateKind& kind, SplitMix64& s, std::uint64_t k,
                                 unsigned threads) {
  GeneratedInstance g;
  g.intended = "valid";
  if (kind.set == SetKind::A) {
    std::string name;
    const auto t = set_a_triangle(s, name, g.attempts);
    g.reason = "template " + name + ", control points moved by up to 1/18 of the box";
    if (!t) return g;
    return finish(g, patchgen::bv_text(std::vector<Triangle>{*t}, "set-a " + name), 1);
  }
  if (kind.set == SetKind::B || kind.set == SetKind::C) {
    const bool b = kind.set == SetKind::B;
    for (g.attempts = 1; g.attempts <= 5; ++g.attempts) {
      const auto set = placed_set(s, b ? 10 : 100, b ? 6 : 12, g.reason);
      if (!set) continue;
      g = finish(g, patchgen::bv_text(*set, b ? "set-b" : "set-c"), threads);
      if (g.made) return g;
    }
    return g;
  }
  if (kind.set == SetKind::D) {
    for (g.attempts = 1; g.attempts <= 5; ++g.attempts) {
      const int n = static_cast<int>(s.in_range(2, 6));
      const auto mesh = patchgen::closed_mesh(s, 11, n, patchgen::rational(1, 10 * n * 11));
      g.reason = "closed bulged octahedron, 968 triangles, degree " + std::to_string(n) +
                 ", control points moved by up to 1/(10 n 11)";
      g = finish(g, patchgen::bv_text(mesh, "set-d"), threads);
      if (g.made) return g;
    }
    return g;
  }
  // A model; instance 0 as modelled, later ones moved.
  std::vector<RawPatch> records = patchgen::model(kind.model);
  if (k > 0) {
    const patchgen::Motion m = patchgen::random_motion(s, 4);
    for (RawPatch& r : records)
      for (RawPoint& p : r.points) p = m.apply(p);
  }
  g.attempts = 1;
  g.reason = "model " + kind.model + (k > 0 ? ", moved by a random similarity" : "");
  return finish(g, patchgen::bv_text(records, "model " + kind.model), threads);
}

GeneratedInstance invalid_instance(const GenerateKind& kind, SplitMix64& s, unsigned threads) {
  GeneratedInstance g;
  g.intended = "invalid";
  const std::string expected = patchgen::expected_check(kind.defect);
  for (g.attempts = 1; g.attempts <= 20; ++g.attempts) {
    const patchgen::InvalidCase c = patchgen::invalid_case(s, kind.defect);
    g.reason =
        std::string(patchgen::to_string(kind.defect)) + " (" + c.note + "): expect " + expected;
    g.text =
        patchgen::bv_text(c.patches, std::string("invalid-") + patchgen::to_string(kind.defect));
    const Checked checked = validate_text(g.text, threads);
    g.patches = checked.patches;
    g.validator = summary(checked.validation);
    for (const InputProblem& p : checked.validation.problems)
      if (to_string(p.check) == expected && p.verdict == Validity::Invalid) g.made = true;
    if (g.made) return g;
  }
  return g;
}

GeneratedInstance text_instance(SplitMix64& s) {
  GeneratedInstance g;
  g.intended = "unreadable";
  g.attempts = 1;
  const int n = static_cast<int>(s.in_range(1, 5));
  const std::string good =
      patchgen::bv_text(std::vector<Triangle>{patchgen::patch(s, patchgen::Mode::Regular, n).net});
  const auto which = static_cast<std::size_t>(
      s.in_range(0, static_cast<long>(patchgen::text_defect_names().size())));
  const patchgen::TextDefect d =
      patchgen::text_defect(good, which, static_cast<std::size_t>(s.in_range(0, 1000)));
  g.text = d.text;
  g.reason = d.name;
  g.expected_message = d.expected;
  try {
    parse_bv(d.text, "generated.bv");
    g.validator = "read without error";
  } catch (const InputError& e) {
    g.validator = e.what();
    g.made = g.validator.find(d.expected) != std::string::npos;
  }
  return g;
}

}  // namespace

GeneratedInstance generate_instance(const GenerateKind& kind, std::uint64_t seed, std::uint64_t k,
                                    unsigned threads) {
  SplitMix64 s = SplitMix64::stream(seed, k);
  if (kind.set == SetKind::Invalid) return invalid_instance(kind, s, threads);
  if (kind.set == SetKind::InvalidText) return text_instance(s);
  return valid_instance(kind, s, k, threads);
}

}  // namespace bzg
