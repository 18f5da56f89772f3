// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/msh_certificate.h"

#include <chrono>
#include <exception>
#include <functional>

#include "certify/checks/workers.h"

namespace bzg::certify {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

MshCertificate certify_msh(const MshFile& mesh, const MeshRegularityOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MshCertificate out;
  // The refusals first (the conversions below would name an unsupported type before a
  // hexahedron), then the conversions, once for both checks.
  check_certifiable(mesh, options);
  const SharedConversions conversions = lagrange_conversions(mesh);
  MeshRegularityRun run(mesh, options, conversions);
  const std::function<bool()> piece = [&] { return run.piece(); };
  Workers workers(options.threads);
  BackgroundWork regularity(workers, piece);
  // One thread has no idle time to fill: the elements first, as the one-thread path always
  // ran (the order-2 sphere's certificate took 24.4 ms so, 26.1 ms the other way round).
  const bool alone = workers.size() == 1;
  if (alone) {
    regularity.finish();
    out.regularity_seconds = seconds_since(start);
  }
  std::exception_ptr checks_failure;
  try {
    const auto view_start = std::chrono::steady_clock::now();
    out.view = std::make_unique<MshView>(mesh, workers, conversions);
    out.conversion_seconds = seconds_since(view_start);
    out.checks = check_mesh_geometry(*out.view, workers, PairwiseTest::when_needed);
    out.checks.nodes_sharing_a_position = out.view->nodes_sharing_a_position();
  } catch (...) {
    checks_failure = std::current_exception();
  }
  if (!alone) {
    // The regularity check's exception first when both fail, as on one thread.
    regularity.finish();
    out.regularity_seconds = seconds_since(start);
  }
  if (checks_failure) std::rethrow_exception(checks_failure);
  out.regularity = run.result();
  set_injectivity(out.checks, *out.view, out.regularity.regular == out.regularity.elements);
  finish_overlaps(out.checks, *out.view, workers);
  return out;
}

}  // namespace bzg::certify
