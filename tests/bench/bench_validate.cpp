// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench validate`: wall time of `bzg validate`'s checks (Sec. 3.2) on the teapot's
// body (16 patches, valid) and on the whole teapot (64 patches, invalid), on one thread and
// on all, with what was decided. Writes JSON; timings are measurements, never assertions.
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "certify/io/patch_file.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"
#include "reference/validate/validate.h"

namespace {

nlohmann::ordered_json run(const std::string& name, const std::string& path, unsigned threads) {
  const auto in = bzg::input_patches(bzg::read_patch_file(path));
  const std::vector<bzg::BezierTriangle> nets = bzg::patch_nets(in);
  const auto start = std::chrono::steady_clock::now();
  const bzg::Validation v =
      bzg::validate_patches(nets, bzg::build_patch_mesh(nets, bzg::LensPolicy::AllowLenses),
                            bzg::ValidationOptions{6, threads, nullptr});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t invalid = 0, inconclusive = 0;
  for (const bzg::InputProblem& p : v.problems) (p.verdict == bzg::Validity::Invalid ? invalid : inconclusive)++;
  return {{"name", name},
          {"patches", nets.size()},
          {"threads", threads},
          {"seconds", seconds},
          {"pairs_checked", v.pairs_checked},
          {"pairs_per_second", static_cast<double>(v.pairs_checked) / seconds},
          {"verdict", bzg::to_string(v.verdict)},
          {"problems_invalid", invalid},
          {"problems_inconclusive", inconclusive}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--out") out_path = argv[i + 1];
  const std::string fixtures = BZG_FIXTURES;
  const unsigned all = std::max(1u, std::thread::hardware_concurrency());
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (const unsigned threads : {1u, all}) {
    results.push_back(run("teapot_body", fixtures + "/teapot_body.bpt", threads));
    results.push_back(run("teapot", fixtures + "/teapot.bpt", threads));
    if (all == 1) break;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const nlohmann::ordered_json report = {
      {"suite", "validate"}, {"benchmarks", results}, {"peak_rss_mb", static_cast<double>(usage.ru_maxrss) / 1024}};
  if (out_path.empty())
    std::cout << report.dump(2) << '\n';
  else
    std::ofstream(out_path) << report.dump(2) << '\n';
  return 0;
}
