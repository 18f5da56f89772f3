// SPDX-License-Identifier: AGPL-3.0-or-later
// "No Intersection" (Sec. 3.2) for one patch against itself. The paper's patches are
// injective (Set A, Sec. 6.1: "regular and injective"; Lemma 12 needs a non-intersecting
// surface), and regularity alone is only local injectivity: a regular patch can pass through
// itself. A piece is either certified injective or bisected at its longest parameter edge,
// and its two halves are checked as a pair of patches (pair_check.h) sharing that sub-edge;
// two points of the patch are either in one certified piece or, at some level, in the two
// halves of one bisection, whose pair check covers them.
#pragma once

#include "reference/validate/pair_check.h"

namespace bzg {

// Certificate that t is injective. By the blossom, t(x) - t(y) = du G0 + dv G1 with
// (du, dv) = x - y, G0 = n sum_a l_a Gamma0_a and G1 = n sum_a l_a Gamma1_a for one set of
// convex weights l (the telescoping of shared_edge_certificate, with the same blossom
// arguments in both). So t(x) = t(y), x != y, needs G0 x G1 = 0, where
// G0 x G1 = n^2 sum_{a <= b} l_a l_b S_ab, S_aa = Gamma0_a x Gamma1_a,
// S_ab = Gamma0_a x Gamma1_b + Gamma0_b x Gamma1_a. Some m with m.S_ab > 0 for all a <= b
// makes m.(G0 x G1) >= sum_a l_a^2 m.S_aa > 0: injective.
bool injectivity_certificate(const BezierTriangle& t);

// Precondition: p is regular (check_patch_regularity Valid); near a zero of N no certificate
// holds. The result is check_pair's for the first pair of halves that is not Valid (an
// Invalid one ends the search), with every parameter point and triangle in p's own domain
// (first and second: the two halves), or Inconclusive with unseparated = (piece, piece) for a
// piece not certified injective after 2 max_depth bisections (two bisections halve the
// diameter, like one 1:4 level). The halves' pair checks get the depth that is left.
PairCheck check_self(const BezierTriangle& p, const PairCheckOptions& options);

}  // namespace bzg
