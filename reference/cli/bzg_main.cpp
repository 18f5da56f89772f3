// SPDX-License-Identifier: AGPL-3.0-or-later
// The `bzg` command: info, validate, mesh, curved-layer, render, generate, check-mesher.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <new>
#include <thread>

#include "certify/io/exit_code.h"
#include "reference/cli/check_mesher_command.h"
#include "reference/cli/curved_layer_command.h"
#include "reference/cli/generate_command.h"
#include "reference/cli/info_command.h"
#include "reference/cli/mesh_command.h"
#include "reference/cli/validate_command.h"
#include "render/render_command.h"

namespace {

int parse_error(const CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
  std::cerr << "bzg: " << e.what() << " (see bzg --help)\n";
  return bzg::to_int(bzg::ExitCode::Usage);
}

// A clear one-line message for options that must be positive (CLI11's ranges print the
// largest double in full).
const CLI::Validator kPositive(
    [](std::string& value) -> std::string {
      try {
        std::size_t used = 0;
        const double v = std::stod(value, &used);
        if (used == value.size() && v > 0) return {};
      } catch (const std::exception&) {
      }
      return "must be a positive number, got '" + value + "'";
    },
    "POSITIVE");

unsigned default_threads() {
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bzg: curved tetrahedral meshing by 3D Bezier Guarding (exact rationals)"};
  app.set_version_flag("--version", std::string("bzg ") + BZG_VERSION);
  app.require_subcommand(1);

  bzg::InfoOptions info;
  CLI::App* info_cmd = app.add_subcommand(
      "info", "Patches, degree, boundary/manifold/non-manifold edges, Euler characteristic");
  info_cmd->add_option("INPUT", info.input, "patch file (.bv BezierView, .bpt Newell)")->required();
  info_cmd->add_flag("--json", info.json, "print a JSON report instead of text");
  info_cmd->add_flag("--allow-lens", info.allow_lenses,
                     "accept two different edges between the same two corners (default: error)");

  bzg::CurvedLayerOptions layer;
  CLI::App* layer_cmd = app.add_subcommand(
      "curved-layer",
      "Algorithm 1's loop: the whole curved layer (face and edge elements), as PREFIX.bzg and PREFIX.msh");
  layer_cmd->add_option("INPUT", layer.input, "patch file (.bv, .bpt)")->required();
  layer_cmd->add_option("-o,--output", layer.prefix, "output prefix: writes PREFIX.bzg and PREFIX.msh")
      ->required();
  layer_cmd->add_option("--mu", layer.mu, "tip height factor of Algorithm 2 (exact, e.g. 1/10)")
      ->capture_default_str();
  layer_cmd->add_option("--max-triangles", layer.max_triangles, "stop (exit 3) when the patch mesh grows beyond N")
      ->check(kPositive);
  layer_cmd->add_option("--time-limit", layer.time_limit, "stop (exit 3) after S seconds")
      ->check(kPositive);
  layer_cmd->add_flag("--no-subdivision", layer.no_subdivision,
                      "build what stands on the input as it is, and list what is missing");
  layer_cmd->add_flag("--skip-validation", layer.skip_validation,
                      "do not check Sec. 3.2 first (on invalid input the loop runs until a limit)");
  layer_cmd->add_option("--max-depth", layer.max_depth, "validation subdivision levels")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  layer.threads = default_threads();
  layer_cmd->add_option("--threads", layer.threads, "validation worker threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  layer_cmd->add_flag("-q,--quiet", layer.quiet, "no progress on stderr");

  bzg::ValidateOptions validate;
  CLI::App* validate_cmd = app.add_subcommand(
      "validate",
      "Check the input conditions of Sec. 3.2: no irregularity, intersection, degeneracy");
  validate_cmd->add_option("INPUT", validate.input, "patch file (.bv, .bpt)")->required();
  validate_cmd->add_flag("--json", validate.json, "print a JSON report instead of text");
  validate_cmd->add_option("--max-depth", validate.max_depth, "subdivision levels per check")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  validate.threads = default_threads();
  validate_cmd
      ->add_option("--threads", validate.threads,
                   "worker threads (the report does not depend on them)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  validate_cmd->add_flag("-q,--quiet", validate.quiet, "no progress on stderr");

  bzg::MeshOptions mesh;
  CLI::App* mesh_cmd = app.add_subcommand(
      "mesh", "Algorithm 1: validate (Sec. 3.2), the curved layer, TetGen and Algorithm 5 in a bounding box; certified");
  mesh_cmd->add_option("INPUT", mesh.input, "patch file (.bv, .bpt)")->required();
  mesh_cmd->add_option("-o,--output", mesh.prefix, "output prefix: PREFIX.bzg, PREFIX.msh, PREFIX.vtu, PREFIX.report.json")
      ->required();
  mesh_cmd->add_option("--mu", mesh.mu, "tip height factor of Algorithm 2 (exact, e.g. 1/10)")->capture_default_str();
  mesh_cmd->add_flag("--interior-only", mesh.interior_only, "mesh only the inside of a closed input (Fig. 1)");
  mesh_cmd->add_option("--bbox-margin", mesh.bbox_margin, "box margin, a fraction of the input's diagonal")
      ->check(kPositive)
      ->capture_default_str();
  mesh_cmd->add_option("--tetgen-switches", mesh.tetgen_switches, "TetGen's switches")->capture_default_str();
  mesh_cmd->add_option("--max-triangles", mesh.max_triangles, "stop (exit 3) when the patch mesh grows beyond N")
      ->check(kPositive);
  mesh_cmd->add_option("--time-limit", mesh.time_limit, "stop (exit 3) after S seconds of the loop")
      ->check(kPositive);
  mesh_cmd->add_flag("!--no-certify", mesh.certify, "do not certify (the report says not-checked)");
  mesh_cmd->add_flag(
      "--skip-validation", mesh.skip_validation,
      "do not check Sec. 3.2 first (experts: on invalid input the algorithm runs until a limit)");
  mesh_cmd->add_option("--max-depth", mesh.max_depth, "validation subdivision levels")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  mesh.threads = default_threads();
  mesh_cmd->add_option("--threads", mesh.threads, "validation and certification worker threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  mesh_cmd->add_flag("-q,--quiet", mesh.quiet, "no progress on stderr");

  bzg::GenerateOptions generate;
  CLI::App* generate_cmd = app.add_subcommand(
      "generate",
      "Write random and modelled inputs (Sec. 6.1) and invalid ones as exact .bv files "
      "plus manifest.json; the same seed gives the same bytes");
  generate_cmd
      ->add_option("KIND", generate.kind, std::string("what to make: ") + bzg::generate_kinds())
      ->required();
  generate_cmd->add_option("NAME", generate.model, "the model, for KIND model");
  generate_cmd->add_option("--count", generate.count, "how many files")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  generate_cmd->add_option("--seed", generate.seed, "seed of the SplitMix64 stream")
      ->capture_default_str();
  generate_cmd->add_option("-o,--output", generate.output, "output directory (made if missing)")
      ->required();
  generate.threads = default_threads();
  generate_cmd
      ->add_option("--threads", generate.threads,
                   "validation worker threads (the files do not depend on them)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  generate_cmd->add_flag("-q,--quiet", generate.quiet, "no progress on stderr");

  bzg::CheckMesherOptions check;
  CLI::App* check_cmd = app.add_subcommand(
      "check-mesher",
      "Cross-check another mesher: generated inputs (as bzg generate), its outputs certified "
      "exactly; invalid inputs must be refused");
  check_cmd
      ->add_option("--command", check.command,
                   "the mesher, run by /bin/sh: {input} is the .bv, {output} the file to write "
                   "(or {output_prefix}: it writes PREFIX.bzg or PREFIX.msh); the placeholders "
                   "become single-quoted paths")
      ->required();
  check_cmd
      ->add_option("--set", check.set,
                   "inputs: a, b, c, d (Sec. 6.1) or invalid (every invalid-* kind)")
      ->capture_default_str();
  check_cmd->add_option("--count", check.count, "instances (of each kind, for invalid)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  check_cmd->add_option("--seed", check.seed, "seed of the generator (as bzg generate --seed)")
      ->capture_default_str();
  check_cmd->add_option("--timeout", check.timeout, "wall-clock seconds per run; then it is killed")
      ->check(kPositive)
      ->capture_default_str();
  check_cmd->add_option("--format", check.format, "what {output} is: bzg (exact) or msh")
      ->capture_default_str();
  check_cmd->add_option("--report", check.report, "write the JSON report to this file");
  check_cmd->add_option("--keep", check.keep, "keep inputs, outputs and logs in this directory");
  check.threads = default_threads();
  check_cmd->add_option("--threads", check.threads, "generator and certifier worker threads")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  check_cmd->add_flag("-q,--quiet", check.quiet, "no progress on stderr");

  bzg::render::RenderOptions render;
  CLI::App* render_cmd = bzg::render::add_render_command(app, render);

  const auto is_command = [&](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      if (sub->get_name() == name) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::cerr
        << "bzg: unknown command '" << argv[1]
        << "' (commands: info, validate, mesh, curved-layer, render, generate, check-mesher; see bzg --help)\n";
    return bzg::to_int(bzg::ExitCode::Usage);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return parse_error(app, e);
  }
  try {
    if (info_cmd->parsed()) return bzg::to_int(bzg::run_info(info, std::cout, std::cerr));
    if (validate_cmd->parsed())
      return bzg::to_int(bzg::run_validate(validate, std::cout, std::cerr));
    if (layer_cmd->parsed()) return bzg::to_int(bzg::run_curved_layer(layer, std::cout, std::cerr));
    if (mesh_cmd->parsed()) return bzg::to_int(bzg::run_mesh(mesh, std::cout, std::cerr));
    if (generate_cmd->parsed())
      return bzg::to_int(bzg::run_generate(generate, std::cout, std::cerr));
    if (check_cmd->parsed())
      return bzg::to_int(bzg::run_check_mesher(check, std::cout, std::cerr));
    if (render_cmd->parsed())
      return bzg::to_int(bzg::render::run_render(render, argc, argv, std::cout, std::cerr));
  } catch (const std::bad_alloc&) {
    std::cerr << "bzg: out of memory\n";
    return bzg::to_int(bzg::ExitCode::LimitReached);
  }
  return bzg::to_int(bzg::ExitCode::Usage);
}
