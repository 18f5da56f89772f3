// SPDX-License-Identifier: AGPL-3.0-or-later
// A proof that two patch edges cross (Sec. 3.2, "No Intersection") where the patches only
// meet in their boundaries: two Bezier curves lying exactly in one plane (for example the
// seams of a model on its symmetry plane) that cross transversally at a point inside both.
// The plane is checked exactly; in it, G(w1, w2) = c1(w1) - c2(w2) (two coordinates) has a
// zero in a small box, shown by the Krawczyk test in exact rational interval arithmetic, as
// in crossing_witness.h.
#pragma once

#include <optional>
#include <vector>

#include "reference/core/vec3.h"

namespace bzg {

struct EdgeCrossing {
  Vec3 near;      // c1(w1~)
  Scalar w1, w2;  // the box centre: c1 runs over [0, 1], c2 too
  Scalar radius;  // the box half-width; the box lies strictly inside (0, 1)^2
};

// c1, c2: control points of two Bezier curves of any degrees. start: a guess (w1, w2) for the
// double-precision Newton iteration that only places the box.
std::optional<EdgeCrossing> prove_edge_crossing(const std::vector<Vec3>& c1,
                                                const std::vector<Vec3>& c2, double start1,
                                                double start2);

// The control points of the curve c restricted to [lo, hi] (blossoming), exact.
std::vector<Vec3> sub_curve(const std::vector<Vec3>& c, const Scalar& lo, const Scalar& hi);

}  // namespace bzg
