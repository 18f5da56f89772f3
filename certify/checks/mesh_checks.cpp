// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/mesh_checks.h"

namespace bzg::certify {

bool MeshCheckResult::ok() const {
  return facets.failures.empty() && overlaps.empty() && injectivity.rfind("certified", 0) == 0;
}

MeshCheckResult check_mesh(const std::vector<ElementNet>& elements,
                           const std::vector<std::size_t>& tags, const std::vector<bool>& pairwise,
                           bool all_regular) {
  MeshCheckResult r;
  r.facets = check_facets(elements, tags);
  r.overlaps = overlapping_pairs(elements, tags, pairwise);
  for (bool b : pairwise) r.pairwise_elements += b ? 1 : 0;
  r.boundary = check_boundary(elements, r.facets.boundary);
  if (!all_regular)
    r.injectivity = "not certified: not every element is regular";
  else if (!r.facets.failures.empty())
    r.injectivity = "not certified: facets do not conform";
  else if (!r.boundary.closed)
    r.injectivity =
        "not certified: the boundary is not a closed surface (" + r.boundary.problem + ")";
  else if (r.boundary.components != 1)
    r.injectivity = "not certified: the boundary has " + std::to_string(r.boundary.components) +
                    " components (their nesting is not checked)";
  else if (!r.boundary.checked)
    r.injectivity = "not certified: the embedding of the curved boundary is not checked";
  else if (!r.boundary.embedded)
    r.injectivity = "not certified: " + r.boundary.problem;
  else
    r.injectivity = "certified";
  return r;
}

}  // namespace bzg::certify
