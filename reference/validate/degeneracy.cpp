// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/degeneracy.h"

#include <array>
#include <vector>

#include "reference/guard/guardability.h"
#include "reference/guard/half_space.h"

namespace bzg {

namespace {

bool opposite(const Vec3& a, const Vec3& b) {
  return cross(a, b) == Vec3{} && dot(a, b) < 0;
}

// De Casteljau at 1/2 on a univariate net: the two halves.
std::pair<std::vector<Vec3>, std::vector<Vec3>> halves(std::vector<Vec3> c) {
  std::vector<Vec3> left, right(c.size());
  const std::size_t n = c.size() - 1;
  for (std::size_t level = 0; level <= n; ++level) {
    left.push_back(c.front());
    right[n - level] = c[n - level];
    for (std::size_t i = 0; i + level < n; ++i) c[i] = rational(1, 2) * (c[i] + c[i + 1]);
  }
  return {left, right};
}

}  // namespace

EdgeDegeneracy check_edge_degeneracy(const BezierTriangle& p, int ep, const BezierTriangle& q,
                                     int eq, int max_depth) {
  const auto np = edge_control_points(normal_net(p), ep);
  auto nq = edge_control_points(normal_net(q), eq);
  const bool same_direction = edge_control_points(p, ep) == edge_control_points(q, eq);
  if (!same_direction) std::reverse(nq.begin(), nq.end());
  // Same way round: one patch is reversed relative to a consistent orientation, whose zero
  // angle N_P = -lambda (-N_Q) is tested as opposite to -N_Q.
  if (same_direction)
    for (Vec3& v : nq) v = Vec3{} - v;
  struct Piece {
    std::vector<Vec3> a, b;
    Scalar t0, t1;
    int depth;
  };
  std::vector<Piece> stack{Piece{np, nq, 0, 1, 0}};
  EdgeDegeneracy result;
  result.same_direction = same_direction;
  while (!stack.empty()) {
    Piece piece = std::move(stack.back());
    stack.pop_back();
    if (opposite(piece.a.front(), piece.b.front()))
      return EdgeDegeneracy{Validity::Invalid, piece.t0, same_direction};
    if (opposite(piece.a.back(), piece.b.back()))
      return EdgeDegeneracy{Validity::Invalid, piece.t1, same_direction};
    std::vector<Vec3> both = piece.a;
    both.insert(both.end(), piece.b.begin(), piece.b.end());
    if (find_half_space_normal(both)) continue;
    if (piece.depth >= max_depth) {
      result.verdict = Validity::Inconclusive;
      continue;
    }
    auto [a0, a1] = halves(piece.a);
    auto [b0, b1] = halves(piece.b);
    const Scalar mid = (piece.t0 + piece.t1) / 2;
    stack.push_back(Piece{a1, b1, mid, piece.t1, piece.depth + 1});
    stack.push_back(Piece{a0, b0, piece.t0, mid, piece.depth + 1});
  }
  return result;
}

Vec3 corner_normal(const BezierTriangle& t, int c) {
  // N at corner c is n^2 (p_10 - p_00) x (p_01 - p_00) of the net rotated to start there
  // (rotation keeps the orientation): the corner coefficient of normal_net, without the rest.
  const BezierTriangle r = rotated(t, c);
  return cross(r.at(1, 0) - r.at(0, 0), r.at(0, 1) - r.at(0, 0));
}

std::array<std::pair<int, Vec3>, 2> corner_tangents(const BezierTriangle& t, int c) {
  const auto out = edge_control_points(t, c);
  const auto in = edge_control_points(t, (c + 2) % 3);
  return {std::pair{c, out[1] - out[0]}, std::pair{(c + 2) % 3, in[in.size() - 2] - in.back()}};
}

std::optional<std::pair<int, int>> common_tangent_at_corner(const BezierTriangle& p, int cp,
                                                            const BezierTriangle& q, int cq) {
  for (const auto& [ep, tp] : corner_tangents(p, cp))
    for (const auto& [eq, tq] : corner_tangents(q, cq))
      if (tp != Vec3{} && cross(tp, tq) == Vec3{} && dot(tp, tq) > 0) return std::pair{ep, eq};
  return std::nullopt;
}

// With x = alpha a + beta b: a x x = beta (a x b) and x x b = alpha (a x b).
bool in_sector(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 n = cross(a, b);
  return dot(cross(a, x), n) >= 0 && dot(cross(x, b), n) >= 0;
}

bool zero_angle_at_corner(const BezierTriangle& p, int cp, const BezierTriangle& q, int cq) {
  if (!(cross(corner_normal(p, cp), corner_normal(q, cq)) == Vec3{})) return false;
  // Two convex plane cones, each less than pi, share a direction iff a bounding ray of one
  // lies in the other: their intersection is a cone bounded by rays of the two.
  const auto tp = corner_tangents(p, cp), tq = corner_tangents(q, cq);
  const Vec3 &a0 = tp[0].second, &a1 = tp[1].second, &b0 = tq[0].second, &b1 = tq[1].second;
  return in_sector(b0, a0, a1) || in_sector(b1, a0, a1) || in_sector(a0, b0, b1) ||
         in_sector(a1, b0, b1);
}

}  // namespace bzg
