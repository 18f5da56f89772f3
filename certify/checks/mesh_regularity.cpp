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

// The nodes of a job's element.
std::array<const std::array<double, 3>*, simplex3_count(kMaxCertifyDegree)> job_nodes(const MshFile& mesh,
                                                                                   const Job& job) {
  const auto n = static_cast<std::size_t>(job.block->type.num_nodes);
  const std::size_t* ids = &job.block->nodes[job.element * n];
  std::array<const std::array<double, 3>*, simplex3_count(kMaxCertifyDegree)> nodes{};
  for (std::size_t k = 0; k < n; ++k) nodes[k] = &mesh.coordinates[ids[k]];
  return nodes;
}

// The first pass: the fast filter on the nodes translated to node 0 (lagrange_filter.h).
bool fast_filter_regular(const MshFile& mesh, const Job& job) {
  return job.filter->proves_regular(job_nodes(mesh, job).data());
}

// The elements the fast filter left: the filter on the nodes as read, then the exact
// conversion and the exact path (and the witnesses of irregular ones).
RegularityResult certify_job(const MshFile& mesh, const Job& job,
                             const RegularityOptions& options) {
  const auto nodes = job_nodes(mesh, job);
  const std::size_t n = job.conversion->num_nodes();
  if (options.use_filter) {
    const auto node = [&](std::size_t k) -> const std::array<double, 3>& { return *nodes[k]; };
    const auto coords = job.conversion->convert_bounded(node);
    if (coords && classify_filtered(jacobian_scaled(*coords, job.conversion->order())) == FilterOutcome::Regular) {
      RegularityResult regular;
      regular.verdict = Verdict::Regular;
      regular.by_filter = true;
      return regular;
    }
  }
  const std::size_t* ids = &job.block->nodes[job.element * n];
  std::vector<RawPoint> exact;
  exact.reserve(n);
  for (std::size_t k = 0; k < n; ++k) exact.push_back(mesh.point(ids[k]));
  RegularityOptions exact_options = options;
  exact_options.use_filter = false;
  return certify_regularity(job.conversion->convert(exact), exact_options);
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

void check_certifiable(const std::vector<ElementNet>& nets, const std::vector<std::size_t>& tags) {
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
  }
}

MeshRegularity certify_nets(const std::vector<ElementNet>& nets,
                            const std::vector<std::size_t>& tags,
                            const MeshRegularityOptions& options) {
  check_certifiable(nets, tags);
  std::set<int> orders;
  for (const ElementNet& e : nets) orders.insert(e.degree);
  const auto results = parallel_map<RegularityResult>(
      nets.size(), options.threads, options.progress,
      [&](std::size_t i) { return certify_regularity(nets[i], options.element); });
  return summarize(results, tags, std::vector<int>(orders.begin(), orders.end()));
}

void check_certifiable(const MshFile& mesh, const MeshRegularityOptions& options) {
  if (!mesh.other_volume_elements.empty() && !options.tetrahedra_only) {
    std::string others;
    for (const auto& [type, count] : mesh.other_volume_elements)
      others += (others.empty() ? "" : ", ") + std::to_string(count) + " " + type;
    throw std::invalid_argument(
        "3-D elements other than tetrahedra (" + others +
        ") cannot be certified; --tetrahedra-only checks the tetrahedra alone");
  }
  for (const MshTetrahedra& block : mesh.tetrahedra) require_supported(block.type);
}

MeshRegularity certify_mesh_regularity(const MshFile& mesh, const MeshRegularityOptions& options) {
  check_certifiable(mesh, options);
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
  // Two passes: the fast filter on every element (a byte each), then the full job on the
  // few it leaves, so that no per-element RegularityResult is made for the others.
  const auto fast = parallel_map<char>(jobs.size(), options.threads, {}, [&](std::size_t i) -> char {
    return options.element.use_filter && fast_filter_regular(mesh, jobs[i]) ? 1 : 0;
  });
  std::vector<std::size_t> rest, tags;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (!fast[i]) rest.push_back(i);
  const auto results = parallel_map<RegularityResult>(
      rest.size(), options.threads, options.progress,
      [&](std::size_t k) { return certify_job(mesh, jobs[rest[k]], options.element); });
  for (std::size_t k : rest) tags.push_back(jobs[k].block->tags[jobs[k].element]);
  MeshRegularity out = summarize(results, tags, std::vector<int>(orders.begin(), orders.end()));
  const std::size_t by_fast_filter = jobs.size() - rest.size();
  out.elements += by_fast_filter;
  out.regular += by_fast_filter;
  out.by_filter += by_fast_filter;
  out.skipped = mesh.other_volume_elements;
  return out;
}

}  // namespace bzg::certify
