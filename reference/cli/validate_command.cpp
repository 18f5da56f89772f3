// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/validate_command.h"

#include <nlohmann/json.hpp>

#include <ostream>

#include "reference/cli/cli_input.h"
#include "reference/patches/input_patches.h"
#include "reference/validate/validate.h"

namespace bzg {

namespace {

std::string patches_text(const PatchFile& file, const InputPatches& in, const InputProblem& p) {
  std::string s;
  for (std::size_t i : p.patches) s += (s.empty() ? "" : " and ") + describe_patch(file, in, i);
  return s;
}

// Exact numbers as strings ("1/3"), as in the exact mesh format.
nlohmann::ordered_json param_json(const ParamPoint& x) {
  return nlohmann::ordered_json::array({x.u.get_str(), x.v.get_str()});
}

nlohmann::ordered_json witness_json(const ProblemWitness& w) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (w.point) {
    out["point"] = {w.point->x.get_str(), w.point->y.get_str(), w.point->z.get_str()};
    out["exact"] = w.exact;
  }
  if (!w.parameters.empty()) {
    out["parameters"] = nlohmann::ordered_json::array();
    for (const ParamPoint& x : w.parameters) out["parameters"].push_back(param_json(x));
  }
  if (!w.pieces.empty()) {
    out["pieces"] = nlohmann::ordered_json::array();
    for (const ParamTriangle& t : w.pieces)
      out["pieces"].push_back(
          nlohmann::ordered_json::array({param_json(t[0]), param_json(t[1]), param_json(t[2])}));
  }
  return out;
}

}  // namespace

ExitCode run_validate(const ValidateOptions& options, std::ostream& out, std::ostream& err) {
  const auto input = read_input(options.input, "validate", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  const Validation v =
      validate_input(in, options.max_depth, options.threads, options.quiet, "validate", err);
  if (options.json) {
    nlohmann::ordered_json problems = nlohmann::ordered_json::array();
    for (const InputProblem& p : v.problems)
      problems.push_back({{"check", to_string(p.check)},
                          {"verdict", to_string(p.verdict)},
                          {"patches", p.patches},
                          {"description", patches_text(file, in, p)},
                          {"location", p.location},
                          {"witness", witness_json(p.witness)}});
    out << nlohmann::ordered_json{{"input", file.path},
                                  {"patches", in.patches.size()},
                                  {"verdict", to_string(v.verdict)},
                                  {"pairs_checked", v.pairs_checked},
                                  {"pairs_skipped", v.pairs_skipped},
                                  {"patches_self_checked", v.patches_self_checked},
                                  {"problems", problems}}
               .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
        << '\n';
  } else {
    write_validation_text(file, in, v, out);
  }
  return exit_code(v.verdict);
}

void write_validation_text(const PatchFile& file, const InputPatches& in, const Validation& v,
                           std::ostream& out) {
  for (const InputProblem& p : v.problems)
    out << file.path << ": " << to_string(p.check) << " (" << to_string(p.verdict)
        << "): " << patches_text(file, in, p) << ": " << p.location << '\n';
  std::size_t undecided = 0;
  for (const InputProblem& p : v.problems) undecided += p.verdict == Validity::Inconclusive ? 1 : 0;
  out << file.path << ": " << to_string(v.verdict) << ": " << in.patches.size() << " patches, "
      << v.problems.size() << " problems";
  if (undecided > 0 && undecided < v.problems.size())
    out << " (" << v.problems.size() - undecided << " proven, " << undecided << " inconclusive)";
  out << ", " << v.pairs_checked << " pairs checked for intersections, " << v.patches_self_checked
      << " patches against themselves";
  if (v.pairs_skipped > 0)
    out << ", " << v.pairs_skipped << " pairs with an irregular patch not checked";
  out << '\n';
}

Validation validate_input(const InputPatches& in, int max_depth, unsigned threads, bool quiet,
                          const std::string& command, std::ostream& err) {
  const std::vector<BezierTriangle> nets = patch_nets(in);
  ValidationOptions options{max_depth, threads, nullptr};
  if (!quiet)
    options.progress = [&err, command](std::size_t done, std::size_t total) {
      err << "bzg " << command << ": " << done << " of " << total << " pairs checked" << std::endl;
    };
  return validate_patches(nets, build_patch_mesh(nets, LensPolicy::AllowLenses), options);
}

ExitCode exit_code(Validity v) {
  switch (v) {
    case Validity::Valid:
      return ExitCode::Success;
    case Validity::Invalid:
      return ExitCode::CheckFailed;
    case Validity::Inconclusive:
      return ExitCode::LimitReached;
  }
  return ExitCode::LimitReached;
}

}  // namespace bzg
