// SPDX-License-Identifier: AGPL-3.0-or-later
// The normal field N = dP/du x dP/dv of a Bezier triangle as a Bezier triangle of vectors of
// degree 2(n - 1) (Sec. 3.2, "No Irregularity"), and the exact check that N != 0 on the
// closed triangle.
#pragma once

#include <optional>

#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"

namespace bzg {

// N's Bernstein coefficients: N_g = n^2 sum_{a+b=g} C(m,a) C(m,b) / C(2m,g) (Gamma0_a x Gamma1_b),
// m = n - 1, with trinomial C (product rule of the Bernstein basis).
TriangleNet<Vec3> normal_net(const BezierTriangle& p);

enum class Validity { Valid, Invalid, Inconclusive };
const char* to_string(Validity v);

struct PatchRegularity {
  Validity verdict = Validity::Inconclusive;
  // Invalid: a parameter point where N = 0 exactly, or, when N is confined to a line on a
  // piece and changes sign there, the two corners of that piece between which it vanishes.
  std::optional<ParamPoint> zero_at;
  std::optional<std::array<ParamPoint, 2>> sign_change;
  int depth = 0;
};

// Regular iff on every piece of a recursive 1:4 subdivision some direction d has d.N_g > 0
// for all coefficients (then N != 0 there). Stops at max_depth levels: Inconclusive.
PatchRegularity check_patch_regularity(const BezierTriangle& p, int max_depth);

}  // namespace bzg
