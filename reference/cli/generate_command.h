// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg generate KIND [NAME] --count K --seed S -o DIR`: the random and modelled inputs of
// Sec. 6.1 (Sets A-D, the models) and inputs wrong on purpose, as exact .bv files plus
// DIR/manifest.json (kind, seed, and per file the intended verdict, its reason, and what the
// exact validator said). Every kept valid instance was validated exactly (Sec. 3.2); every
// invalid one was rejected by the validator for its stated reason. The randomness is
// SplitMix64 (generators/exact_random.h) and the numbers exact rationals, so the same seed
// gives byte-identical files on every machine. Exit 0, 2 on usage or an unwritable DIR, 1 if
// an instance could not be made within its attempts (then nothing of the run, and no
// manifest, stays in DIR).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct GenerateOptions {
  std::string kind;   // set-a, set-b, set-c, set-d, model, invalid-*
  std::string model;  // for kind "model": rounded-cube, roof, torus, interface
  int count = 1;
  std::uint64_t seed = 1;
  std::string output;  // directory
  unsigned threads = 1;
  bool quiet = false;
};

// The kinds, for --help and the error on an unknown one.
const char* generate_kinds();

ExitCode run_generate(const GenerateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
