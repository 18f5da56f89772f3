// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg-certify MESH [--patches FILE.bv] [--report FILE.json] [--max-depth D] [--threads K]
// Exact regularity of every element of a curved tetrahedral mesh from any tool (Appendix A).
// Exit codes: 0 certified, 1 a violation found, 2 unreadable input or usage, 3 only
// inconclusive elements stand between the mesh and a certificate.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "certify/checks/conformance.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/msh_certificate.h"
#include "certify/checks/parallel_jobs.h"
#include "certify/cli/heap_setup.h"
#include "certify/cli/out_of_memory.h"
#include "certify/cli/report.h"
#include "certify/io/exact_mesh.h"
#include "certify/io/exit_code.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_file.h"
#include "certify/io/part_team.h"
#include "certify/io/patch_file.h"

namespace {

struct Options {
  std::string mesh, patches, report;
  int max_depth = bzg::certify::RegularityOptions{}.max_depth;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  bool quiet = false;
  bool tetrahedra_only = false;
};

bool is_exact_format(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".bzg") == 0;
}

bzg::ExitCode exit_code(const bzg::certify::CertifyReport& r) {
  if (bzg::certify::certified(r)) return bzg::ExitCode::Success;
  if (r.regularity.irregular > 0 || r.checks.facet_errors == "failed" ||
      r.checks.overlaps == "failed" || r.checks.conformance == "failed")
    return bzg::ExitCode::CheckFailed;
  // Every element regular, the boundary embedding undecided for some facet pairs: a limit.
  if (r.regularity.regular == r.regularity.elements && !r.mesh.boundary.undecided.empty() &&
      r.mesh.boundary.closed && r.mesh.facets.failures.empty())
    return bzg::ExitCode::LimitReached;
  // Every element regular, yet no injectivity certificate (an open or disconnected boundary):
  // a failed check, not a limit.
  if (r.regularity.regular == r.regularity.elements) return bzg::ExitCode::CheckFailed;
  return bzg::ExitCode::LimitReached;
}

// Wall seconds of f().
template <class F>
double seconds_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The report's path holds this run's report or nothing: a report left there by an earlier run
// could be taken for this one's when this run refuses its input or runs out of memory (from
// review). So a file there is removed first; the path must not name an input.
std::optional<std::string> clear_report_path(const Options& o) {
  if (o.report.empty()) return std::nullopt;
  std::error_code ec;
  for (const std::string* input : {&o.mesh, &o.patches})
    if (!input->empty() && std::filesystem::equivalent(o.report, *input, ec))
      return o.report + ": --report names an input file";
  if (std::filesystem::is_regular_file(o.report, ec)) std::filesystem::remove(o.report, ec);
  return std::nullopt;
}

int run(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  if (const auto error = clear_report_path(o)) {
    std::cerr << "bzg-certify: " << *error << '\n';
    return bzg::to_int(bzg::ExitCode::Usage);
  }
  // The reader's threads, joined only when run() returns: the reader stops them, and by then
  // they have ended (part_team.h).
  bzg::PartTeam reader_team(o.threads);
  bzg::certify::CertifyReport report;
  report.input = o.mesh;
  bzg::certify::MeshRegularityOptions options;
  options.element.max_depth = o.max_depth;
  options.threads = o.threads;
  options.tetrahedra_only = o.tetrahedra_only;
  if (!o.quiet)
    options.progress = [](std::size_t done, std::size_t total) {
      std::cerr << "bzg-certify: " << done << " of " << total << " elements\n";
    };
  if (!o.patches.empty() && !is_exact_format(o.mesh)) {
    std::cerr << "bzg-certify: " << o.mesh
              << ": --patches needs the exact format .bzg (a .msh does not say which facets lie on "
                 "which patch)\n";
    return bzg::to_int(bzg::ExitCode::Usage);
  }
  auto stage_start = start;
  const auto lap = [&stage_start] {
    const auto now = std::chrono::steady_clock::now();
    const double t = std::chrono::duration<double>(now - stage_start).count();
    stage_start = now;
    return t;
  };
  try {
    bzg::PatchFile patch_file;
    if (!o.patches.empty()) patch_file = bzg::read_patch_file(o.patches);
    bzg::certify::MeshCheckResult checks;
    double conversion = 0;  // node ids and straightness for the mesh checks
    if (is_exact_format(o.mesh)) {
      const bzg::ExactMesh exact = bzg::read_exact_mesh(o.mesh);
      std::vector<bzg::certify::ElementNet> nets;
      std::vector<std::size_t> tags;
      for (const bzg::ExactElement& e : exact.elements) {
        nets.push_back(bzg::certify::ElementNet{exact.degree, e.points});
        tags.push_back(e.tag);
      }
      // Face, edge and straight elements: their union is that of their linear versions.
      const std::vector<bool> pairwise(nets.size(), true);
      bzg::certify::check_certifiable(nets, tags);
      report.stages.read = lap();
      const bzg::certify::NetsView view(nets, tags, pairwise);
      checks = bzg::certify::run_beside(
          o.threads > 1,
          [&] {
            report.stages.regularity = seconds_of([&] {
              report.regularity = bzg::certify::certify_nets(nets, tags, options);
              if (o.patches.empty()) return;
              const auto c = bzg::certify::check_conformance(
                  exact, nets, bzg::certify::patch_triangles(patch_file));
              report.checks.conformance = c.verdict;
              report.conformance_problems = c.problems;
            });
          },
          [&] { return bzg::certify::check_mesh_geometry(view, o.threads); });
      bzg::certify::set_injectivity(checks, view,
                                    report.regularity.regular == report.regularity.elements);
    } else {
      const bzg::MshFile mesh = bzg::read_msh(o.mesh, reader_team);
      report.stages.read = lap();
      bzg::certify::MshCertificate c = bzg::certify::certify_msh(mesh, options);
      report.regularity = std::move(c.regularity);
      report.stages.regularity = c.regularity_seconds;
      conversion = c.conversion_seconds;
      checks = std::move(c.checks);
    }
    bzg::certify::set_mesh_checks(report, std::move(checks));
    report.stages.facets = conversion + report.mesh.facet_seconds;
    report.stages.boundary = report.mesh.boundary_seconds;
  } catch (const bzg::InputError& e) {
    std::cerr << "bzg-certify: " << e.what() << '\n';
    return bzg::to_int(bzg::ExitCode::Usage);
  } catch (const std::invalid_argument& e) {
    std::cerr << "bzg-certify: " << o.mesh << ": " << e.what() << '\n';
    return bzg::to_int(bzg::ExitCode::Usage);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.report.empty()) {
    // The whole text first: running out of memory while it is made leaves no file behind.
    std::ostringstream text;
    bzg::certify::write_json(text, report);
    std::ofstream out(o.report);
    out << text.str();
    out.close();
    if (!out) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(o.report, ec)) std::filesystem::remove(o.report, ec);
      std::cerr << "bzg-certify: " << o.report << ": cannot write the report\n";
      return bzg::to_int(bzg::ExitCode::Usage);
    }
  }
  bzg::certify::write_summary(std::cout, report);
  return bzg::to_int(exit_code(report));
}

int parse_and_run(int argc, char** argv) {
  CLI::App app{"bzg-certify: exact certificate of a curved tetrahedral mesh (Gmsh .msh)"};
  app.set_version_flag("--version", std::string("bzg-certify ") + BZG_VERSION);
  Options o;
  app.add_option("MESH", o.mesh,
                 "mesh file: Gmsh .msh (2.2 or 4.1, ASCII or binary) or the exact format .bzg")
      ->required();
  app.add_option("--patches", o.patches, "input patches (.bv/.bpt) for the conformance check");
  app.add_option("--report", o.report,
                 "write the JSON report to this file (a file there is removed first: it holds this "
                 "run's report or nothing)");
  app.add_option("--max-depth", o.max_depth, "bisection levels per element before Inconclusive")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  app.add_option("--threads", o.threads,
                 "worker threads (with 2 or more, the regularity check runs beside the mesh "
                 "checks; for a .bzg mesh, this many for each)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  app.add_flag("--quiet", o.quiet, "no progress messages on stderr");
  app.add_flag("--tetrahedra-only", o.tetrahedra_only,
               "certify the tetrahedra of a mesh that also has hexahedra, prisms or pyramids (the "
               "verdict says so)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "bzg-certify: " << e.what() << " (see bzg-certify --help)\n";
    return bzg::to_int(bzg::ExitCode::Usage);
  }
  return run(o);
}

}  // namespace

int main(int argc, char** argv) {
  bzg::certify::exit_when_out_of_memory("bzg-certify", bzg::to_int(bzg::ExitCode::LimitReached));
  bzg::certify::prepare_heap();
  // Setting up and parsing the options allocate too (a long argument under a memory limit).
  try {
    return parse_and_run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "bzg-certify: out of memory\n";
    return bzg::to_int(bzg::ExitCode::LimitReached);
  }
}
