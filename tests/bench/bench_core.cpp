// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench` for the exact core: throughput of the 1:4 split (blossoming) at degrees 3
// and 6, and of reading the teapot into a patch mesh. Writes JSON; timings are measurements,
// never test assertions (DEVELOPERS.md, "Honest tests").
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

#include "certify/io/patch_file.h"
#include "reference/core/subdivision.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"

namespace {

using Clock = std::chrono::steady_clock;

// A fixed, non-trivial net of degree n: p_ij = (i/n, j/n, (i j + 1) / (n + 3)).
bzg::BezierTriangle sample_triangle(int n) {
  auto p = bzg::BezierTriangle::filled(n, bzg::Vec3{});
  bzg::for_each_triangle_index(n, [&](int i, int j) {
    p.at(i, j) = bzg::Vec3(bzg::rational(i, n), bzg::rational(j, n), bzg::rational(i * j + 1, n + 3));
  });
  return p;
}

template <class F>
nlohmann::ordered_json measure(const std::string& name, const std::string& unit, F&& f) {
  const auto start = Clock::now();
  long iterations = 0;
  double seconds = 0;
  do {
    f();
    ++iterations;
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
  } while (seconds < 0.5);
  return {{"name", name}, {"iterations", iterations}, {"seconds", seconds},
          {"per_second", iterations / seconds}, {"unit", unit}};
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_path;
  std::string teapot = std::string(BZG_FIXTURES) + "/teapot.bpt";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--out") out_path = argv[i + 1];
  }
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (int n : {3, 6}) {
    const bzg::SubPatch whole = bzg::whole_patch(0, sample_triangle(n));
    results.push_back(measure("split_1to4_degree_" + std::to_string(n), "splits/s",
                              [&] { (void)bzg::split_1to4(whole); }));
  }
  results.push_back(measure("read_teapot_patch_mesh", "reads/s", [&] {
    const auto in = bzg::input_patches(bzg::read_patch_file(teapot));
    std::vector<bzg::BezierTriangle> nets;
    for (const auto& p : in.patches) nets.push_back(p.net);
    (void)bzg::build_patch_mesh(nets, bzg::LensPolicy::AllowLenses);
  }));
  const nlohmann::ordered_json report = {{"suite", "core"}, {"benchmarks", results}};
  if (out_path.empty()) {
    std::cout << report.dump(2) << '\n';
  } else {
    std::ofstream(out_path) << report.dump(2) << '\n';
  }
  return 0;
}
