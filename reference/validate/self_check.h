// SPDX-License-Identifier: AGPL-3.0-or-later
// "No Intersection" (Sec. 3.2) for one patch against itself. The paper's patches are
// injective (Set A, Sec. 6.1: "regular and injective"; Lemma 12 needs a non-intersecting
// surface), and regularity alone is only local injectivity: a regular patch can pass through
// itself. Pieces of a recursive 1:4 subdivision are either certified injective, or split, and
// every pair of their four children is checked as a pair of patches (pair_check.h) sharing the
// sub-edge or corner they have in common; two points of the patch are either in one certified
// piece or, at some level, in two siblings whose pair check covers them.
#pragma once

#include "reference/validate/pair_check.h"

namespace bzg {

// Certificate that t is injective: every cross product of a blue and a red vector,
// Gamma0_i x Gamma1_j, lies in one open half-space m.(.) > 0. By the blossom,
// t(x) - t(y) = du U + dv V with (du, dv) = x - y, U in n hull(Gamma0), V in n hull(Gamma1)
// (the telescoping of shared_edge_certificate); m.(U x V) > 0 (bilinear, positive on all
// vertex pairs) makes U, V independent, so t(x) = t(y) forces du = dv = 0.
bool injectivity_certificate(const BezierTriangle& t);

// Precondition: p is regular (check_patch_regularity Valid); near a zero of N no certificate
// holds. The result is check_pair's, for the first sibling pair that is not Valid, with every
// parameter point and triangle in p's own domain (first and second: the two parts of p), or
// Inconclusive with unseparated = (piece, piece) for a piece not certified injective at the
// depth limit. max_depth counts levels from the whole patch, for the siblings' pair checks too.
PairCheck check_self(const BezierTriangle& p, const PairCheckOptions& options);

}  // namespace bzg
