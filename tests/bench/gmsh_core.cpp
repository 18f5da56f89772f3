// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/bench/gmsh_core.h"

#include <gmsh.h>

namespace bzg::bench {

std::vector<std::size_t> volume_element_tags() {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, 3);
  std::vector<std::size_t> out;
  for (const auto& block : tags) out.insert(out.end(), block.begin(), block.end());
  return out;
}

GmshCoreResult gmsh_core_check(const std::vector<std::size_t>& tags) {
  GmshCoreResult r;
  GModel* model = GModel::current();
  for (std::size_t tag : tags) {
    MElement* e = model->getMeshElementByTag(static_cast<int>(tag));
    if (e == nullptr) continue;
    double lo = 0, hi = 0;
    jacobianBasedQuality::minMaxJacobianDeterminant(e, lo, hi);
    ++r.elements;
    r.nonpositive += lo <= 0 ? 1 : 0;
  }
  return r;
}

}  // namespace bzg::bench
