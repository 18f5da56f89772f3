// SPDX-License-Identifier: AGPL-3.0-or-later
// The instances of `bzg generate` (Sec. 6.1): one instance k of a kind from seed S, drawn from
// SplitMix64::stream(S, k), so instance k does not depend on the others, and checked by the
// exact validator of Sec. 3.2 (or, for invalid-text, by the .bv reader) before it is kept.
//   set-a  one cubic from a Fig. 12 template, each control point moved by up to 1/18 of the
//          control box per coordinate (under 10% of the box as a vector); kept if valid
//   set-b  10 Set A triangles, rotated, scaled (1/2..2) and placed in a box of side 6 so that
//          no two intersect (exact pair checks, then the whole set validated)
//   set-c  100 of them in a box of side 12
//   set-d  the closed bulged octahedron of 8 * 11^2 = 968 linear triangles, elevated to n in
//          [2, 5], every control point moved by up to 1/(10 n 11) per coordinate (under 20%/n
//          of a triangle's box); kept if valid
//   model  rounded-cube, roof, torus, interface (generators/patch_models.h); instance 0 as
//          modelled, later ones moved by a random similarity
//   invalid-*  generators/patch_invalid.h; kept if the validator reports the stated check
//   invalid-text  a valid patch's text with one defect (generators/bv_text.h); kept if the
//          reader refuses it with the stated message
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "generators/patch_invalid.h"

namespace bzg {

enum class SetKind { A, B, C, D, Model, Invalid, InvalidText };

struct GenerateKind {
  SetKind set = SetKind::A;
  std::string model;                                      // SetKind::Model
  patchgen::Defect defect = patchgen::Defect::Irregular;  // SetKind::Invalid
};

// "set-a", ..., "model" with a model name, "invalid-crossing", ...; nullopt if unknown.
std::optional<GenerateKind> parse_generate_kind(const std::string& kind, const std::string& model);

struct GeneratedInstance {
  bool made = false;
  std::string text;              // the .bv file
  std::string intended;          // "valid", "invalid", "unreadable"
  std::string reason;            // the construction and, for invalid inputs, the defect
  std::string validator;         // what the exact validator (or the reader) said
  std::string expected_message;  // invalid-text: what the reader's error must contain
  std::size_t patches = 0;       // Bezier triangles after reading
  int attempts = 0;
};

GeneratedInstance generate_instance(const GenerateKind& kind, std::uint64_t seed, std::uint64_t k,
                                    unsigned threads);

}  // namespace bzg
