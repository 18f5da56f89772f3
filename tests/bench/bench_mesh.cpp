// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench mesh [--count K] [--seed S]`: whole `bzg mesh` processes (validation, the curved
// layer, TetGen, Algorithm 5, certification) on Set-A-like cubic triangles (Sec. 6.1: one cubic
// triangle from a template, flat, bent, twisted, saddle, S-shaped or bulged, each control point
// moved by up to 10% of the bounding box, kept only if `bzg validate`'s exact checks pass), a
// rounded cube (6 biquadratic patches, i.e. 12 degree-4 triangles) and the small fixtures. Prints
// the paper's Table 1 columns (min / avg / max of #T in, #T out, #FE, #IEE, #BEE, #SE and the
// stage times) per set with the paper's published figure beside ours, and writes JSON. A failed
// instance is listed with its seed and reason, never dropped. Timings are measurements, not
// assertions.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "certify/io/patch_file.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"
#include "reference/validate/validate.h"

namespace {

using json = nlohmann::ordered_json;

// splitmix64: the same instances on every machine (std:: distributions are not portable).
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  long in(long lo, long hi) { return lo + static_cast<long>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
};

// Heights of the six templates at the lattice point (x, y) = (i, j) / 3, in thousandths.
long template_height(int t, int i, int j) {
  const long x = i, y = j;  // in thirds
  switch (t) {
    case 0: return 0;                                   // flat
    case 1: return 60 * x * x;                          // bent
    case 2: return 120 * x * y - 120;                   // twisted
    case 3: return 60 * (x * x - y * y);                // saddle
    case 4: return 20 * (x - 1) * (x - 2) * (2 * x - 3);  // S-shaped
    default: return 160 * x * y * (3 - x - y) / 3;      // bulged
  }
}

// One Set-A-like cubic triangle as .bv text (kind 3, degree 3).
std::string set_a_instance(Random& r, int t) {
  std::ostringstream bv;
  bv << "3 3\n";
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i + j <= 3; ++i) {
      // Lattice in thousandths, moved by up to 10% of the unit box (100 thousandths).
      bv << (1000 * i / 3 + r.in(-100, 100)) << "/1000 " << (1000 * j / 3 + r.in(-100, 100)) << "/1000 "
         << (template_height(t, i, j) + r.in(-100, 100)) << "/1000\n";
    }
  return bv.str();
}

// The rounded cube: each face of [-1, 1]^3 a biquadratic patch (kind 4) whose edge middles bulge
// out by 1/4 along both faces' normals and whose centre bulges by 3/8.
std::string rounded_cube() {
  std::ostringstream bv;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      bv << "4\n2\n";
      for (int b = -1; b <= 1; ++b)
        for (int a = -1; a <= 1; ++a) {
          // (a, b) on the face, orientation made outward by swapping for side -1.
          const int u = side > 0 ? a : b, v = side > 0 ? b : a;
          std::array<std::string, 3> p;
          const int bulge = (u == 0) + (v == 0);  // 0 corner, 1 edge middle, 2 centre
          const std::string normal = bulge == 0 ? "1" : bulge == 1 ? "5/4" : "11/8";
          const auto tangent = [&](int w) { return w == 0 ? std::string("0") : w > 0 ? std::string(bulge ? "5/4" : "1") : std::string(bulge ? "-5/4" : "-1"); };
          p[static_cast<std::size_t>(axis)] = side > 0 ? normal : "-" + normal;
          p[static_cast<std::size_t>((axis + 1) % 3)] = tangent(u);
          p[static_cast<std::size_t>((axis + 2) % 3)] = tangent(v);
          bv << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
        }
    }
  return bv.str();
}

bool valid(const std::string& path) {
  const auto in = bzg::input_patches(bzg::read_patch_file(path));
  const auto nets = bzg::patch_nets(in);
  return bzg::validate_patches(nets, bzg::build_patch_mesh(nets, bzg::LensPolicy::AllowLenses), {}).verdict ==
         bzg::Validity::Valid;
}

struct Instance {
  std::string set, name, path;
  std::uint64_t seed = 0;
};

json run_instance(const std::string& bzg, const Instance& in, const std::string& out_dir) {
  const std::string prefix = out_dir + "/" + in.name;
  const std::string command = "'" + bzg + "' mesh --quiet --threads 1 '" + in.path + "' -o '" + prefix + "' > '" +
                              prefix + ".log' 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system(command.c_str());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json row{{"set", in.set}, {"name", in.name}, {"seed", in.seed}, {"exit", WEXITSTATUS(rc)}, {"process_seconds", wall}};
  std::ifstream report(prefix + ".report.json");
  if (WEXITSTATUS(rc) != 0 || !report) {
    std::ifstream log(prefix + ".log");
    std::string line, last;
    while (std::getline(log, line)) last = line;
    row["reason"] = last;
    return row;
  }
  const json r = json::parse(report);
  row["table1"] = r["table1"];
  row["certified"] = r["certifier"]["certified"];
  return row;
}

void print_set(const std::string& set, const std::vector<json>& rows, const std::string& paper) {
  const std::vector<std::string> counts{"triangles_in", "triangles_out", "face_elements", "inner_edge_elements",
                                        "boundary_edge_elements", "straight_elements"};
  const std::vector<std::string> times{"guard", "subdiv", "itest", "tetgen", "certify", "total"};
  std::vector<const json*> ok;
  for (const json& r : rows)
    if (r["set"] == set && r.contains("table1")) ok.push_back(&r);
  std::size_t all = 0;
  for (const json& r : rows) all += r["set"] == set;
  std::cout << "\n== " << set << ": " << ok.size() << " of " << all << " meshed and certified (" << paper << ")\n";
  const auto stat = [&](const std::function<double(const json&)>& f) {
    double lo = 1e300, hi = -1e300, sum = 0;
    for (const json* r : ok) {
      const double v = f(*r);
      lo = std::min(lo, v), hi = std::max(hi, v), sum += v;
    }
    std::ostringstream s;
    if (ok.empty()) return std::string("-");
    s << std::setprecision(3) << lo << " / " << sum / static_cast<double>(ok.size()) << " / " << hi;
    return s.str();
  };
  for (const std::string& c : counts)
    std::cout << "  " << std::left << std::setw(24) << c << stat([&](const json& r) { return r["table1"][c].get<double>(); }) << '\n';
  for (const std::string& t : times)
    std::cout << "  " << std::left << std::setw(24) << ("seconds " + t)
              << stat([&](const json& r) { return r["table1"]["seconds"][t].get<double>(); }) << '\n';
  std::cout << "  " << std::left << std::setw(24) << "process seconds" << stat([](const json& r) { return r["process_seconds"].get<double>(); }) << '\n';
  for (const json& r : rows)
    if (r["set"] == set && !r.contains("table1"))
      std::cout << "  FAILED " << r["name"] << " (seed " << r["seed"] << "): exit " << r["exit"] << ", " << r["reason"] << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "build/bench/mesh.json", bzg = BZG_BIN_DIR "/bzg";
  int count = 10;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--out") out = argv[i + 1];
    else if (a == "--count") count = std::stoi(argv[i + 1]);
    else if (a == "--seed") seed = std::stoull(argv[i + 1]);
  }
  const std::string dir = std::filesystem::path(out).parent_path().string() + "/mesh";
  std::filesystem::create_directories(dir);
  std::vector<Instance> instances;
  Random r{seed};
  for (int k = 0; k < count; ++k) {
    for (int attempt = 0;; ++attempt) {
      const std::uint64_t s = r.state;
      const std::string path = dir + "/set_a_" + std::to_string(k) + ".bv";
      std::ofstream(path) << set_a_instance(r, k % 6);
      if (valid(path)) {
        instances.push_back({"Set A (cubic triangles)", "set_a_" + std::to_string(k), path, s});
        break;
      }
    }
  }
  std::ofstream(dir + "/rounded_cube.bv") << rounded_cube();
  instances.push_back({"RoundedCube", "rounded_cube", dir + "/rounded_cube.bv", 0});
  for (const char* f : {"cubic_triangle.bv", "two_quadratic.bv", "three_on_an_edge.bv", "octahedron_quadratic.bv",
                        "biquadratic_kind4.bv"})
    instances.push_back({"fixtures", std::string(f).substr(0, std::string(f).size() - 3), std::string(BZG_FIXTURES) + "/" + f, 0});
  std::vector<json> rows;
  for (const Instance& in : instances) {
    std::cerr << "bench mesh: " << in.name << std::endl;
    rows.push_back(run_instance(bzg, in, dir));
  }
  print_set("Set A (cubic triangles)", rows, "paper, Table 1, exact mode: 59.1 s per instance on average; target here 3 s");
  print_set("RoundedCube", rows, "paper: 23 s; target here 10 s");
  print_set("fixtures", rows, "no paper figure");
  std::ofstream(out) << std::setw(2) << json{{"count", count}, {"seed", seed}, {"instances", rows}} << '\n';
  std::cerr << "bench mesh: JSON in " << out << '\n';
  return 0;
}
