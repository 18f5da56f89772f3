// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench certify`: throughput of bzg-certify's regularity check (exact, with the
// floating-point filter) against Gmsh's own Jacobian check (AnalyseMeshQuality, double
// precision) on the same meshes, in the same run, one thread each. JSON out.
#include <gmsh.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>

#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/io/msh_file.h"
#include "tests/certify/gmsh_meshes.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

nlohmann::ordered_json run(int order, double size) {
  bzg::test::make_mesh(bzg::test::MeshSpec{bzg::test::Shape::Sphere, order, false, size, false});
  const bzg::MshFile mesh = bzg::current_gmsh_model("sphere");

  auto start = Clock::now();
  const auto gmsh_ratio = bzg::test::gmsh_jacobian_ratio();
  const double gmsh_seconds = seconds_since(start);

  bzg::certify::MeshRegularityOptions options;
  options.threads = 1;
  start = Clock::now();
  const auto ours = bzg::certify::certify_mesh_regularity(mesh, options);
  const double our_seconds = seconds_since(start);

  options.threads = 2;
  start = Clock::now();
  (void)bzg::certify::certify_mesh_regularity(mesh, options);
  const double two_thread_seconds = seconds_since(start);

  // The full certificate after regularity, one thread: exact nets, facets, boundary.
  start = Clock::now();
  std::vector<std::size_t> tags;
  const auto nets = bzg::certify::exact_nets(mesh, tags);
  std::vector<bool> pairwise;
  for (const auto& e : nets) pairwise.push_back(bzg::certify::is_straight(e));
  const auto checks = bzg::certify::check_mesh(nets, tags, pairwise, ours.regular == ours.elements, 1);
  const double full_seconds = our_seconds + seconds_since(start);

  const double n = static_cast<double>(ours.elements);
  return {{"order", order},
          {"full_certificate_seconds", full_seconds},
          {"full_certificate_elements_per_second", n / full_seconds},
          {"full_certificate_facets_seconds", checks.facet_seconds},
          {"full_certificate_boundary_seconds", checks.boundary_seconds},
          {"injectivity", checks.injectivity},
          {"ratio_full_over_gmsh_check", gmsh_seconds / full_seconds},
          {"regularity_two_threads_speedup", our_seconds / two_thread_seconds},
          {"elements", ours.elements},
          {"gmsh_elements_checked", gmsh_ratio.size()},
          {"bzg_seconds", our_seconds},
          {"gmsh_seconds", gmsh_seconds},
          {"bzg_elements_per_second", n / our_seconds},
          {"gmsh_elements_per_second", n / gmsh_seconds},
          {"ratio_bzg_over_gmsh", gmsh_seconds / our_seconds},
          {"decided_by_filter", ours.by_filter},
          {"regular", ours.regular},
          {"irregular", ours.irregular},
          {"inconclusive", ours.inconclusive}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--out") out_path = argv[i + 1];
  bzg::GmshSession session;
  gmsh::option::setNumber("General.NumThreads", 1);
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  results.push_back(run(3, 0.07));
  results.push_back(run(4, 0.07));
  const nlohmann::ordered_json report = {{"suite", "certify"},
                                         {"target", "bzg at least half of Gmsh's throughput"},
                                         {"threads", 1},
                                         {"benchmarks", results}};
  if (out_path.empty())
    std::cout << report.dump(2) << '\n';
  else
    std::ofstream(out_path) << report.dump(2) << '\n';
  return 0;
}
