// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/aabb_tree.h"

#include <algorithm>
#include <cmath>

namespace bzg::certify {

namespace {
constexpr std::size_t kLeafSize = 8;

DoubleBox merge(const DoubleBox& a, const DoubleBox& b) {
  DoubleBox out = a;
  for (std::size_t c = 0; c < 3; ++c) {
    out.lo[c] = std::min(a.lo[c], b.lo[c]);
    out.hi[c] = std::max(a.hi[c], b.hi[c]);
  }
  return out;
}
// A sort key only (any order gives a correct tree): unbounded boxes sort as 0, never NaN.
double centre(const DoubleBox& b, std::size_t axis) {
  const double c = b.lo[axis] / 2 + b.hi[axis] / 2;
  return std::isnan(c) ? 0 : c;
}

}  // namespace

bool boxes_meet(const Box& a, const Box& b) {
  for (std::size_t c = 0; c < 3; ++c)
    if (a.hi[c] < b.lo[c] || b.hi[c] < a.lo[c]) return false;
  return true;
}

bool boxes_meet(const DoubleBox& a, const DoubleBox& b) {
  for (std::size_t c = 0; c < 3; ++c)
    if (a.hi[c] < b.lo[c] || b.hi[c] < a.lo[c]) return false;
  return true;
}

// get_d truncates towards zero, so one step outward from it bounds the rational.
DoubleBox enclosing(const Box& b) {
  DoubleBox out;
  for (std::size_t c = 0; c < 3; ++c) {
    out.lo[c] = std::nextafter(b.lo[c].get_d(), -INFINITY);
    out.hi[c] = std::nextafter(b.hi[c].get_d(), INFINITY);
  }
  return out;
}

AabbTree::AabbTree(const std::vector<Box>& boxes) : exact_(boxes) {
  for (const Box& b : boxes) boxes_.push_back(enclosing(b));
  build_all();
}

AabbTree::AabbTree(std::vector<DoubleBox> boxes) : boxes_(std::move(boxes)) {
  build_all();
}

// The boxes' centres once, side by side (the splits compare them many times), then the tree.
void AabbTree::build_all() {
  order_.resize(boxes_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  centres_.resize(boxes_.size());
  for (std::size_t i = 0; i < boxes_.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c) centres_[i][c] = centre(boxes_[i], c);
  nodes_.reserve(2 * (boxes_.size() / kLeafSize + 1));
  if (!boxes_.empty()) build(0, boxes_.size());
  centres_.clear();
  centres_.shrink_to_fit();
}

int AabbTree::build(std::size_t begin, std::size_t end) {
  Node node;
  node.box = boxes_[order_[begin]];
  for (std::size_t i = begin; i < end; ++i) node.box = merge(node.box, boxes_[order_[i]]);
  node.begin = begin;
  node.end = end;
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) return id;
  std::size_t axis = 0;
  double widest = -1;
  for (std::size_t c = 0; c < 3; ++c) {
    const double w = node.box.hi[c] - node.box.lo[c];
    if (w > widest) widest = w, axis = c;
  }
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(
      order_.begin() + static_cast<long>(begin), order_.begin() + static_cast<long>(mid),
      order_.begin() + static_cast<long>(end),
      [&](std::size_t a, std::size_t b) { return centres_[a][axis] < centres_[b][axis]; });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

bool AabbTree::splits_first(int a, int b) const {
  const Node& na = nodes_[static_cast<std::size_t>(a)];
  const Node& nb = nodes_[static_cast<std::size_t>(b)];
  return nb.left < 0 || (na.left >= 0 && na.end - na.begin >= nb.end - nb.begin);
}

std::vector<std::pair<std::size_t, std::size_t>> AabbTree::meeting_pairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for_each_meeting_pair([&out](std::size_t i, std::size_t j) {
    out.emplace_back(i, j);
    return true;
  });
  return out;
}

// Rounds of expansion, each part replaced by what visit_self / visit_pairs would recurse into, in
// their order: a node's own pairs become its children's own pairs and the pairs between
// them; a pair of nodes whose boxes do not meet is dropped, one that meets becomes the two
// pairs of the split node's children. Leaves (and pairs of leaves) stay as they are.
std::vector<AabbTree::Part> AabbTree::parts(std::size_t k) const {
  std::vector<Part> out;
  if (nodes_.empty()) return out;
  out.push_back(Part{0, 0});
  for (bool grew = true; grew && out.size() < k;) {
    grew = false;
    std::vector<Part> next;
    for (const Part& p : out) {
      const Node& na = nodes_[static_cast<std::size_t>(p.a)];
      if (p.a == p.b) {
        if (leaf(p.a)) {
          next.push_back(p);
          continue;
        }
        next.insert(next.end(),
                    {Part{na.left, na.left}, Part{na.right, na.right}, Part{na.left, na.right}});
        grew = true;
        continue;
      }
      const Node& nb = nodes_[static_cast<std::size_t>(p.b)];
      if (!boxes_meet(na.box, nb.box)) {
        grew = true;
        continue;
      }
      if (leaf(p.a) && leaf(p.b)) {
        next.push_back(p);
        continue;
      }
      if (splits_first(p.a, p.b))
        next.insert(next.end(), {Part{na.left, p.b}, Part{na.right, p.b}});
      else
        next.insert(next.end(), {Part{p.a, nb.left}, Part{p.a, nb.right}});
      grew = true;
    }
    out.swap(next);
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> AabbTree::part_pairs(const Part& part) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for_each_part_pair(part, [&out](std::size_t i, std::size_t j) {
    out.emplace_back(i, j);
    return true;
  });
  return out;
}

}  // namespace bzg::certify
