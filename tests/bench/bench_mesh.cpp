// SPDX-License-Identifier: AGPL-3.0-or-later
// `./run bench mesh [--set A|B|C|D|models|fixtures|teapot] [--count K] [--seed S]`: whole `bzg mesh`
// processes (validation, the curved layer, TetGen, Algorithm 5, certification) on the inputs of
// Sec. 6.1 as `bzg generate` makes them (Set A: one cubic triangle from the six Fig. 12
// templates; B, C: 10 and 100 of them; D: a closed mesh of about 1,000 triangles; the models
// rounded-cube, roof, torus and interface), on the small fixtures and on the teapot body. Without
// --set: Set A, the models, the fixtures and the teapot body. Prints the paper's Table 1 columns (min / avg / max of #T in, #T
// out, #FE, #IEE, #BEE, #SE and the stage times, with the success rate) per set with the
// paper's published figure beside ours, and writes JSON. A failed instance is listed with its
// seed and reason, never dropped. Timings are measurements, not assertions.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using json = nlohmann::ordered_json;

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
  // The meshes themselves are not kept (the teapot body's exact .bzg alone is over a gigabyte);
  // the report and the log stay.
  for (const char* ext : {".bzg", ".msh", ".vtu"}) std::filesystem::remove(prefix + ext);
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

// Runs `bzg generate KIND [NAME] --count K --seed S -o DIR` and lists the files its manifest
// names as instances of `set`.
std::vector<Instance> generated(const std::string& bzg, const std::string& kind, int count, std::uint64_t seed,
                                const std::string& dir, const std::string& set) {
  std::filesystem::remove_all(dir);
  const std::string command = "'" + bzg + "' generate " + kind + " --count " + std::to_string(count) + " --seed " +
                              std::to_string(seed) + " -o '" + dir + "' --quiet > /dev/null";
  std::vector<Instance> out;
  if (std::system(command.c_str()) != 0) {
    std::cerr << "bench mesh: `bzg generate " << kind << "` failed\n";
    return out;
  }
  const json manifest = json::parse(std::ifstream(dir + "/manifest.json"));
  for (const json& f : manifest["files"]) {
    const std::string file = f["file"].get<std::string>();
    out.push_back({set, file.substr(0, file.size() - 3), dir + "/" + file, seed});
  }
  return out;
}

struct SetSpec {
  std::string option, name, kind, paper;
};

// The sets of Sec. 6.1 (made by `bzg generate`) and the paper's figures beside them (Table 1).
const std::vector<SetSpec>& set_specs() {
  static const std::vector<SetSpec> specs{
      {"A", "Set A (cubic triangles)", "set-a", "paper, Table 1, exact mode: 59.1 s per instance on average; target here 3 s"},
      {"B", "Set B (10 cubic triangles)", "set-b", "paper, Table 1"},
      {"C", "Set C (100 cubic triangles)", "set-c", "paper, Table 1"},
      {"D", "Set D (closed, ~1,000 triangles)", "set-d", "paper: 489 s on average; target here 25 s"},
  };
  return specs;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = "build/bench/mesh.json", bzg = BZG_BIN_DIR "/bzg", which = "default";
  int count = 10;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--out") out = argv[i + 1];
    else if (a == "--count") count = std::stoi(argv[i + 1]);
    else if (a == "--seed") seed = std::stoull(argv[i + 1]);
    else if (a == "--set") which = argv[i + 1];
  }
  const std::string dir = std::filesystem::path(out).parent_path().string() + "/mesh";
  std::filesystem::create_directories(dir);
  // default: Set A, the models, the fixtures and the teapot body; --set A|B|C|D|models|fixtures|teapot: that one.
  const auto wanted = [&](const std::string& option) {
    return which == option ||
           (which == "default" && (option == "A" || option == "models" || option == "fixtures" || option == "teapot"));
  };
  std::vector<Instance> instances;
  std::vector<std::pair<std::string, std::string>> printed;  // set name, paper figure
  for (const SetSpec& spec : set_specs()) {
    if (!wanted(spec.option)) continue;
    for (const Instance& in : generated(bzg, spec.kind, count, seed, dir + "/" + spec.kind, spec.name))
      instances.push_back(in);
    printed.emplace_back(spec.name, spec.paper);
  }
  if (wanted("models")) {
    for (const char* model : {"rounded-cube", "roof", "torus", "interface"})
      for (const Instance& in : generated(bzg, std::string("model ") + model, 1, seed, dir + "/" + model, model))
        instances.push_back(in);
    printed.emplace_back("rounded-cube", "paper's RoundedCube: 23 s; target here 10 s");
    for (const char* model : {"roof", "torus", "interface"}) printed.emplace_back(model, "no paper figure");
  }
  if (wanted("fixtures")) {
    for (const char* f : {"cubic_triangle.bv", "two_quadratic.bv", "three_on_an_edge.bv", "octahedron_quadratic.bv",
                          "biquadratic_kind4.bv"})
      instances.push_back({"fixtures", std::string(f).substr(0, std::string(f).size() - 3),
                           std::string(BZG_FIXTURES) + "/" + f, 0});
    printed.emplace_back("fixtures", "no paper figure");
  }
  if (wanted("teapot")) {
    instances.push_back({"teapot", "teapot_body", std::string(BZG_FIXTURES) + "/teapot_body.bpt", 0});
    printed.emplace_back("teapot", "no paper figure (the paper's teapot is the whole, invalid model)");
  }
  if (instances.empty()) {
    std::cerr << "bench mesh: --set must be A, B, C, D, models, fixtures or teapot\n";
    return 2;
  }
  std::vector<json> rows;
  for (const Instance& in : instances) {
    std::cerr << "bench mesh: " << in.set << ": " << in.name << std::endl;
    rows.push_back(run_instance(bzg, in, dir));
  }
  for (const auto& [name, paper] : printed) print_set(name, rows, paper);
  std::ofstream(out) << std::setw(2) << json{{"set", which}, {"count", count}, {"seed", seed}, {"instances", rows}}
                     << '\n';
  std::cerr << "bench mesh: JSON in " << out << '\n';
  return 0;
}
