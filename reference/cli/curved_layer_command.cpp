// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/curved_layer_command.h"

#include <iomanip>
#include <map>
#include <ostream>
#include <stdexcept>

#include "certify/io/exact_number.h"
#include "reference/cli/cli_input.h"
#include "reference/cli/layer_output.h"
#include "reference/cli/validation_gate.h"
#include "reference/elements/layer_loop.h"
#include "reference/guard/guardability.h"
#include "reference/patches/input_patches.h"

namespace bzg {

namespace {

std::string rotations_text(const std::array<bool, 3>& r) {
  std::string s;
  for (int i = 0; i < 3; ++i)
    if (r[static_cast<std::size_t>(i)]) s += (s.empty() ? "" : ", ") + std::to_string(i);
  return s.empty() ? "none" : s;
}

void print_progress(const LoopProgress& p, std::ostream& err) {
  err << "bzg curved-layer: round " << p.round << ", " << p.triangles << " triangles, queue " << p.queue << ", "
      << p.elements << " elements, " << p.overlapping_pairs << " overlapping pairs, " << std::fixed
      << std::setprecision(1) << p.seconds << " s" << std::defaultfloat << std::endl;
}

// The paper's Table 1 columns for the layer, and the loop's own counts.
void print_table(const LayerResult& r, std::ostream& out) {
  std::size_t inner = 0, boundary = 0;
  std::map<std::string, std::size_t> roles;
  for (const EdgeElement& e : r.layer.edge_elements) {
    ++roles[to_string(e.role)];
    (e.kind == ElementKind::InnerEdge ? inner : boundary) += 1;
  }
  const LoopStats& s = r.stats;
  const EdgeCounts edges = count_edges(r.mesh);
  out << "triangles in           " << s.triangles_in << '\n'
      << "triangles out          " << s.triangles_out << '\n'
      << "face elements          " << r.layer.face_elements.size() << " (both sides)\n"
      << "inner edge elements    " << inner << '\n'
      << "boundary edge elements " << boundary << '\n'
      << "edge elements by role  ";
  bool first = true;
  for (const auto& [role, n] : roles) {
    out << (first ? "" : ", ") << role << " " << n;
    first = false;
  }
  out << (roles.empty() ? "none" : "") << '\n'
      << "edges                  " << r.mesh.edges.size() << " (" << edges.boundary << " boundary, " << edges.manifold
      << " manifold, " << edges.non_manifold << " non-manifold)\n"
      << "subdivisions           ";
  for (std::size_t c = 0; c < kSubdivisionCauses; ++c)
    out << (c ? ", " : "") << to_string(static_cast<SubdivisionCause>(c)) << " " << s.subdivisions[c];
  out << " (1:4 splits with closure " << s.red_splits << ")\n"
      << "loop                   " << s.rounds << " rounds, " << s.edges_popped << " edges popped, "
      << s.disjointness_passes << " disjointness passes\n"
      << "seconds                guard " << s.seconds_guard << ", edges " << s.seconds_edges << ", subdiv "
      << s.seconds_subdiv << ", itest " << s.seconds_itest << '\n';
}

void print_missing(const LayerResult& r, const PatchFile& file, const InputPatches& in, std::ostream& out) {
  out << "not strongly guardable " << r.layer.not_strongly_guardable.size() << '\n';
  for (std::size_t t : r.layer.not_strongly_guardable) {
    const SubPatch& sub = r.triangles[t];
    out << "  triangle " << t << " of " << describe_patch(file, in, sub.parent) << ": orthogonally guardable in rotations "
        << rotations_text(orthogonally_guardable_rotations(sub.net)) << '\n';
  }
  out << "uncovered edges        " << r.layer.uncovered.size() << '\n';
  for (const UncoveredEdge& u : r.layer.uncovered) {
    const EdgeUse& use = r.mesh.edges[u.edge].uses.front();
    out << "  edge " << u.edge << " (local edge " << use.local_edge << " of triangle " << use.patch << " of "
        << describe_patch(file, in, r.triangles[use.patch].parent) << "): " << u.reason << '\n';
  }
  out << "overlapping pairs      " << r.overlaps.size() << " (Sec. 4.6, linear versions, exact)\n";
  for (const ElementOverlap& o : r.overlaps) out << "  elements " << o.first + 1 << " and " << o.second + 1 << '\n';
}

ExitCode limit_reached(const LayerResult& r, const CurvedLayerOptions& options, std::ostream& err) {
  err << "bzg curved-layer: " << options.input << ": "
      << (r.outcome == LoopOutcome::TimeLimit ? "--time-limit " + std::to_string(*options.time_limit) + " s"
                                              : "--max-triangles " + std::to_string(*options.max_triangles))
      << " reached in round " << r.last.round << " (" << r.last.triangles << " triangles, queue " << r.last.queue
      << ", " << r.last.elements << " elements); nothing written\n";
  return ExitCode::LimitReached;
}

}  // namespace

ExitCode run_curved_layer(const CurvedLayerOptions& options, std::ostream& out, std::ostream& err) {
  if (!output_prefix_writable(options.prefix, {options.prefix + ".bzg", options.prefix + ".msh"}, "curved-layer", err))
    return ExitCode::Usage;
  remove_layer_files(options.prefix);  // an old result must not pass for this run's
  const ParsedNumber mu = parse_exact_number(options.mu);
  if (!mu.ok || mu.value <= 0) {
    err << "bzg curved-layer: --mu must be a positive number, got '" << options.mu << "'\n";
    return ExitCode::Usage;
  }
  if (options.time_limit && !(*options.time_limit > 0)) {
    err << "bzg curved-layer: --time-limit must be a positive number of seconds\n";
    return ExitCode::Usage;
  }
  const auto input = read_input(options.input, "curved-layer", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  const std::vector<BezierTriangle> nets = patch_nets(in);
  PatchMesh patch_mesh;
  try {
    patch_mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
  } catch (const AdjacencyError& e) {
    err << "bzg curved-layer: " << options.input << ": " << e.what() << '\n';
    return ExitCode::CheckFailed;
  }
  if (!options.skip_validation)
    if (const auto stop = validation_gate(
            file, in, {"curved-layer", options.max_depth, options.threads, options.quiet}, out, err))
      return *stop;
  if (const auto stop = termination_gate(file, in, nets, patch_mesh, "curved-layer", err)) return *stop;
  LoopLimits limits;
  limits.max_triangles = options.max_triangles;
  if (options.time_limit) limits.time_limit = std::chrono::duration<double>(*options.time_limit);
  limits.subdivide = !options.no_subdivision;
  ProgressCallback progress;
  if (!options.quiet) progress = [&err](const LoopProgress& p) { print_progress(p, err); };
  const LayerResult r = curved_layer_loop(nets, FaceElementOptions{mu.value, input_length_unit(nets)}, limits, progress);
  if (progress) progress(r.last);  // the last line, also for a loop shorter than a second
  if (r.outcome == LoopOutcome::TriangleLimit || r.outcome == LoopOutcome::TimeLimit)
    return limit_reached(r, options, err);
  const bool empty = r.layer.face_elements.empty() && r.layer.edge_elements.empty();
  if (!empty) {
    try {
      write_layer_files(options.prefix, r.layer, in.degree);
    } catch (const std::runtime_error& e) {
      err << "bzg curved-layer: " << e.what() << '\n';
      return ExitCode::Usage;
    }
  }
  out << "patches                " << in.patches.size() << " of degree " << in.degree << '\n'
      << "input                  "
      << (options.skip_validation ? "not validated (--skip-validation)" : "valid (Sec. 3.2, bzg validate)") << '\n'
      << "layer                  " << to_string(r.outcome)
      << (options.no_subdivision ? " (--no-subdivision: the input as it stands)" : " (Algorithm 1's loop)") << '\n';
  print_table(r, out);
  print_missing(r, file, in, out);
  out << "written                "
      << (empty ? std::string("nothing")
                : options.prefix + ".bzg (exact) and " + options.prefix + ".msh (nodes rounded to doubles); bzg-certify them")
      << '\n';
  // --no-subdivision writes what stands; a layer that is not complete fails the check.
  return r.outcome == LoopOutcome::Complete ? ExitCode::Success : ExitCode::CheckFailed;
}

}  // namespace bzg
