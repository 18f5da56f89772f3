// SPDX-License-Identifier: AGPL-3.0-or-later
// The input conditions of Sec. 3.2 for a whole patch set: no irregularity, no intersection, no
// degeneracy. Three-valued like the certifier: Valid, Invalid (with a witness), Inconclusive.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reference/core/param_domain.h"
#include "reference/patches/patch_mesh.h"
#include "reference/validate/normal_net.h"

namespace bzg {

enum class InputCheck { Irregularity, Intersection, Degeneracy };
const char* to_string(InputCheck c);

// The witness of a problem, for reports a program reads (the location text says the same).
struct ProblemWitness {
  std::optional<Vec3> point;           // where, in space
  bool exact = false;                  // point is exact; else a proven zero is within 2^-24
                                       // (in parameters) of the parameters below
  std::vector<ParamPoint> parameters;  // one per patch of the problem, in its domain (a
                                       // self-intersection: two, both in the patch's domain)
  std::vector<ParamTriangle> pieces;   // Inconclusive: the unresolved sub-patch domains
};

struct InputProblem {
  InputCheck check = InputCheck::Irregularity;
  Validity verdict = Validity::Invalid;  // Invalid or Inconclusive
  std::vector<std::size_t> patches;      // one (irregularity, self-intersection) or two
  std::string location;                  // where, in parameters and space
  ProblemWitness witness;
};

struct ValidationOptions {
  int max_depth = 6;     // subdivision levels per check
  unsigned threads = 1;  // pairs are checked in parallel; the result does not depend on it
  std::function<void(std::size_t done, std::size_t total)> progress;  // pairs checked, if set
};

struct Validation {
  Validity verdict = Validity::Valid;
  std::vector<InputProblem> problems;
  std::size_t pairs_checked = 0;         // candidate pairs (overlapping boxes)
  std::size_t pairs_skipped = 0;         // pairs with an irregular patch: not checked further
  std::size_t patches_self_checked = 0;  // regular patches checked against themselves
};

// Precondition: all patches have the same degree; mesh is their patch mesh (lenses allowed).
Validation validate_patches(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                            const ValidationOptions& options);

}  // namespace bzg
