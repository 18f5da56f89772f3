// SPDX-License-Identifier: AGPL-3.0-or-later
// A bounding-volume hierarchy of axis-aligned boxes, for the broad phase of the pairwise
// checks (overlaps, boundary embeddedness): only pairs whose boxes meet (closed boxes, so
// touching counts) are returned, never all pairs. The tree works in doubles: exact boxes are
// rounded outward (a double box contains its exact box), so no pair whose exact boxes meet is
// missed, and for exact boxes the candidates are then kept only if the exact boxes meet.
#pragma once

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

 private:
  struct Node {
    DoubleBox box;
    std::size_t begin = 0, end = 0;  // range in order_ (leaves)
    int left = -1, right = -1;
  };
  void build_all();
  int build(std::size_t begin, std::size_t end);
  void pairs(int a, int b, std::vector<std::pair<std::size_t, std::size_t>>& out) const;
  void self_pairs(int a, std::vector<std::pair<std::size_t, std::size_t>>& out) const;
  bool leaf(int a) const { return nodes_[static_cast<std::size_t>(a)].left < 0; }
  // The node of a pair that pairs() splits (the larger one that is not a leaf).
  bool splits_first(int a, int b) const;
  void keep_exactly_meeting(std::vector<std::pair<std::size_t, std::size_t>>& pairs) const;

  std::vector<DoubleBox> boxes_;
  std::vector<Box> exact_;  // empty for double boxes
  std::vector<std::size_t> order_;
  std::vector<std::array<double, 3>> centres_;  // while the tree is built
  std::vector<Node> nodes_;
};

}  // namespace bzg::certify
