// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench certify`: bzg-certify against Gmsh's fastest validity check on the same Gmsh
// meshes (a sphere and a spherical shell, orders 2-4), in the same run. Measured, best of
// --repeat runs each: our regularity check and our full certificate (in process, after the
// file is read), Gmsh's core routine jacobianBasedQuality::minMaxJacobianDeterminant
// (gmsh_core.h, after the file is read), and whole processes: `bzg-certify --quiet FILE`
// against bzg_gmsh_check (read with the Gmsh SDK, Gmsh's core check on every element). One
// thread and all threads; wall and CPU time (the steadier one on a shared machine). Beside
// them, the machine's ceiling: a perfectly parallel process (bzg_parallel_ceiling) as long as
// bzg-certify's one-thread process, on one thread and all. JSON out (--out), the ratios
// against issue 14's targets on stderr.
// Timings, never assertions: nothing here fails on a slow machine.
#include <gmsh.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <thread>

#include "certify/checks/mesh_regularity.h"
#include "certify/checks/msh_certificate.h"
#include "certify/io/msh_gmsh.h"
#include "tests/bench/gmsh_core.h"
#include "tests/certify/gmsh_meshes.h"

namespace {

using Clock = std::chrono::steady_clock;
using bzg::test::Shape;

// The interval-arithmetic peer (Sichetti et al., ACM TOG 2025) on the 20,375-element order-3
// sphere, one thread, check only, as issue 14 reports it (another machine).
constexpr double kPeerSphereOrder3 = 20375 / 0.103;

struct Settings {
  int repeat = 3;
  bool quick = false;  // --quick 1: the order-3 sphere only
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::string dir;
  double ceiling_steps_per_second = 0;  // bzg_parallel_ceiling on one thread
};

// Wall and CPU seconds (this process's threads plus waited-for children: on a shared,
// loaded machine the CPU time is the steadier measure of the work done).
struct Timing {
  double wall = INFINITY, cpu = INFINITY;
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  rusage children{};
  getrusage(RUSAGE_CHILDREN, &children);
  const auto tv = [](const timeval& v) {
    return static_cast<double>(v.tv_sec) + 1e-6 * static_cast<double>(v.tv_usec);
  };
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec) +
         tv(children.ru_utime) + tv(children.ru_stime);
}

// The best (smallest) wall and CPU times of `repeat` runs of f, each minimized on its own.
Timing best_of(int repeat, const std::function<void()>& f, Timing best = {}) {
  for (int r = 0; r < repeat; ++r) {
    const auto start = Clock::now();
    const double cpu = cpu_seconds();
    f();
    best.cpu = std::min(best.cpu, cpu_seconds() - cpu);
    best.wall = std::min(best.wall, std::chrono::duration<double>(Clock::now() - start).count());
  }
  return best;
}

int run_command(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string ceiling_command(double steps, unsigned threads) {
  return std::string(BZG_PARALLEL_CEILING_EXE) + " " +
         std::to_string(static_cast<unsigned long long>(steps)) + " " + std::to_string(threads) +
         " > /dev/null";
}

// Steps a second of bzg_parallel_ceiling on one thread, from a run of about a fifth of a
// second (its start-up included, as in the runs it sizes).
double ceiling_rate() {
  constexpr double kSteps = 2e8;
  const Timing t = best_of(3, [] { run_command(ceiling_command(kSteps, 1)); });
  return kSteps / t.wall;
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

nlohmann::ordered_json rate(double elements, const Timing& t) {
  return {{"seconds", t.wall}, {"elements_per_second", elements / t.wall}, {"cpu_seconds", t.cpu}};
}

// ours and theirs: seconds for the same work; the ratio theirs / ours, by wall and CPU time.
nlohmann::ordered_json ratio(const Timing& theirs, const Timing& ours, double target) {
  const double wall = theirs.wall / ours.wall, cpu = theirs.cpu / ours.cpu;
  return {{"ratio", wall},
          {"ratio_cpu", cpu},
          {"target", target},
          {"met", wall >= target},
          {"met_cpu", cpu >= target}};
}

// A speedup (wall time only: CPU time does not shrink with threads).
nlohmann::ordered_json speedup(const Timing& one, const Timing& all, double target) {
  const double wall = one.wall / all.wall;
  return {{"ratio", wall}, {"target", target}, {"met", wall >= target}};
}

nlohmann::ordered_json run_case(const Settings& s, Shape shape, int order, double size) {
  bzg::test::make_mesh(bzg::test::MeshSpec{shape, order, false, size, false});
  const std::string name =
      std::string(shape == Shape::Sphere ? "sphere" : "shell") + "_order" + std::to_string(order);
  const std::string path = s.dir + "/certify_" + name + ".msh";
  bzg::test::write_msh(path, 4.1, false);

  bzg::MshFile mesh;
  const Timing read_all = best_of(s.repeat, [&] { mesh = bzg::read_msh(path, s.threads); });
  const Timing read = best_of(s.repeat, [&] { mesh = bzg::read_msh(path); });
  bzg::certify::MeshRegularity regularity;
  const auto regularity_on = [&](unsigned threads) {
    bzg::certify::MeshRegularityOptions options;
    options.threads = threads;
    return best_of(s.repeat,
                   [&] { regularity = bzg::certify::certify_mesh_regularity(mesh, options); });
  };
  const Timing regularity_1 = regularity_on(1), regularity_all = regularity_on(s.threads);
  std::string injectivity;
  const auto full_on = [&](unsigned threads) {
    bzg::certify::MeshRegularityOptions options;
    options.threads = threads;
    // As bzg-certify does it (msh_certificate.h).
    return best_of(s.repeat, [&] {
      injectivity = bzg::certify::certify_msh(mesh, options).checks.injectivity;
    });
  };
  const Timing full_1 = full_on(1), full_all = full_on(s.threads);

  const auto tags = bzg::bench::volume_element_tags();  // the file is Gmsh's current model
  bzg::bench::GmshCoreResult gmsh;
  const Timing gmsh_core = best_of(s.repeat, [&] { gmsh = bzg::bench::gmsh_core_check(tags); });

  // The three processes interleaved, so that each sees the same load; best of each.
  int bzg_exit = 0, gmsh_exit = 0;
  Timing process_1, process_all, gmsh_process;
  const auto bzg_command = [&](unsigned threads) {
    return std::string(BZG_CERTIFY_EXE) + " --quiet --threads " + std::to_string(threads) + " '" +
           path + "' > /dev/null";
  };
  const std::string gmsh_command = std::string(BZG_GMSH_CHECK_EXE) + " '" + path + "' > /dev/null";
  for (int r = 0; r < s.repeat; ++r) {
    process_1 = best_of(
        1, [&] { bzg_exit = run_command(bzg_command(1)); }, process_1);
    gmsh_process = best_of(
        1, [&] { gmsh_exit = run_command(gmsh_command); }, gmsh_process);
    process_all = best_of(
        1, [&] { bzg_exit = run_command(bzg_command(s.threads)); }, process_all);
  }

  // The ceiling: a perfectly parallel process as long as ours on one thread.
  Timing ceiling_1, ceiling_all;
  const double steps = s.ceiling_steps_per_second * process_1.wall;
  for (int r = 0; r < s.repeat; ++r) {
    ceiling_1 = best_of(1, [&] { run_command(ceiling_command(steps, 1)); }, ceiling_1);
    ceiling_all = best_of(1, [&] { run_command(ceiling_command(steps, s.threads)); }, ceiling_all);
  }

  const double n = static_cast<double>(regularity.elements);
  nlohmann::ordered_json process_speedup = speedup(process_1, process_all, 1.7);
  process_speedup["ceiling"] = ceiling_1.wall / ceiling_all.wall;
  nlohmann::ordered_json ratios = {
      {"full_process_1_thread_vs_gmsh_process", ratio(gmsh_process, process_1, 1)},
      {"regularity_1_thread_vs_gmsh_core", ratio(gmsh_core, regularity_1, 2)},
      {"regularity_speedup_all_threads", speedup(regularity_1, regularity_all, 1.7)},
      {"full_certificate_speedup_all_threads", speedup(full_1, full_all, 1.7)},
      {"read_speedup_all_threads", speedup(read, read_all, 1.7)},
      {"process_speedup_all_threads", process_speedup}};
  if (shape == Shape::Sphere && order == 3)
    ratios["regularity_1_thread_vs_interval_peer"] =
        ratio(Timing{n / kPeerSphereOrder3, n / kPeerSphereOrder3}, regularity_1, 1);
  return {{"mesh", name},
          {"file", path},
          {"elements", regularity.elements},
          {"regular", regularity.regular},
          {"decided_by_filter", regularity.by_filter},
          {"injectivity", injectivity},
          {"bzg_certify_exit", bzg_exit},
          {"gmsh_elements", gmsh.elements},
          {"gmsh_nonpositive_lower_bound", gmsh.nonpositive},
          {"gmsh_check_exit", gmsh_exit},
          {"read", rate(n, read)},
          {"read_all_threads", rate(n, read_all)},
          {"regularity_1_thread", rate(n, regularity_1)},
          {"regularity_all_threads", rate(n, regularity_all)},
          {"full_certificate_1_thread", rate(n, full_1)},
          {"full_certificate_all_threads", rate(n, full_all)},
          {"gmsh_core_1_thread", rate(n, gmsh_core)},
          {"process_bzg_certify_1_thread", rate(n, process_1)},
          {"process_bzg_certify_all_threads", rate(n, process_all)},
          {"process_gmsh_check", rate(n, gmsh_process)},
          {"process_parallel_ceiling_1_thread", rate(n, ceiling_1)},
          {"process_parallel_ceiling_all_threads", rate(n, ceiling_all)},
          {"ratios", ratios}};
}

void print_ratios(const nlohmann::ordered_json& results) {
  for (const auto& r : results) {
    std::cerr << r["mesh"].get<std::string>() << " (" << r["elements"] << " elements)\n";
    for (const auto& [what, v] : r["ratios"].items()) {
      std::cerr << "  " << what << ": " << v["ratio"].get<double>();
      if (v.contains("ratio_cpu"))
        std::cerr << " (CPU time " << v["ratio_cpu"].get<double>() << ")";
      std::cerr << ", target " << v["target"].get<double>() << ": "
                << (v["met"].get<bool>() ? "met" : "NOT met");
      if (v.contains("ceiling"))
        std::cerr << " (a perfectly parallel process as long: " << v["ceiling"].get<double>()
                  << ")";
      if (v.contains("met_cpu"))
        std::cerr << " (CPU time: " << (v["met_cpu"].get<bool>() ? "met" : "NOT met") << ")";
      std::cerr << "\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  Settings s;
  const char* usage =
      "usage: bzg_bench_certify [--out FILE.json] [--repeat N] [--quick 0|1]\n"
      "  --repeat N  best of N runs of each measurement (default 3)\n"
      "  --quick 1   the order-3 sphere alone\n";
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << usage;
      return 0;
    }
    const bool known = flag == "--out" || flag == "--repeat" || flag == "--quick";
    int number = 0;
    const bool numeric = i + 1 < argc && std::sscanf(argv[i + 1], "%d", &number) == 1;
    if (!known || i + 1 >= argc || (flag != "--out" && !numeric)) {
      std::cerr << "bzg_bench_certify: bad argument '" << flag << "'\n" << usage;
      return 2;
    }
    if (flag == "--out") out_path = argv[i + 1];
    if (flag == "--repeat") s.repeat = std::max(1, number);
    if (flag == "--quick") s.quick = number != 0;
  }
  s.dir = out_path.empty() ? std::filesystem::temp_directory_path().string()
                           : std::filesystem::path(out_path).parent_path().string();
  if (s.dir.empty()) s.dir = ".";
  bzg::GmshSession session;
  gmsh::option::setNumber("General.NumThreads", 1);
  const std::string load_before = load_average();
  s.ceiling_steps_per_second = ceiling_rate();
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (Shape shape : {Shape::Sphere, Shape::SphericalShell})
    for (int order : {2, 3, 4})
      if (!s.quick || (shape == Shape::Sphere && order == 3))
        results.push_back(run_case(s, shape, order, 0.1));
  const nlohmann::ordered_json report = {
      {"suite", "certify"},
      {"targets",
       "issue 14: full certificate, whole process, one thread >= Gmsh's whole-process check; "
       "regularity >= 2x Gmsh's core routine and >= the interval peer; all threads >= 1.7x one"},
      {"threads_all", s.threads},
      {"repeat_best_of", s.repeat},
      {"load_average_before", load_before},
      {"load_average_after", load_average()},
      {"benchmarks", results}};
  print_ratios(results);
  if (out_path.empty())
    std::cout << report.dump(2) << '\n';
  else
    std::ofstream(out_path) << report.dump(2) << '\n';
  return 0;
}
