// SPDX-License-Identifier: AGPL-3.0-or-later
// Embeddedness of a curved boundary surface, pair by pair (hypothesis (A3) of
// proofs_notes/injectivity_certificate.md; the method is proofs_notes/boundary_embedding.md):
// two boundary facets (Bezier triangles of degree n) may meet only in what the mesh makes them
// share, a corner or a whole edge. Decided by subdivision (both pieces at once, midpoint
// 4-splits, exact) and three exact tests on control points, each sufficient:
//   no contact:      a plane strictly separates the two control nets (convex hull property);
//   a shared point v: a plane through v with every other control point of one piece strictly
//                    on one side and of the other strictly on the other side;
//   a shared edge E:  A(s,t) = E(t) + s DA(s,t), B(s',t') = E(t') + s' DB(s',t') and
//                    E(t) - E(t') = (t - t') G; two functionals m+ and m- with m.DA > 0,
//                    m.DB < 0 and m+.G > 0 > m-.G on all coefficients exclude every solution
//                    of A = B except s = s' = 0, t = t'.
// Directions are proposed in doubles and verified exactly (mpq), so a verdict is exact.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "certify/checks/element.h"
#include "certify/checks/fixed_vector.h"

namespace bzg::certify {

struct TrianglePatch {
  int degree = 1;
  std::vector<RawPoint> net;  // simplex2_count(degree) points, simplex2_index(i, j) order
};

// The structure the mesh makes two facets share: corner pairs and at most one edge, A's
// corners a1 -> a2 carrying the same control points as B's b1 -> b2.
struct FacetContact {
  FixedVector<std::array<int, 2>, 9> vertices;  // (corner of A, corner of B) at the same point
  std::optional<std::array<int, 4>> edge;    // a1, a2, b1, b2
};

enum class EmbeddingVerdict {
  Separate,  // proven: the facets meet only in their shared corners or shared edge
  Crossing,  // proven: they have a common point outside (two flat facets, exact clipping)
  Undecided  // the subdivision budget ran out
};

struct EmbeddingOptions {
  int max_depth = 8;             // 4-splits of each facet
  std::size_t max_pairs = 4000;  // piece pairs examined per facet pair
};

struct PairEmbedding {
  EmbeddingVerdict verdict = EmbeddingVerdict::Undecided;
  std::size_t pairs = 0;  // piece pairs examined
  int depth = 0;          // deepest subdivision level reached
};

PairEmbedding check_facet_pair(const TrianglePatch& a, const TrianglePatch& b,
                               const EmbeddingOptions& options = {});

// The pair's contact from its exact control points: equal corners, and an edge whose control
// points are equal.
FacetContact facet_contact(const TrianglePatch& a, const TrianglePatch& b);

// The control points are the affine lattice of the corners (a flat triangle).
bool is_flat(const TrianglePatch& t);

}  // namespace bzg::certify
