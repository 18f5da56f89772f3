// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/pair_check.h"

#include <algorithm>
#include <map>

#include "reference/validate/common_point.h"
#include "reference/validate/crossing_witness.h"
#include "reference/validate/edge_crossing.h"
#include "reference/validate/flat_triangles.h"
#include "reference/validate/separation.h"

namespace bzg {

namespace {

bool is_param_corner(const ParamPoint& x, int c) {
  return x == unit_param_triangle()[static_cast<std::size_t>(c)];
}

// Is the parameter point of the root patch on the boundary the pair may share?
bool allowed(const ParamPoint& x, const SharedBoundary& s, bool first) {
  for (const auto& [ep, eq] : s.edges)
    if (on_unit_edge(x, first ? ep : eq)) return true;
  for (const auto& [cp, cq] : s.corners)
    if (is_param_corner(x, first ? cp : cq)) return true;
  return false;
}

bool edge_allowed(const SubPatch& a, int e, const SharedBoundary& s, bool first) {
  const ParamPoint& x = a.domain[static_cast<std::size_t>(e)];
  const ParamPoint& y = a.domain[static_cast<std::size_t>((e + 1) % 3)];
  for (const auto& [ep, eq] : s.edges) {
    const int root_edge = first ? ep : eq;
    if (on_unit_edge(x, root_edge) && on_unit_edge(y, root_edge)) return true;
  }
  return false;
}

// a and b meet only where they may: on an allowed shared sub-edge or at an allowed corner.
bool touching_certified(const SubPatch& a, const SubPatch& b, const SharedBoundary& s,
                        NormalSearch search) {
  for (int ea = 0; ea < 3; ++ea) {
    if (!edge_allowed(a, ea, s, true)) continue;
    const auto edge = edge_control_points(a.net, ea);
    for (int eb = 0; eb < 3; ++eb) {
      auto other = edge_control_points(b.net, eb);
      std::vector<Vec3> backwards(other.rbegin(), other.rend());
      if ((other == edge || backwards == edge) && edge_allowed(b, eb, s, false))
        return shared_edge_certificate(a.net, ea, b.net);
    }
  }
  const auto ca = a.net.corners(), cb = b.net.corners();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ca[static_cast<std::size_t>(i)] == cb[static_cast<std::size_t>(j)] &&
          allowed(a.domain[static_cast<std::size_t>(i)], s, true) &&
          allowed(b.domain[static_cast<std::size_t>(j)], s, false))
        return shared_corner_certificate(a.net, i, b.net, j, search);
  return false;
}

// A start for the position w along local edge e (unit_edge_point) near x: a guess only.
double edge_parameter(int e, const ParamPoint& x) {
  if (e == 0) return x.u.get_d();
  if (e == 1) return x.v.get_d();
  return 1 - x.v.get_d();
}

// Boundary edges that cross (edge_crossing.h), tried for the edge pairs the unresolved leaves
// reach on both sides, a few starts per pair.
std::optional<PairCheck> edges_crossing(
    const BezierTriangle& p, const BezierTriangle& q, const SharedBoundary& s,
    const std::vector<std::pair<ParamTriangle, ParamTriangle>>& leaves) {
  constexpr int kStartsPerPair = 4;
  std::map<std::pair<int, int>, int> tried;
  for (const auto& [da, db] : leaves) {
    const ParamPoint ca = map_to(da, ParamPoint{rational(1, 3), rational(1, 3)});
    const ParamPoint cb = map_to(db, ParamPoint{rational(1, 3), rational(1, 3)});
    for (int ea = 0; ea < 3; ++ea)
      for (int eb = 0; eb < 3; ++eb) {
        const auto reaches = [](const ParamTriangle& t, int e) {
          return on_unit_edge(t[0], e) || on_unit_edge(t[1], e) || on_unit_edge(t[2], e);
        };
        if (!reaches(da, ea) || !reaches(db, eb)) continue;
        if (std::find(s.edges.begin(), s.edges.end(), std::pair{ea, eb}) != s.edges.end()) continue;
        if (tried[{ea, eb}]++ >= kStartsPerPair) continue;
        const auto w = prove_edge_crossing(edge_control_points(p, ea), edge_control_points(q, eb),
                                           edge_parameter(ea, ca), edge_parameter(eb, cb));
        if (!w) continue;
        PairCheck out;
        out.verdict = Validity::Invalid;
        out.intersection = w->near;
        out.bracketed = true;
        out.crossing_params = std::pair{unit_edge_point(ea, w->w1), unit_edge_point(eb, w->w2)};
        out.crossing_edges = std::pair{ea, eb};
        out.unseparated = std::pair{da, db};
        return out;
      }
  }
  return std::nullopt;
}

// How far a piece's centroid is from the root's boundary: its least barycentric coordinate.
Scalar interiority(const ParamTriangle& t) {
  const ParamPoint c{(t[0].u + t[1].u + t[2].u) / 3, (t[0].v + t[1].v + t[2].v) / 3};
  return std::min({c.u, c.v, Scalar(1 - c.u - c.v)});
}

bool shares_a_corner(const BezierTriangle& a, const BezierTriangle& b) {
  for (const Vec3& p : a.corners())
    for (const Vec3& q : b.corners())
      if (p == q) return true;
  return false;
}

// The 1:4 children of each piece, computed once: a piece is split once for all its partners.
class SplitCache {
 public:
  const std::array<SubPatch, 4>& children(const SubPatch& s) {
    auto it = cache_.find(key(s));
    if (it == cache_.end()) it = cache_.emplace(key(s), split_1to4(s)).first;
    return it->second;
  }

 private:
  static std::vector<Scalar> key(const SubPatch& s) {
    std::vector<Scalar> k{Scalar(static_cast<long>(s.parent))};
    for (const ParamPoint& p : s.domain) k.insert(k.end(), {p.u, p.v});
    return k;
  }
  std::map<std::vector<Scalar>, std::array<SubPatch, 4>> cache_;
};

struct Node {
  SubPatch a, b;
  int depth;
};

struct Subdivision {
  PairCheck result;          // Valid, Invalid (two flat pieces meet), or Inconclusive
  std::vector<Node> leaves;  // Inconclusive: the pairs left unresolved at the limit
};

// Lockstep 1:4 subdivision until every pair of pieces is separated, decided exactly (flat), or
// certified to meet only in the shared boundary.
Subdivision subdivide(const BezierTriangle& p, const BezierTriangle& q,
                      const SharedBoundary& shared, const PairCheckOptions& options) {
  constexpr std::size_t kMaxLeaves = 256;
  std::vector<Node> stack{Node{whole_patch(0, p), whole_patch(1, q), 0}};
  Subdivision out;
  PairCheck& result = out.result;
  SplitCache cache;
  while (!stack.empty()) {
    Node node = std::move(stack.back());
    stack.pop_back();
    ++result.pieces;
    if (hulls_separated(node.a.net, node.b.net)) continue;
    if (is_flat(node.a.net) && is_flat(node.b.net) && !shares_a_corner(node.a.net, node.b.net)) {
      // Two plane triangles: decided exactly, either way.
      if (const auto x = common_point(node.a.net.corners(), node.b.net.corners())) {
        result.verdict = Validity::Invalid;
        result.intersection = x;
        result.unseparated = std::pair{node.a.domain, node.b.domain};
        out.leaves.clear();
        return out;
      }
      continue;
    }
    if (!shared.empty() && touching_certified(node.a, node.b, shared, NormalSearch::Quick))
      continue;
    if (node.depth >= options.max_depth || result.pieces >= options.max_pieces) {
      // The last chance before the limit: the exhaustive search for the certificate's normal.
      if (!shared.empty() && touching_certified(node.a, node.b, shared, NormalSearch::Exhaustive))
        continue;
      if (!result.unseparated) result.unseparated = std::pair{node.a.domain, node.b.domain};
      result.verdict = Validity::Inconclusive;
      out.leaves.push_back(std::move(node));
      if (out.leaves.size() >= kMaxLeaves || result.pieces >= options.max_pieces) break;
      continue;
    }
    const auto& as = cache.children(node.a);
    const auto& bs = cache.children(node.b);
    for (const SubPatch& x : as)
      for (const SubPatch& y : bs) stack.push_back(Node{x, y, node.depth + 1});
  }
  return out;
}

// Witnesses for unresolved leaves, exact ones first: a contact at rational parameters (a
// tangential touch, an edge or corner resting on the other patch: no crossing proof shows
// those) unless on the shared boundary; boundary edges in one plane that cross; then the
// Krawczyk proof of a surface crossing. Leaves deepest inside both patches go first: a
// crossing curve runs through many leaves, and the innermost are the likeliest to contain a
// provable crossing point.
void prove_from_leaves(const BezierTriangle& p, const BezierTriangle& q,
                       const SharedBoundary& shared, std::vector<Node> leaves, PairCheck& result) {
  constexpr std::size_t kCrossingAttempts = 32;
  leaves.insert(leaves.begin(), Node{whole_patch(0, p), whole_patch(1, q), 0});  // tried first
  std::stable_sort(leaves.begin(), leaves.end(), [](const Node& x, const Node& y) {
    return std::min(interiority(x.a.domain), interiority(x.b.domain)) >
           std::min(interiority(y.a.domain), interiority(y.b.domain));
  });
  PiecePairs pieces;
  for (const Node& leaf : leaves) pieces.emplace_back(leaf.a.domain, leaf.b.domain);
  const auto contact = find_common_point(p, q, pieces, [&](const CommonPoint& c) {
    return !(allowed(c.a_point, shared, true) && allowed(c.b_point, shared, false));
  });
  if (contact) {
    result.verdict = Validity::Invalid;
    result.intersection = contact->point;
    result.crossing_params = std::pair{contact->a_point, contact->b_point};
    return;
  }
  if (auto crossing = edges_crossing(p, q, shared, pieces)) {
    crossing->pieces = result.pieces;
    result = *crossing;
    return;
  }
  for (std::size_t i = 0; i < leaves.size() && i < kCrossingAttempts; ++i) {
    const Node& leaf = leaves[i];
    if (const auto w = prove_crossing(leaf.a.net, leaf.a.domain, leaf.b.net, leaf.b.domain)) {
      result.verdict = Validity::Invalid;
      result.intersection = w->near;
      result.bracketed = true;
      result.crossing_params =
          std::pair{map_to(leaf.a.domain, w->a_point), map_to(leaf.b.domain, w->b_point)};
      result.unseparated = std::pair{leaf.a.domain, leaf.b.domain};
      return;
    }
  }
}

}  // namespace

PairCheck check_pair(const BezierTriangle& p, const BezierTriangle& q, const SharedBoundary& shared,
                     const PairCheckOptions& options) {
  Subdivision s = subdivide(p, q, shared, options);
  if (s.result.verdict == Validity::Inconclusive)
    prove_from_leaves(p, q, shared, std::move(s.leaves), s.result);
  return s.result;
}

}  // namespace bzg
