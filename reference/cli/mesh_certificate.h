// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier (bzg_certify, the independent code: bzg may link it, it never links reference/)
// on the exact mesh `bzg mesh` made, as a library call, and on the double-rounded copy the .msh
// holds (Sec. 7.1: rounding can break regularity). "Certified" is the full certificate of
// bzg-certify: every element regular, facets conforming, no overlapping pair, injectivity, and
// conformance to the input patches.
#pragma once

#include <string>
#include <vector>

#include "certify/io/exact_mesh.h"
#include "certify/io/patch_file.h"

namespace bzg {

struct MeshCertificate {
  std::size_t elements = 0, regular = 0, irregular = 0, inconclusive = 0;
  std::size_t facet_failures = 0, overlapping_pairs = 0;
  std::string injectivity;  // "certified" or "not certified: ..."
  std::string conformance;  // "ok" or "failed"
  std::vector<std::string> problems;  // the first few failures, for the report
  double seconds = 0;
  bool certified() const {
    return elements > 0 && regular == elements && facet_failures == 0 && overlapping_pairs == 0 &&
           injectivity == "certified" && conformance == "ok";
  }
};

MeshCertificate certify_exact_mesh(const ExactMesh& mesh, const PatchFile& patches, unsigned threads);

// Regularity of the rounded mesh in a .msh file (elements, regular; the tags that are not).
struct RoundedCertificate {
  std::size_t elements = 0, regular = 0;
  std::vector<std::size_t> not_regular;  // element tags
};
RoundedCertificate certify_rounded_msh(const std::string& path, unsigned threads);

}  // namespace bzg
