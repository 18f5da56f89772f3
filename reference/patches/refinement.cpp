// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/patches/refinement.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace bzg {

namespace {

// Exact lexicographic order of parameter points (u, then v).
int compare(const ParamPoint& a, const ParamPoint& b) {
  if (a.u != b.u) return a.u < b.u ? -1 : 1;
  if (a.v != b.v) return a.v < b.v ? -1 : 1;
  return 0;
}

// The position w in [0, 1] of p along local edge e of the unit triangle, the inverse of
// unit_edge_point (param_domain.h). Precondition: on_unit_edge(p, e).
Scalar unit_edge_position(const ParamPoint& p, int e) {
  if (e == 0) return p.u;
  if (e == 1) return p.v;
  return 1 - p.v;
}

bool in_unit_triangle(const ParamPoint& p) {
  return p.u >= 0 && p.v >= 0 && p.u + p.v <= 1;
}

ParamPoint reflect(const ParamPoint& centre, const ParamPoint& p) {
  return {2 * centre.u - p.u, 2 * centre.v - p.v};
}

}  // namespace

bool operator<(const TriangleKey& a, const TriangleKey& b) {
  if (a.parent != b.parent) return a.parent < b.parent;
  for (std::size_t c = 0; c < 3; ++c)
    if (int d = compare(a.domain[c], b.domain[c])) return d < 0;
  return false;
}

bool operator==(const TriangleKey& a, const TriangleKey& b) {
  return a.parent == b.parent && a.domain == b.domain;
}

TriangleKey key_of(const SubPatch& s) {
  return TriangleKey{s.parent, s.domain};
}

bool RefinablePatchMesh::EdgeKeyLess::operator()(const EdgeKey& x, const EdgeKey& y) const {
  if (x.kind != y.kind) return x.kind < y.kind;
  if (x.id != y.id) return x.id < y.id;
  if (int d = compare(x.a, y.a)) return d < 0;
  return compare(x.b, y.b) < 0;
}

RefinablePatchMesh::RefinablePatchMesh(std::vector<BezierTriangle> patches)
    : inputs_(std::move(patches)), input_mesh_(build_patch_mesh(inputs_, LensPolicy::AllowLenses)) {
  for (std::size_t p = 0; p < inputs_.size(); ++p) {
    nodes_.push_back(Node{whole_patch(p, inputs_[p]), 0, false, -1, {}});
    for (int e = 0; e < 3; ++e) leaf_edges_[node_edge(p, e)].push_back(p);
  }
  rebuild();
}

// Boundary of the patch's domain: the input mesh edge and the parameter along it in its
// canonical direction (a reversed use runs it backwards). Otherwise: the patch and the corners.
RefinablePatchMesh::EdgeKey RefinablePatchMesh::edge_key(std::size_t patch, const ParamPoint& a,
                                                         const ParamPoint& b) const {
  for (int e = 0; e < 3; ++e) {
    if (!on_unit_edge(a, e) || !on_unit_edge(b, e)) continue;
    const std::size_t id = input_mesh_.patch_edges[patch][static_cast<std::size_t>(e)];
    bool reversed = false;
    for (const EdgeUse& use : input_mesh_.edges[id].uses)
      if (use.patch == patch && use.local_edge == e) reversed = use.reversed;
    Scalar t0 = unit_edge_position(a, e), t1 = unit_edge_position(b, e);
    if (reversed) {
      t0 = 1 - t0;
      t1 = 1 - t1;
    }
    if (t1 < t0) std::swap(t0, t1);
    return EdgeKey{1, id, ParamPoint{t0, 0}, ParamPoint{t1, 0}};
  }
  if (compare(b, a) < 0) return EdgeKey{0, patch, b, a};
  return EdgeKey{0, patch, a, b};
}

RefinablePatchMesh::EdgeKey RefinablePatchMesh::node_edge(std::size_t node, int e) const {
  const SubPatch& s = nodes_[node].sub;
  return edge_key(s.parent, s.domain[static_cast<std::size_t>(e)],
                  s.domain[static_cast<std::size_t>((e + 1) % 3)]);
}

// Edge e of a red leaf has a hanging midpoint iff a split red triangle has exactly that edge:
// a leaf's edge is strictly shorter than any edge of its ancestors, so that triangle is a
// neighbour across e.
int RefinablePatchMesh::hanging_edges(std::size_t node, int* which) const {
  int count = 0;
  for (int e = 0; e < 3; ++e) {
    if (!is_split(node_edge(node, e))) continue;
    ++count;
    if (which) *which = e;
  }
  return count;
}

// The closure rules (Bank-Weiser): at most one hanging edge, and at most one hanging vertex
// on it (the neighbour's halves of that edge are not split again).
bool RefinablePatchMesh::breaks_closure(std::size_t node) const {
  const SubPatch& s = nodes_[node].sub;
  int count = 0;
  for (int e = 0; e < 3; ++e) {
    const ParamPoint& a = s.domain[static_cast<std::size_t>(e)];
    const ParamPoint& b = s.domain[static_cast<std::size_t>((e + 1) % 3)];
    if (!is_split(edge_key(s.parent, a, b))) continue;
    if (++count >= 2) return true;
    const ParamPoint m = midpoint(a, b);
    if (is_split(edge_key(s.parent, a, m)) || is_split(edge_key(s.parent, m, b))) return true;
  }
  return false;
}

// Split a red leaf 1:4 and queue every leaf whose closure this may break: the neighbours
// across its edges (one more hanging edge), the leaves whose edge has one of its edges as a
// half (a second hanging vertex on that edge), and the children. (Queueing the children looks
// redundant: every later split queues the leaves it affects, and no test tells it apart; it
// costs three map look-ups per child and keeps the closure's correctness local.)
void RefinablePatchMesh::split(std::size_t node, std::vector<std::size_t>& work) {
  nodes_[node].split = true;
  nodes_[node].green_edge = -1;
  nodes_[node].green.clear();
  const std::size_t patch = nodes_[node].sub.parent;
  const ParamTriangle domain = nodes_[node].sub.domain;
  for (int e = 0; e < 3; ++e) {
    const EdgeKey k = node_edge(node, e);
    auto it = leaf_edges_.find(k);
    std::vector<std::size_t>& users = it->second;
    users.erase(std::find(users.begin(), users.end(), node));
    work.insert(work.end(), users.begin(), users.end());
    if (users.empty()) leaf_edges_.erase(it);
    split_edges_.insert(k);
    const ParamPoint& a = domain[static_cast<std::size_t>(e)];
    const ParamPoint& b = domain[static_cast<std::size_t>((e + 1) % 3)];
    for (const auto& [p, q] : {std::pair{a, reflect(b, a)}, std::pair{reflect(a, b), b}}) {
      if (!in_unit_triangle(p) || !in_unit_triangle(q)) continue;
      auto longer = leaf_edges_.find(edge_key(patch, p, q));
      if (longer != leaf_edges_.end())
        work.insert(work.end(), longer->second.begin(), longer->second.end());
    }
  }
  const int level = nodes_[node].level + 1;
  for (SubPatch& child : split_1to4(nodes_[node].sub)) {
    const std::size_t id = nodes_.size();
    nodes_.push_back(Node{std::move(child), level, false, -1, {}});
    for (int e = 0; e < 3; ++e) leaf_edges_[node_edge(id, e)].push_back(id);
    work.push_back(id);
  }
}

void RefinablePatchMesh::close(std::vector<std::size_t> work) {
  while (!work.empty()) {
    const std::size_t node = work.back();
    work.pop_back();
    if (nodes_[node].split || !breaks_closure(node)) continue;
    split(node, work);
    ++counts_.closure_red;
  }
}

void RefinablePatchMesh::subdivide(const std::vector<std::size_t>& ts) {
  std::set<std::size_t> red, green;
  for (std::size_t t : ts) {
    if (t >= triangles_.size())
      throw std::out_of_range("subdivide: triangle " + std::to_string(t) + " of " +
                              std::to_string(triangles_.size()));
    (colour_[t] == TriangleColour::Red ? red : green).insert(node_of_[t]);
  }
  std::vector<std::size_t> work;
  for (std::size_t node : red) {
    split(node, work);
    ++counts_.asked_red;
  }
  for (std::size_t node : green) {
    split(node, work);
    ++counts_.green_parent;
  }
  close(std::move(work));
  rebuild();
}

int RefinablePatchMesh::level(std::size_t t) const {
  return nodes_[node_of_.at(t)].level;
}

// Leaves in creation order; a leaf with one hanging edge is shown as its two green halves,
// computed once and kept while the leaf stays green.
void RefinablePatchMesh::rebuild() {
  triangles_.clear();
  colour_.clear();
  node_of_.clear();
  for (std::size_t node = 0; node < nodes_.size(); ++node) {
    Node& n = nodes_[node];
    if (n.split) continue;
    int e = -1;
    const int hanging = hanging_edges(node, &e);
    if (hanging > 1)
      throw std::logic_error("refinement: closure left a leaf with 2+ hanging edges");
    if (hanging == 1 && n.green_edge != e) {
      const std::array<SubPatch, 2> halves = split_1to2(n.sub, e);
      n.green.assign(halves.begin(), halves.end());
      n.green_edge = e;
      ++counts_.green_pairs;
    }
    if (hanging == 0) {
      triangles_.push_back(n.sub);
      colour_.push_back(TriangleColour::Red);
      node_of_.push_back(node);
      continue;
    }
    for (const SubPatch& half : n.green) {
      triangles_.push_back(half);
      colour_.push_back(TriangleColour::Green);
      node_of_.push_back(node);
    }
  }
  std::vector<BezierTriangle> nets;
  nets.reserve(triangles_.size());
  for (const SubPatch& s : triangles_) nets.push_back(s.net);
  mesh_ = build_patch_mesh(nets, LensPolicy::AllowLenses);
}

}  // namespace bzg
