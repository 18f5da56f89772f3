// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/mesh_regularity.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>

#include "certify/bernstein/jacobian.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/lagrange_filter.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/parallel_jobs.h"
#include "certify/checks/workers.h"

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
    out.degenerate += r.kind == Irregularity::Degenerate ? 1 : 0;
    out.negative += r.kind == Irregularity::Negative ? 1 : 0;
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

// A piece is about this many Bernstein coefficients of det J (degree 3(n-1)): 64 order-2
// elements, 15 of order 3, 5 of order 4, tens of microseconds each when the fast filter
// decides them. Smaller pieces keep a step's threads waiting less; the order-2 sphere's
// certificate on two threads took the same time, within noise, with 16 to 256 per piece.
constexpr std::size_t kPieceCoefficients = 1280;

struct MeshRegularityRun::State {
  State(const MshFile& m, const MeshRegularityOptions& o) : mesh(m), options(o) {}
  const MshFile& mesh;
  MeshRegularityOptions options;
  SharedConversions conversions;
  std::vector<std::unique_ptr<LagrangeJacobianFilter>> filters;
  // Element i of the mesh (blocks one after another) is element i - starts[b] of block b, for
  // the last b with starts[b] <= i. Not a list of jobs: writing one for every element was
  // 0.1 ms on the order-2 sphere when its memory was already there, up to 1.9 ms when it
  // was fresh, before any thread could help (issue 14).
  std::vector<std::size_t> starts;
  std::size_t elements = 0;
  std::set<int> orders;
  std::size_t piece_size = 1;
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  // The elements the fast filter left, piece by piece, as (job, result): no RegularityResult
  // is made for the others.
  std::vector<std::vector<std::pair<std::size_t, RegularityResult>>> rest;
  std::mutex progress_mutex;  // one report at a time; a thread that finds it taken skips
  std::chrono::steady_clock::time_point last_progress = std::chrono::steady_clock::now();

  void report_progress() {
    const std::unique_lock<std::mutex> lock(progress_mutex, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_progress < std::chrono::seconds(1)) return;
    last_progress = now;
    options.progress(done.load(), elements);
  }

  Job job(std::size_t i) const {
    const auto b = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end(), i) -
                                            starts.begin()) - 1;
    return Job{&mesh.tetrahedra[b], conversions[b].get(), filters[b].get(), i - starts[b]};
  }
};

MeshRegularityRun::MeshRegularityRun(const MshFile& mesh, const MeshRegularityOptions& options,
                                     SharedConversions conversions)
    : state_(std::make_unique<State>(mesh, options)) {
  check_certifiable(mesh, options);
  State& s = *state_;
  s.conversions = conversions.empty() ? lagrange_conversions(mesh) : std::move(conversions);
  int highest = 1;
  for (std::size_t b = 0; b < mesh.tetrahedra.size(); ++b) {
    const MshTetrahedra& block = mesh.tetrahedra[b];
    s.filters.push_back(std::make_unique<LagrangeJacobianFilter>(*s.conversions[b]));
    s.orders.insert(block.type.order);
    highest = std::max(highest, block.type.order);
    s.starts.push_back(s.elements);
    s.elements += block.tags.size();
  }
  s.piece_size = std::max<std::size_t>(1, kPieceCoefficients / simplex3_count(3 * (highest - 1)));
  s.rest.resize((s.elements + s.piece_size - 1) / s.piece_size);
}

MeshRegularityRun::~MeshRegularityRun() = default;

bool MeshRegularityRun::piece() {
  State& s = *state_;
  if (s.failed.load(std::memory_order_relaxed)) return false;
  const std::size_t begin = s.next.fetch_add(s.piece_size);
  if (begin >= s.elements) return false;
  const std::size_t end = std::min(s.elements, begin + s.piece_size);
  auto& rest = s.rest[begin / s.piece_size];  // this piece's alone: no lock
  try {
    for (std::size_t i = begin; i < end; ++i) {
      const Job job = s.job(i);
      if (!(s.options.element.use_filter && fast_filter_regular(s.mesh, job)))
        rest.emplace_back(i, certify_job(s.mesh, job, s.options.element));
    }
    s.done += end - begin;
    if (s.options.progress) s.report_progress();
  } catch (...) {  // the other pieces stop; the caller gets the exception (workers.h)
    s.failed = true;
    throw;
  }
  return true;
}

MeshRegularity MeshRegularityRun::result() const {
  const State& s = *state_;
  // The elements the fast filter decided are counted as the rest's complement: only once
  // every element has been through a piece.
  if (s.failed || s.done != s.elements)
    throw std::logic_error("MeshRegularityRun::result: not every element has been checked");
  std::vector<RegularityResult> results;
  std::vector<std::size_t> tags;
  for (const auto& piece : s.rest)
    for (const auto& [k, r] : piece) {
      results.push_back(r);
      tags.push_back(s.job(k).block->tags[s.job(k).element]);
    }
  MeshRegularity out = summarize(results, tags, std::vector<int>(s.orders.begin(), s.orders.end()));
  const std::size_t by_fast_filter = s.elements - results.size();
  out.elements += by_fast_filter;
  out.regular += by_fast_filter;
  out.by_filter += by_fast_filter;
  out.skipped = s.mesh.other_volume_elements;
  return out;
}

MeshRegularity certify_mesh_regularity(const MshFile& mesh, const MeshRegularityOptions& options) {
  MeshRegularityRun run(mesh, options);
  const std::function<bool()> piece = [&] { return run.piece(); };
  Workers workers(options.threads);
  BackgroundWork(workers, piece).finish();
  return run.result();
}

}  // namespace bzg::certify
