// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/mesh_checks.h"

#include <chrono>

#include "certify/checks/mesh_view.h"
#include "certify/checks/workers.h"

namespace bzg::certify {

bool MeshCheckResult::ok() const {
  return facets.failures.empty() && overlaps.empty() && injectivity.rfind("certified", 0) == 0;
}

namespace {

// Components with positive enclosed volume (outer surfaces). With an embedded boundary the
// number of preimages of a point off the boundary is the sum of the components' winding
// numbers, +-1 inside each, so at most one positive component bounds it by 1.
std::size_t outer_components(const BoundaryCheck& b) {
  std::size_t count = 0;
  for (int s : b.component_signs) count += s > 0 ? 1 : 0;
  return count;
}

}  // namespace

std::string facet_pair_text(const MeshCheckResult& r, const std::vector<std::size_t>& tags,
                            const std::pair<std::size_t, std::size_t>& pair) {
  const auto one = [&](std::size_t i) {
    const BoundaryFacet& f = r.facets.boundary[i];
    return "element " + std::to_string(tags[f.element_index]) + " facet " + std::to_string(f.facet);
  };
  return one(pair.first) + " and " + one(pair.second);
}

MeshCheckResult check_mesh(const std::vector<ElementNet>& elements,
                           const std::vector<std::size_t>& tags, const std::vector<bool>& pairwise,
                           bool all_regular, unsigned threads) {
  return check_mesh(NetsView(elements, tags, pairwise), all_regular, threads);
}

MeshCheckResult check_mesh(const MeshView& mesh, bool all_regular, unsigned threads) {
  MeshCheckResult r = check_mesh_geometry(mesh, threads);
  set_injectivity(r, mesh, all_regular);
  return r;
}

MeshCheckResult check_mesh_geometry(const MeshView& mesh, unsigned threads) {
  Workers workers(threads);
  return check_mesh_geometry(mesh, workers);
}

MeshCheckResult check_mesh_geometry(const MeshView& mesh, Workers& workers, PairwiseTest pairwise) {
  MeshCheckResult r;
  auto start = std::chrono::steady_clock::now();
  const auto lap = [&start] {
    const auto now = std::chrono::steady_clock::now();
    const double t = std::chrono::duration<double>(now - start).count();
    start = now;
    return t;
  };
  r.facets = check_facets(mesh, workers);
  if (pairwise == PairwiseTest::run)
    r.overlaps = overlapping_pairs(mesh, workers, &r.overlap_stats);
  else
    r.pairwise_deferred = true;
  for (std::size_t i = 0; i < mesh.size(); ++i) r.pairwise_elements += mesh.pairwise(i) ? 1 : 0;
  r.facet_seconds = lap();
  r.boundary = check_boundary(mesh, r.facets.boundary, workers);
  r.boundary_seconds = lap();
  return r;
}

void finish_overlaps(MeshCheckResult& r, const MeshView& mesh, Workers& workers) {
  if (!r.pairwise_deferred) return;
  r.pairwise_deferred = false;
  if (r.injectivity == "certified") {
    r.overlaps_by_certificate = true;
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  r.overlaps = overlapping_pairs(mesh, workers, &r.overlap_stats);
  r.facet_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void set_injectivity(MeshCheckResult& r, const MeshView& mesh, bool all_regular) {
  std::vector<std::size_t> tags(mesh.size());
  for (std::size_t i = 0; i < tags.size(); ++i) tags[i] = mesh.tag(i);
  if (!all_regular)
    r.injectivity = "not certified: not every element is regular";
  else if (!r.facets.failures.empty())
    r.injectivity = "not certified: facets do not conform";
  else if (!r.boundary.closed)
    r.injectivity =
        "not certified: the boundary is not a closed surface (" + r.boundary.problem + ")";
  else if (!r.boundary.crossing.empty())
    r.injectivity = "not certified: boundary facets cross (" +
                    facet_pair_text(r, tags, r.boundary.crossing[0]) + ", " +
                    (r.boundary.stopped ? "at least " : "") +
                    std::to_string(r.boundary.crossing.size()) + " pairs)";
  else if (!r.boundary.undecided.empty())
    r.injectivity = "not certified: the boundary's embedding is undecided for " +
                    std::to_string(r.boundary.undecided.size()) +
                    " facet pairs (first: " + facet_pair_text(r, tags, r.boundary.undecided[0]) +
                    "; subdivision budget reached)";
  else if (outer_components(r.boundary) != 1)
    r.injectivity = "not certified: " + std::to_string(outer_components(r.boundary)) + " of the " +
                    std::to_string(r.boundary.components) +
                    " boundary components enclose positive volume (one outer surface is required: "
                    "nested or separate bodies)";
  else
    r.injectivity = "certified";
}

}  // namespace bzg::certify
