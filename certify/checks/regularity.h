// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact regularity of one Bezier tetrahedron (paper, Appendix A; Sec. 3.1.1): is det J > 0 on
// the whole closed element?
//
// Bounds: with det J = sum d_gamma B_gamma, min det J >= min d_gamma (the Bernstein basis is
// non-negative and sums to 1) and min det J <= min over corners d_(N e_p) (corner
// interpolation). So: all d > 0 proves Regular on the (sub)domain; a corner d <= 0 is a point
// where det J <= 0, a witness of Irregular; otherwise bisect and recurse. A floating-point
// filter (bounded_double.h) decides first where its error bound allows.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "certify/checks/element.h"

namespace bzg::certify {

enum class Verdict { Regular, Irregular, Inconclusive };

const char* to_string(Verdict v);

struct Witness {
  std::array<mpq_class, 3> point;  // (u, v, w) in the reference tetrahedron
  mpq_class det_j;                 // det J there, exactly; <= 0
};

struct RegularityOptions {
  int max_depth = 96;                   // bisection levels below the element
  std::size_t max_subdomains = 200000;  // sub-tetrahedra examined, per element
  bool use_filter = true;
};

// For an Irregular element, how det J fails (issue 14), from exact values: Inverted when
// det J < 0 on the whole element (every Bernstein coefficient negative: typically a node-order
// or orientation convention, not a bad shape); Tangled when det J takes both signs (a corner
// with det J > 0, and the witness or a corner with det J < 0); otherwise Degenerate when no
// value found is negative (det J = 0 at the witness, >= 0 at the corners and at a lattice of
// 165 points, where a negative value would have become the witness; e.g. zero at a vertex,
// positive elsewhere) and Negative when one is (det J < 0 at a point, no value found positive;
// e.g. <= 0 everywhere with a zero).
enum class Irregularity { None, Inverted, Tangled, Degenerate, Negative };

const char* to_string(Irregularity k);

struct RegularityResult {
  Verdict verdict = Verdict::Inconclusive;
  std::optional<Witness> witness;          // for Irregular
  bool by_filter = false;                  // decided by the floating-point filter alone
  std::size_t subdomains = 0;              // sub-tetrahedra examined by the exact path
  int depth = 0;                           // deepest bisection level reached
  std::string reason;                      // for Inconclusive: which limit stopped it
  Irregularity kind = Irregularity::None;  // for Irregular
  // For Inconclusive: the smallest lower bound on det J left (min Bernstein coefficient of
  // the worst piece) and the smallest value of det J found (at piece corners), approximately.
  double min_lower_bound = 0, min_upper_bound = 0;
};

// Precondition: 1 <= degree <= kMaxCertifyDegree and points.size() == simplex3_count(degree);
// throws std::invalid_argument otherwise.
RegularityResult certify_regularity(const ElementNet& element,
                                    const RegularityOptions& options = {});

// What the filter's bounded coefficients prove: all positive (Regular), a corner certainly
// negative (Irregular; the exact path then computes the witness), or nothing.
enum class FilterOutcome { Regular, NegativeCorner, Undecided };
template <class Num>
struct TetPoly;
struct BoundedDouble;
FilterOutcome classify_filtered(const TetPoly<BoundedDouble>& scaled_jacobian);

// The floating-point filter alone: Regular, Irregular (with witness) or nothing.
std::optional<RegularityResult> filter_regularity(const ElementNet& element);
// The exact path alone (no filter).
RegularityResult exact_regularity(const ElementNet& element, const RegularityOptions& options);

}  // namespace bzg::certify
