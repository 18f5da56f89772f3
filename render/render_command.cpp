// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/render_command.h"

#include <gmsh.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <ostream>

#include "certify/io/input_error.h"
#include "certify/io/msh_gmsh.h"
#include "render/draw.h"
#include "render/failure_report.h"
#include "render/headless.h"
#include "render/scene.h"

namespace bzg::render {

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

bool ends_with_png(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0;
}

std::string summary(const Scene& scene, const RenderOptions& options, const RenderSettings& s) {
  std::string text = options.output + ": " + std::to_string(s.size.width) + "x" +
                     std::to_string(s.size.height) + ",";
  const char* sep = " ";
  for (std::size_t k = 0; k < kRenderKinds; ++k) {
    if (scene.drawn[k] == 0) continue;
    text += sep + std::to_string(scene.drawn[k]) + " " + kind_label(static_cast<RenderKind>(k));
    sep = ", ";
  }
  if (scene.left_out > 0) text += ", " + std::to_string(scene.left_out) + " left out by --kinds";
  if (scene.beyond_slice > 0)
    text += ", " + std::to_string(scene.beyond_slice) + " beyond the slice";
  return text + "\n";
}

// Opens the mesh and sorts its elements; nullopt after a one-line error.
std::optional<Scene> read_scene(const RenderOptions& options, const RenderSettings& settings,
                                const std::set<std::size_t>& failures, std::ostream& err) {
  try {
    gmsh::open(options.input);
  } catch (const std::string& message) {
    err << "bzg render: " << options.input << ": Gmsh could not read it: " << one_line(message)
        << '\n';
    return std::nullopt;
  }
  Scene scene = classify_current_model(settings.kinds, failures);
  if (settings.slice) drop_beyond_slice(scene, *settings.slice);
  if (scene.volume_elements() == 0) {
    err << "bzg render: " << options.input << ": no volume elements to draw\n";
    return std::nullopt;
  }
  if (scene.volume_elements() == scene.left_out + scene.beyond_slice) {
    err << "bzg render: " << options.input << ": nothing to draw: no elements of the kinds '"
        << options.kinds << "'" << (settings.slice ? " on the near side of the slice" : "") << '\n';
    return std::nullopt;
  }
  if (!scene.failures_missing.empty()) {
    err << "bzg render: " << options.highlight_failures << " names "
        << scene.failures_missing.size() << " elements that " << options.input
        << " does not have (e.g. " << *scene.failures_missing.begin()
        << "): a report of another mesh?\n";
    return std::nullopt;
  }
  return scene;
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "render", "A PNG of a curved mesh: shrunk elements coloured by kind, as in the paper");
  cmd->add_option("MESH", o.input, "Gmsh .msh file")->required();
  cmd->add_option("-o,--output", o.output, "the picture, FILE.png")->required();
  cmd->add_option("--shrink", o.shrink, "element size about its barycentre, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--kinds", o.kinds,
                  "kinds to draw: face, inner-edge, boundary-edge, straight, other")
      ->capture_default_str();
  cmd->add_option("--slice", o.slice, "AXIS=VALUE: keep the elements on the side AXIS <= VALUE");
  cmd->add_option("--view", o.view, "azimuth,elevation in degrees")->capture_default_str();
  cmd->add_option("--size", o.size, "WxH pixels")->capture_default_str();
  cmd->add_option("--highlight-failures", o.highlight_failures,
                  "bzg-certify --report JSON: draw the elements it names in yellow");
  return cmd;
}

namespace {

// The mesh, the output directory and the report, checked before any display starts; false
// after a one-line error.
bool check_files(const RenderOptions& options, std::set<std::size_t>& failures, std::ostream& err) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.input, ec)) {
    err << "bzg render: " << options.input << ": "
        << (std::filesystem::exists(options.input, ec) ? "not a regular file"
                                                       : "cannot open: No such file")
        << '\n';
    return false;
  }
  const std::filesystem::path parent = std::filesystem::absolute(options.output, ec).parent_path();
  if (!std::filesystem::is_directory(parent, ec) || access(parent.c_str(), W_OK) != 0) {
    err << "bzg render: cannot write " << options.output << ": " << parent.string()
        << " is not a writable directory\n";
    return false;
  }
  try {
    if (!options.highlight_failures.empty())
      failures = reported_elements(options.highlight_failures);
  } catch (const InputError& e) {
    err << "bzg render: " << e.what() << '\n';
    return false;
  }
  return true;
}

}  // namespace

ExitCode run_render(const RenderOptions& options, int argc, char** argv, std::ostream& out,
                    std::ostream& err) {
  std::string error;
  const auto settings = check_options(options, error);
  if (!settings || !ends_with_png(options.output)) {
    err << "bzg render: "
        << (settings ? "-o must name a .png file, got '" + options.output + "'" : error) << '\n';
    return ExitCode::Usage;
  }
  std::set<std::size_t> failures;
  if (!check_files(options, failures, err)) return ExitCode::Usage;
  const std::string no_display = ensure_display(argc, argv, settings->size);
  if (!no_display.empty()) {
    err << "bzg render: " << no_display << '\n';
    return ExitCode::Usage;
  }
  GmshSession session;
  const auto scene = read_scene(options, *settings, failures, err);
  if (!scene) return ExitCode::Usage;
  // Drawn beside the output and renamed: a failed render leaves no file that looks like one.
  std::error_code ec;
  const std::string partial = options.output + ".partial.png";
  try {
    const Bounds box = load_scene(*scene);
    draw_png(*settings, box, partial);
    std::filesystem::rename(partial, options.output);
  } catch (const std::string& message) {
    std::filesystem::remove(partial, ec);
    err << "bzg render: Gmsh could not draw " << options.output << ": " << one_line(message)
        << '\n';
    return ExitCode::Usage;
  } catch (const std::exception& e) {
    std::filesystem::remove(partial, ec);
    err << "bzg render: " << one_line(e.what()) << '\n';
    return ExitCode::Usage;
  }
  out << summary(*scene, options, *settings);
  return ExitCode::Success;
}

}  // namespace bzg::render
