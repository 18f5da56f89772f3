// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact certificates that two Bezier triangles (pieces of input patches) are disjoint, or meet
// only in a shared edge or a shared corner (Sec. 3.2, "No Intersection"). Each is sufficient,
// none necessary: a pair that fails is subdivided and tried again. The normals they need are
// searched with the quick find_half_space_normal (half_space.h), since a miss only costs a
// subdivision; every normal found is exact.
#pragma once

#include <optional>
#include <vector>

#include "reference/core/bezier_triangle.h"

namespace bzg {

// The control-point hulls lie strictly on two sides of a plane: an axis-aligned one, or one
// normal to the line between the centroids (also with its part along the mean base normal
// removed), to a base normal, to their cross product, or to an edge within a corner plane.
bool hulls_separated(const BezierTriangle& a, const BezierTriangle& b);

// a's local edge ea runs through the same control points as one of b's edges (either way).
// Certificate that a and b meet only on that edge, at equal edge points: with the edge as
// edge 0 of both, a(u,v) - a(u,0) = v A, b(s,t) - b(s,0) = t B and E(u) - E(s) = (u - s) D,
// where A, B, D lie in the hulls of a's red vectors, b's red vectors and the edge's difference
// vectors (times n; blossom telescoping). If some m has m.(A_i x D_k) > 0 > m.(B_j x D_k)
// for all hull vertices and some m' has m'.D_k > 0, then a(u,v) = b(s,t) forces v = t = 0
// and u = s. False when no edge of b matches.
bool shared_edge_certificate(const BezierTriangle& a, int ea, const BezierTriangle& b);

// How hard to search for a certificate's normal: Quick (the perceptron of half_space.h: a
// miss only costs a subdivision) or Exhaustive (the exact open-half-space test: a miss means
// no normal exists for these control points, at O(m^3) cost, so it is kept for pieces at the
// depth limit).
enum class NormalSearch { Quick, Exhaustive };

// a's corner ca and b's corner cb are the same point V. Certificate that a and b meet only
// at V: a(x) - V = u A_u + v A_v with A_u, A_v in the hulls of a's blue and red vectors
// (corner ca as the origin), likewise for b; a plane through V with a's vectors strictly on
// one side and b's strictly on the other then separates everything but V.
bool shared_corner_certificate(const BezierTriangle& a, int ca, const BezierTriangle& b, int cb,
                               NormalSearch search = NormalSearch::Quick);

// The net re-indexed (rotations, and reversal if needed) so that its edge 0 runs through
// `edge` in that order; nothing if no re-indexing does.
std::optional<BezierTriangle> with_edge_first(const BezierTriangle& t,
                                              const std::vector<Vec3>& edge);

}  // namespace bzg
