// SPDX-License-Identifier: AGPL-3.0-or-later
// An exact common point of two patches (Sec. 3.2, "No Intersection"), for contacts that no
// crossing proof can show: two patches that touch tangentially at one point, an edge resting on
// another patch, a corner on another patch. The contact equations are solved in doubles
// (Gauss-Newton; for a tangential touch the tangency conditions are added, which makes the
// otherwise singular system regular), the parameters are rounded to the simplest nearby
// rationals (continued fractions), and the result is accepted only if a(x) == b(y) holds
// exactly. So a witness is exact; a contact at irrational parameters is not found (the caller
// stays Inconclusive).
#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"

namespace bzg {

struct CommonPoint {
  ParamPoint a_point, b_point;  // in the unit domains of a and b
  Vec3 point;                   // a(a_point) == b(b_point), exactly
};

// Pairs of pieces (a parameter triangle of a's domain, one of b's) that could not be separated.
using PiecePairs = std::vector<std::pair<ParamTriangle, ParamTriangle>>;

// Searches from each pair of pieces in turn: interior against interior (tangential touch),
// and, where a piece reaches an edge or a corner of its patch, that edge or corner against
// the other patch. Returns the first verified common point that is_witness accepts (the
// caller rejects points on a boundary the two patches share).
std::optional<CommonPoint> find_common_point(
    const BezierTriangle& a, const BezierTriangle& b, const PiecePairs& pieces,
    const std::function<bool(const CommonPoint&)>& is_witness);

// The simplest rational within tolerance of x (continued-fraction convergents), if its
// denominator is at most max_denominator.
std::optional<Scalar> simplest_rational_near(double x, double tolerance, long max_denominator);

}  // namespace bzg
