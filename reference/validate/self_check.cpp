// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/self_check.h"

#include <algorithm>
#include <vector>

#include "reference/core/subdivision.h"
#include "reference/guard/half_space.h"

namespace bzg {

namespace {

// What two sibling pieces share, from their parameter triangles (exact): sub-edges with the
// same end points (either way round) and equal corners.
SharedBoundary sibling_boundary(const ParamTriangle& a, const ParamTriangle& b) {
  SharedBoundary s;
  for (int ea = 0; ea < 3; ++ea)
    for (int eb = 0; eb < 3; ++eb) {
      const ParamPoint& a0 = a[static_cast<std::size_t>(ea)];
      const ParamPoint& a1 = a[static_cast<std::size_t>((ea + 1) % 3)];
      const ParamPoint& b0 = b[static_cast<std::size_t>(eb)];
      const ParamPoint& b1 = b[static_cast<std::size_t>((eb + 1) % 3)];
      if ((a0 == b0 && a1 == b1) || (a0 == b1 && a1 == b0)) s.edges.emplace_back(ea, eb);
    }
  for (int ca = 0; ca < 3; ++ca)
    for (int cb = 0; cb < 3; ++cb)
      if (a[static_cast<std::size_t>(ca)] == b[static_cast<std::size_t>(cb)])
        s.corners.emplace_back(ca, cb);
  return s;
}

ParamTriangle map_triangle(const ParamTriangle& outer, const ParamTriangle& t) {
  return {map_to(outer, t[0]), map_to(outer, t[1]), map_to(outer, t[2])};
}

// The pair check of siblings a and b, its parameters composed into the patch's domain. The
// local edge numbers of a crossing of boundary edges name the siblings' edges, not the
// patch's: dropped.
PairCheck in_patch_domain(PairCheck c, const SubPatch& a, const SubPatch& b) {
  if (c.unseparated)
    c.unseparated = std::pair{map_triangle(a.domain, c.unseparated->first),
                              map_triangle(b.domain, c.unseparated->second)};
  if (c.crossing_params)
    c.crossing_params = std::pair{map_to(a.domain, c.crossing_params->first),
                                  map_to(b.domain, c.crossing_params->second)};
  c.crossing_edges.reset();
  return c;
}

// The local edge of longest parameter length (exact squared lengths; the first of equals):
// bisecting it keeps every piece similar to a half of the unit triangle (right isosceles),
// so pieces shrink evenly.
int longest_edge(const ParamTriangle& t) {
  int best = 0;
  Scalar best_length = -1;
  for (int e = 0; e < 3; ++e) {
    const ParamPoint& a = t[static_cast<std::size_t>(e)];
    const ParamPoint& b = t[static_cast<std::size_t>((e + 1) % 3)];
    const Scalar length = (a.u - b.u) * (a.u - b.u) + (a.v - b.v) * (a.v - b.v);
    if (length > best_length) {
      best = e;
      best_length = length;
    }
  }
  return best;
}

}  // namespace

bool injectivity_certificate(const BezierTriangle& t) {
  const std::vector<Vec3> blue = blue_vectors(t).points(), red = red_vectors(t).points();
  std::vector<Vec3> products;
  for (std::size_t a = 0; a < blue.size(); ++a)
    for (std::size_t b = a; b < blue.size(); ++b)
      products.push_back(a == b ? cross(blue[a], red[a])
                                : cross(blue[a], red[b]) + cross(blue[b], red[a]));
  return find_half_space_normal(products).has_value();
}

PairCheck check_self(const BezierTriangle& p, const PairCheckOptions& options) {
  struct Piece {
    SubPatch patch;
    int bisections;  // two bisections halve a piece's diameter, like one level of 1:4 splits
  };
  // Bisection rather than the 1:4 split: the two halves share one edge and nothing else, so
  // each split costs one pair check with the shared-edge certificate, not six (three of them
  // at corners only).
  const int max_bisections = 2 * options.max_depth;
  std::vector<Piece> stack{Piece{whole_patch(0, p), 0}};
  PairCheck result;
  while (!stack.empty()) {
    Piece piece = std::move(stack.back());
    stack.pop_back();
    if (injectivity_certificate(piece.patch.net)) continue;
    if (piece.bisections >= max_bisections) {
      if (result.verdict == Validity::Valid) {
        result.verdict = Validity::Inconclusive;
        result.unseparated = std::pair{piece.patch.domain, piece.patch.domain};
      }
      continue;
    }
    const auto halves = split_1to2(piece.patch, longest_edge(piece.patch.domain));
    const SubPatch &a = halves[0], &b = halves[1];
    const PairCheckOptions sibling{std::max(options.max_depth - (piece.bisections + 1) / 2, 1),
                                   options.max_pieces};
    const PairCheck c = check_pair(a.net, b.net, sibling_boundary(a.domain, b.domain), sibling);
    if (c.verdict == Validity::Invalid) return in_patch_domain(c, a, b);
    if (c.verdict == Validity::Inconclusive && result.verdict == Validity::Valid)
      result = in_patch_domain(c, a, b);
    for (const SubPatch& h : halves) stack.push_back(Piece{h, piece.bisections + 1});
  }
  return result;
}

}  // namespace bzg
