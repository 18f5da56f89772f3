// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/box_pairs.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace bzg {

namespace {

bool closed_overlap(const Scalar& a_min, const Scalar& a_max, const Scalar& b_min,
                    const Scalar& b_max) {
  return a_min <= b_max && b_min <= a_max;
}

}  // namespace

BoundingBox tet_box(const StraightTet& t) {
  BoundingBox box{t[0], t[0]};
  for (const Vec3& p : t) {
    box.min.x = std::min(box.min.x, p.x);
    box.min.y = std::min(box.min.y, p.y);
    box.min.z = std::min(box.min.z, p.z);
    box.max.x = std::max(box.max.x, p.x);
    box.max.y = std::max(box.max.y, p.y);
    box.max.z = std::max(box.max.z, p.z);
  }
  return box;
}

std::vector<std::array<std::size_t, 2>> touching_box_pairs(const std::vector<BoundingBox>& boxes) {
  std::vector<std::size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return boxes[i].min.x < boxes[j].min.x; });
  std::vector<std::array<std::size_t, 2>> pairs;
  std::vector<std::size_t> active;  // boxes whose x-range may still reach the sweep line
  for (const std::size_t i : order) {
    const BoundingBox& b = boxes[i];
    // A box whose max.x is below this min.x is below every later one too.
    std::erase_if(active, [&](std::size_t j) { return boxes[j].max.x < b.min.x; });
    for (const std::size_t j : active) {
      const BoundingBox& c = boxes[j];
      // x overlaps: c.min.x <= b.min.x (sorted) and c.max.x >= b.min.x (kept).
      if (closed_overlap(b.min.y, b.max.y, c.min.y, c.max.y) &&
          closed_overlap(b.min.z, b.max.z, c.min.z, c.max.z))
        pairs.push_back({std::min(i, j), std::max(i, j)});
    }
    active.push_back(i);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<ContactPair> overlapping_pairs(const std::vector<StraightTet>& tets) {
  std::vector<BoundingBox> boxes;
  boxes.reserve(tets.size());
  for (const StraightTet& t : tets) {
    // The precondition for every tet, also those whose box touches no other.
    if (det(t[1] - t[0], t[2] - t[0], t[3] - t[0]) == 0)
      throw std::invalid_argument("overlapping_pairs: a tetrahedron has zero volume");
    boxes.push_back(tet_box(t));
  }
  std::vector<ContactPair> out;
  for (const auto& [i, j] : touching_box_pairs(boxes)) {
    const TetContact c = tet_contact(tets[i], tets[j]);
    if (c == TetContact::Overlap) out.push_back({i, j, c});
  }
  return out;
}

}  // namespace bzg
