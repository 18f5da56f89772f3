// SPDX-License-Identifier: AGPL-3.0-or-later
// A bounding-volume hierarchy of exact axis-aligned boxes, for the broad phase of the
// pairwise checks (overlaps, boundary embeddedness): only pairs whose boxes meet (closed
// boxes, so touching counts) are returned, never all pairs.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "certify/io/patch_file.h"

namespace bzg::certify {

struct Box {
  RawPoint lo, hi;
};

bool boxes_meet(const Box& a, const Box& b);

// Built by recursive median splits along the longest axis (leaves of at most 8 boxes).
class AabbTree {
 public:
  explicit AabbTree(std::vector<Box> boxes);
  // Every pair (i, j), i < j, of input boxes that meet.
  std::vector<std::pair<std::size_t, std::size_t>> meeting_pairs() const;

 private:
  struct Node {
    Box box;
    std::size_t begin = 0, end = 0;  // range in order_ (leaves)
    int left = -1, right = -1;
  };
  int build(std::size_t begin, std::size_t end);
  void pairs(int a, int b, std::vector<std::pair<std::size_t, std::size_t>>& out) const;
  void self_pairs(int a, std::vector<std::pair<std::size_t, std::size_t>>& out) const;

  std::vector<Box> boxes_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace bzg::certify
