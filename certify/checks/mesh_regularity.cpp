// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/mesh_regularity.h"

#include <algorithm>
#include <array>
#include <memory>
#include <set>
#include <stdexcept>

#include "certify/bernstein/jacobian.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/lagrange_filter.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/parallel_jobs.h"

namespace bzg::certify {

namespace {

struct Job {
  const MshTetrahedra* block;
  const LagrangeToBernstein* conversion;
  const LagrangeJacobianFilter* filter;
  std::size_t element;  // index within the block
};

// The filter straight from the nodes' doubles first; the exact conversion and the exact
// path only for the elements it cannot decide (and for the witnesses of irregular ones).
RegularityResult certify_job(const MshFile& mesh, const Job& job,
                             const RegularityOptions& options) {
  const auto n = static_cast<std::size_t>(job.block->type.num_nodes);
  const std::size_t* ids = &job.block->nodes[job.element * n];
  if (options.use_filter) {
    RegularityResult regular;
    regular.verdict = Verdict::Regular;
    regular.by_filter = true;
    // Translated to node 0 first (a small element far from the origin: lagrange_filter.h),
    // then as read.
    std::array<const std::array<double, 3>*, simplex3_count(kMaxCertifyDegree)> nodes{};
    for (std::size_t k = 0; k < n; ++k) nodes[k] = &mesh.coordinates[ids[k]];
    if (job.filter->proves_regular(nodes.data())) return regular;
    const auto node = [&](std::size_t k) -> const std::array<double, 3>& { return *nodes[k]; };
    const auto coords = job.conversion->convert_bounded(node);
    if (coords && classify_filtered(jacobian_scaled(*coords, job.conversion->order())) == FilterOutcome::Regular)
      return regular;
  }
  std::vector<RawPoint> nodes;
  nodes.reserve(n);
  for (std::size_t k = 0; k < n; ++k) nodes.push_back(mesh.point(ids[k]));
  RegularityOptions exact = options;
  exact.use_filter = false;
  return certify_regularity(job.conversion->convert(nodes), exact);
}

MeshRegularity summarize(const std::vector<RegularityResult>& results,
                         const std::vector<std::size_t>& tags, std::vector<int> orders) {
  MeshRegularity out;
  out.elements = results.size();
  out.orders = std::move(orders);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RegularityResult& r = results[i];
    out.by_filter += r.by_filter ? 1 : 0;
    if (r.verdict == Verdict::Regular) {
      ++out.regular;
      continue;
    }
    ++(r.verdict == Verdict::Irregular ? out.irregular : out.inconclusive);
    out.inverted += r.kind == Irregularity::Inverted ? 1 : 0;
    out.tangled += r.kind == Irregularity::Tangled ? 1 : 0;
    out.failures.push_back(ElementFailure{tags[i], r});
  }
  return out;
}

}  // namespace

std::vector<ElementNet> exact_nets(const MshFile& mesh, std::vector<std::size_t>& tags) {
  std::vector<ElementNet> out;
  tags.clear();
  for (const MshTetrahedra& block : mesh.tetrahedra) {
    const auto conversion = lagrange_conversion(block.type);
    const auto n = static_cast<std::size_t>(block.type.num_nodes);
    for (std::size_t e = 0; e < block.tags.size(); ++e) {
      std::vector<RawPoint> nodes;
      for (std::size_t k = 0; k < n; ++k) nodes.push_back(mesh.point(block.nodes[e * n + k]));
      out.push_back(conversion->convert(nodes));
      tags.push_back(block.tags[e]);
    }
  }
  return out;
}

MeshRegularity certify_nets(const std::vector<ElementNet>& nets,
                            const std::vector<std::size_t>& tags,
                            const MeshRegularityOptions& options) {
  std::set<int> orders;
  for (std::size_t i = 0; i < nets.size(); ++i) {
    const ElementNet& e = nets[i];
    if (e.degree < 1 || e.degree > kMaxCertifyDegree)
      throw std::invalid_argument(
          "element " + std::to_string(tags[i]) + " has degree " + std::to_string(e.degree) +
          "; the certifier supports degrees 1 to " + std::to_string(kMaxCertifyDegree));
    if (e.points.size() != simplex3_count(e.degree))
      throw std::invalid_argument("element " + std::to_string(tags[i]) + " has " +
                                  std::to_string(e.points.size()) + " control points, degree " +
                                  std::to_string(e.degree) + " needs " +
                                  std::to_string(simplex3_count(e.degree)));
    orders.insert(e.degree);
  }
  const auto results = parallel_map<RegularityResult>(
      nets.size(), options.threads, options.progress,
      [&](std::size_t i) { return certify_regularity(nets[i], options.element); });
  return summarize(results, tags, std::vector<int>(orders.begin(), orders.end()));
}

MeshRegularity certify_mesh_regularity(const MshFile& mesh, const MeshRegularityOptions& options) {
  if (!mesh.other_volume_elements.empty() && !options.tetrahedra_only) {
    std::string others;
    for (const auto& [type, count] : mesh.other_volume_elements)
      others += (others.empty() ? "" : ", ") + std::to_string(count) + " " + type;
    throw std::invalid_argument(
        "3-D elements other than tetrahedra (" + others +
        ") cannot be certified; --tetrahedra-only checks the tetrahedra alone");
  }
  std::vector<std::unique_ptr<LagrangeToBernstein>> conversions;
  std::vector<std::unique_ptr<LagrangeJacobianFilter>> filters;
  std::vector<Job> jobs;
  std::set<int> orders;
  for (const MshTetrahedra& block : mesh.tetrahedra) {
    conversions.push_back(lagrange_conversion(block.type));
    filters.push_back(std::make_unique<LagrangeJacobianFilter>(*conversions.back()));
    orders.insert(block.type.order);
    for (std::size_t e = 0; e < block.tags.size(); ++e)
      jobs.push_back(Job{&block, conversions.back().get(), filters.back().get(), e});
  }
  const auto results = parallel_map<RegularityResult>(
      jobs.size(), options.threads, options.progress,
      [&](std::size_t i) { return certify_job(mesh, jobs[i], options.element); });
  std::vector<std::size_t> tags;
  for (const Job& j : jobs) tags.push_back(j.block->tags[j.element]);
  MeshRegularity out = summarize(results, tags, std::vector<int>(orders.begin(), orders.end()));
  out.skipped = mesh.other_volume_elements;
  return out;
}

}  // namespace bzg::certify
