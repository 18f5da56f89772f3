// SPDX-License-Identifier: AGPL-3.0-or-later
// Lemma 6's shape condition, checked exactly: a Bezier triangle that is planar (every control
// point on the plane of its corners) with straight edges (every control point of each edge on
// the line through the edge's ends). The exposed facets of edge elements must be such, so that
// the curved layer's free boundary is a polyhedral surface (Sec. 4.3, Fig. 10).
#pragma once

#include "reference/core/bezier_triangle.h"

namespace bzg {

bool is_planar(const BezierTriangle& t);
bool has_straight_edges(const BezierTriangle& t);
inline bool is_planar_with_straight_edges(const BezierTriangle& t) {
  return is_planar(t) && has_straight_edges(t);
}

}  // namespace bzg
