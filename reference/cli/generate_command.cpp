// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/generate_command.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <system_error>

#include "certify/io/input_error.h"
#include "reference/cli/generate_sets.h"

namespace bzg {

namespace fs = std::filesystem;

const char* generate_kinds() {
  return "set-a, set-b, set-c, set-d, model NAME (rounded-cube, roof, torus, interface), "
         "invalid-irregular, invalid-crossing, invalid-touching, invalid-zero-angle, "
         "invalid-self-intersecting, invalid-partial-edge, invalid-text";
}

namespace {

std::string file_name(const GenerateOptions& o, int k) {
  std::string index = std::to_string(k);
  while (index.size() < 4) index = "0" + index;
  return (o.kind == "model" ? o.model : o.kind) + "_" + index + ".bv";
}

nlohmann::ordered_json entry_json(const std::string& file, const GeneratedInstance& g) {
  nlohmann::ordered_json e{{"file", file},         {"intended", g.intended},
                           {"reason", g.reason},   {"validator", g.validator},
                           {"patches", g.patches}, {"attempts", g.attempts}};
  if (!g.expected_message.empty()) e["expected_message"] = g.expected_message;
  return e;
}

bool write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f.flush());
}

// Removes what this run wrote (an incomplete set must not look like a result).
void remove_written(const std::vector<fs::path>& written) {
  std::error_code ec;
  for (const fs::path& p : written) fs::remove(p, ec);
}

}  // namespace

ExitCode run_generate(const GenerateOptions& o, std::ostream& out, std::ostream& err) {
  const auto kind = parse_generate_kind(o.kind, o.model);
  if (!kind) {
    err << "bzg generate: unknown kind '" << o.kind << (o.kind == "model" ? " " + o.model : "")
        << "' (kinds: " << generate_kinds() << ")\n";
    return ExitCode::Usage;
  }
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output)) {
    err << "bzg generate: " << o.output << ": cannot create the directory"
        << (ec ? ": " + ec.message() : std::string()) << '\n';
    return ExitCode::Usage;
  }
  // A manifest of an earlier run would describe files this run overwrites: only a finished
  // run leaves one.
  const fs::path manifest_path = fs::path(o.output) / "manifest.json";
  fs::remove(manifest_path, ec);
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  std::vector<fs::path> written;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < o.count; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const GeneratedInstance g =
        generate_instance(*kind, o.seed, static_cast<std::uint64_t>(k), o.threads);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!g.made) {
      remove_written(written);
      err << "bzg generate: instance " << k << " of " << o.kind << " (seed " << o.seed << "): no "
          << g.intended << " instance in " << g.attempts << " attempts (" << g.reason
          << "); nothing written\n";
      return ExitCode::CheckFailed;
    }
    const std::string name = file_name(o, k);
    if (!write_file(fs::path(o.output) / name, g.text)) {
      remove_written(written);
      err << "bzg generate: " << (fs::path(o.output) / name).string() << ": cannot write\n";
      return ExitCode::Usage;
    }
    written.push_back(fs::path(o.output) / name);
    files.push_back(entry_json(name, g));
    if (!o.quiet)
      err << "bzg generate: " << name << " (" << k + 1 << " of " << o.count << "): " << g.intended
          << ", " << g.patches << " patches, " << g.attempts << " attempts, " << seconds << " s"
          << std::endl;
  }
  const nlohmann::ordered_json manifest{{"generator", "bzg generate"},
                                        {"kind", o.kind == "model" ? "model " + o.model : o.kind},
                                        {"seed", o.seed},
                                        {"count", o.count},
                                        {"files", files}};
  if (!write_file(manifest_path,
                  manifest.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n")) {
    remove_written(written);
    err << "bzg generate: " << manifest_path.string() << ": cannot write\n";
    return ExitCode::Usage;
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << o.output << ": " << o.count << " files of " << manifest["kind"].get<std::string>()
      << ", seed " << o.seed << ", manifest.json\n";
  if (!o.quiet) err << "bzg generate: " << total << " s in all\n";
  return ExitCode::Success;
}

}  // namespace bzg
