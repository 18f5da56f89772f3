// SPDX-License-Identifier: AGPL-3.0-or-later
// A bounding-volume hierarchy of axis-aligned boxes, for the broad phase of the pairwise
// checks (overlaps, boundary embeddedness): only pairs whose boxes meet (closed boxes, so
// touching counts) are returned, never all pairs. The tree works in doubles: exact boxes are
// rounded outward (a double box contains its exact box), so no pair whose exact boxes meet is
// missed, and for exact boxes the candidates are then kept only if the exact boxes meet.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "certify/io/patch_file.h"

namespace bzg::certify {

struct Box {
  RawPoint lo, hi;
};

struct DoubleBox {
  std::array<double, 3> lo, hi;
};

bool boxes_meet(const Box& a, const Box& b);
bool boxes_meet(const DoubleBox& a, const DoubleBox& b);
// The smallest double box around an exact one, rounded outward.
DoubleBox enclosing(const Box& b);

// Built by recursive median splits along the longest axis (leaves of at most 8 boxes).
class AabbTree {
 public:
  // Boxes that contain what they bound (boundary_embedding's enclosures): every pair whose
  // double boxes meet, a superset of the pairs whose exact contents' boxes meet.
  explicit AabbTree(std::vector<DoubleBox> boxes);
  // Exact boxes: exactly the pairs whose exact boxes meet.
  explicit AabbTree(const std::vector<Box>& boxes);
  // Every pair (i, j), i < j, of input boxes that meet.
  std::vector<std::pair<std::size_t, std::size_t>> meeting_pairs() const;

  // meeting_pairs' traversal cut into independent parts, for several threads: the pairs of
  // parts(k)[0], then of parts(k)[1], ... (part_pairs) are meeting_pairs(), in its order. At
  // least k parts where the tree has that many, fewer for a small tree.
  struct Part {
    int a = 0, b = 0;  // a == b: the pairs inside node a; otherwise pairs between a and b
  };
  std::vector<Part> parts(std::size_t k) const;
  std::vector<std::pair<std::size_t, std::size_t>> part_pairs(const Part& part) const;

  // meeting_pairs()' pairs handed to visit(i, j), i < j, one at a time and in its order,
  // without collecting them: visit returns false to stop the traversal (a caller that has seen
  // enough, e.g. a mesh whose elements are all copies of one, with quadratically many pairs).
  // Returns false when visit stopped it.
  template <class Visit>
  bool for_each_meeting_pair(Visit visit) const;
  // The same for part_pairs(part).
  template <class Visit>
  bool for_each_part_pair(const Part& part, Visit visit) const;

 private:
  struct Node {
    DoubleBox box;
    std::size_t begin = 0, end = 0;  // range in order_ (leaves)
    int left = -1, right = -1;
  };
  void build_all();
  int build(std::size_t begin, std::size_t end);
  // The traversal: visit(i, j) for the pairs between nodes a and b (visit_pairs) or inside a
  // (visit_self) whose double boxes meet, until visit returns false.
  template <class Visit>
  bool visit_pairs(int a, int b, Visit& visit) const;
  template <class Visit>
  bool visit_self(int a, Visit& visit) const;
  bool leaf(int a) const { return nodes_[static_cast<std::size_t>(a)].left < 0; }
  // The node of a pair that visit_pairs splits (the larger one that is not a leaf).
  bool splits_first(int a, int b) const;

  std::vector<DoubleBox> boxes_;
  std::vector<Box> exact_;  // empty for double boxes
  std::vector<std::size_t> order_;
  std::vector<std::array<double, 3>> centres_;  // while the tree is built
  std::vector<Node> nodes_;
};

template <class Visit>
bool AabbTree::visit_pairs(int a, int b, Visit& visit) const {
  const Node& na = nodes_[static_cast<std::size_t>(a)];
  const Node& nb = nodes_[static_cast<std::size_t>(b)];
  if (!boxes_meet(na.box, nb.box)) return true;
  if (na.left < 0 && nb.left < 0) {
    for (std::size_t i = na.begin; i < na.end; ++i)
      for (std::size_t j = nb.begin; j < nb.end; ++j)
        if (boxes_meet(boxes_[order_[i]], boxes_[order_[j]]) &&
            !visit(std::min(order_[i], order_[j]), std::max(order_[i], order_[j])))
          return false;
    return true;
  }
  if (splits_first(a, b)) return visit_pairs(na.left, b, visit) && visit_pairs(na.right, b, visit);
  return visit_pairs(a, nb.left, visit) && visit_pairs(a, nb.right, visit);
}

template <class Visit>
bool AabbTree::visit_self(int a, Visit& visit) const {
  const Node& n = nodes_[static_cast<std::size_t>(a)];
  if (n.left < 0) {
    for (std::size_t i = n.begin; i < n.end; ++i)
      for (std::size_t j = i + 1; j < n.end; ++j)
        if (boxes_meet(boxes_[order_[i]], boxes_[order_[j]]) &&
            !visit(std::min(order_[i], order_[j]), std::max(order_[i], order_[j])))
          return false;
    return true;
  }
  return visit_self(n.left, visit) && visit_self(n.right, visit) &&
         visit_pairs(n.left, n.right, visit);
}

// For exact boxes, the double boxes' pairs are kept only where the exact boxes meet.
template <class Visit>
bool AabbTree::for_each_meeting_pair(Visit visit) const {
  if (nodes_.empty()) return true;
  return for_each_part_pair(Part{0, 0}, visit);
}

template <class Visit>
bool AabbTree::for_each_part_pair(const Part& part, Visit visit) const {
  auto exactly = [&](std::size_t i, std::size_t j) {
    return (!exact_.empty() && !boxes_meet(exact_[i], exact_[j])) || visit(i, j);
  };
  return part.a == part.b ? visit_self(part.a, exactly) : visit_pairs(part.a, part.b, exactly);
}

}  // namespace bzg::certify
