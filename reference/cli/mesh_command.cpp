// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_command.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "certify/bernstein/jacobian.h"
#include "certify/io/exact_number.h"
#include "certify/io/msh_writer.h"
#include "reference/cli/cli_input.h"
#include "reference/cli/layer_output.h"
#include "reference/cli/mesh_certificate.h"
#include "reference/cli/mesh_output.h"
#include "reference/cli/validation_gate.h"

namespace bzg {

namespace {

using json = nlohmann::ordered_json;

struct Counts {
  std::size_t inner = 0, boundary = 0;
};

Counts edge_counts(const CurvedLayer& layer) {
  Counts c;
  for (const EdgeElement& e : layer.edge_elements) (e.kind == ElementKind::InnerEdge ? c.inner : c.boundary) += 1;
  return c;
}

json table1(const VolumeMesh& m, double certify_seconds, double total) {
  const LoopStats& s = m.layer.stats;
  const Counts c = edge_counts(m.mesh_layer);
  return json{{"triangles_in", s.triangles_in},
              {"triangles_out", s.triangles_out},
              {"face_elements", m.mesh_layer.face_elements.size()},
              {"inner_edge_elements", c.inner},
              {"boundary_edge_elements", c.boundary},
              {"straight_elements", m.straight.nets.size()},
              {"subdivisions",
               {{"not_strongly_guardable", s.subdivisions[0]}, {"uncoverable", s.subdivisions[1]}, {"overlap", s.subdivisions[2]}}},
              {"straight",
               {{"tetgen_tetrahedra", m.domain.tets.size()},
                {"steiner_points", m.domain.steiner_points},
                {"facet_splits_2_6", m.straight.facet_splits},
                {"element_splits_1_4", m.straight.element_splits},
                {"restricted", m.straight.restricted},
                {"lemma7_base_not_guardable", m.straight.lemma7_unproven}}},
              {"seconds",
               {{"guard", s.seconds_guard},
                {"edges", s.seconds_edges},
                {"subdiv", s.seconds_subdiv},
                {"itest", s.seconds_itest},
                {"tetgen", m.seconds_tetgen + m.seconds_straight},
                {"certify", certify_seconds},
                {"total", total}}}};
}

json certificate_json(const MeshCertificate& c, const RoundedCertificate& r, bool certified_run) {
  if (!certified_run) return json{{"certified", "not-checked (--no-certify)"}};
  return json{{"certified", c.certified()},
              {"elements", c.elements},
              {"regular", c.regular},
              {"irregular", c.irregular},
              {"inconclusive", c.inconclusive},
              {"facet_failures", c.facet_failures},
              {"overlapping_pairs", c.overlapping_pairs},
              {"injectivity", c.injectivity},
              {"conformance", c.conformance},
              {"problems", c.problems},
              {"rounded_msh", {{"elements", r.elements}, {"regular", r.regular}, {"not_regular_tags", r.not_regular}}}};
}

void print_row(const json& t, std::ostream& out) {
  out << "triangles in / out     " << t["triangles_in"] << " / " << t["triangles_out"] << '\n'
      << "elements               " << t["face_elements"] << " face, " << t["inner_edge_elements"] << " inner edge, "
      << t["boundary_edge_elements"] << " boundary edge, " << t["straight_elements"] << " straight\n"
      << "subdivisions           " << t["subdivisions"].dump() << '\n'
      << "straight part          " << t["straight"].dump() << '\n'
      << "seconds                " << t["seconds"].dump() << '\n';
}

// TetGen gets the box in doubles: far below the input's diagonal its corners round onto the
// layer's points, far above it TetGen's predicates leave their range (both crash TetGen).
constexpr double kMinBoxMargin = 0x1p-30, kMaxBoxMargin = 0x1p30;

// The degrees the outputs and the certificate support, checked before the work: Gmsh's own
// list of tetrahedron orders (asked, not assumed), and the certifier's highest degree.
std::optional<std::string> unsupported_degree(int degree, bool certify) {
  try {
    (void)gmsh_tetrahedron_lattice(degree);
  } catch (const std::invalid_argument&) {
    return "degree " + std::to_string(degree) + ": Gmsh has no tetrahedron of that order for the .msh";
  }
  if (certify && degree > certify::kMaxCertifyDegree)
    return "degree " + std::to_string(degree) + " is above the certifier's highest, " +
           std::to_string(certify::kMaxCertifyDegree) + " (--no-certify meshes it uncertified)";
  return std::nullopt;
}

}  // namespace

ExitCode run_mesh(const MeshOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const MeshPaths paths = mesh_paths(options.prefix);
  if (!output_prefix_writable(options.prefix, paths.all(), "mesh", err)) return ExitCode::Usage;
  remove_files(paths.all());  // an old result must not pass for this run's
  const ParsedNumber mu = parse_exact_number(options.mu);
  if (!mu.ok || mu.value <= 0) {
    err << "bzg mesh: --mu must be a positive number, got '" << options.mu << "'\n";
    return ExitCode::Usage;
  }
  if (!(options.bbox_margin >= kMinBoxMargin && options.bbox_margin <= kMaxBoxMargin)) {
    err << "bzg mesh: --bbox-margin must lie in [2^-30, 2^30] (a fraction of the input's diagonal), got "
        << options.bbox_margin << "\n";
    return ExitCode::Usage;
  }
  const auto input = read_input(options.input, "mesh", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  if (const auto refused = unsupported_degree(in.degree, options.certify)) {
    err << "bzg mesh: " << options.input << ": " << *refused << "; nothing written\n";
    return ExitCode::Usage;
  }
  const std::vector<BezierTriangle> nets = patch_nets(in);
  PatchMesh patch_mesh;
  try {
    patch_mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
    if (options.interior_only && !is_closed(patch_mesh)) {
      err << "bzg mesh: " << options.input << ": --interior-only needs a closed input, this one has "
          << count_edges(patch_mesh).boundary << " boundary edges; nothing written\n";
      return ExitCode::CheckFailed;
    }
  } catch (const AdjacencyError& e) {
    err << "bzg mesh: " << options.input << ": " << e.what() << '\n';
    return ExitCode::CheckFailed;
  }
  if (!options.skip_validation)
    if (const auto stop = validation_gate(file, in, {"mesh", options.max_depth, options.threads, options.quiet}, out, err))
      return *stop;
  if (const auto stop = termination_gate(file, in, nets, patch_mesh, "mesh", err)) return *stop;
  VolumeMeshOptions vo;
  vo.face = FaceElementOptions{mu.value, input_length_unit(nets)};
  vo.limits.max_triangles = options.max_triangles;
  if (options.time_limit) vo.limits.time_limit = std::chrono::duration<double>(*options.time_limit);
  vo.bbox_margin = options.bbox_margin;
  vo.interior_only = options.interior_only;
  vo.tetgen_switches = options.tetgen_switches;
  vo.threads = options.threads;
  const auto started = std::chrono::steady_clock::now();
  if (!options.quiet)
    vo.straight_progress = [&err, started](std::size_t done, std::size_t total) {
      err << "bzg mesh: straight elements (Algorithm 5), " << done << " of " << total << ", " << std::fixed
          << std::setprecision(1) << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
          << " s" << std::defaultfloat << std::endl;
    };
  ProgressCallback progress;
  if (!options.quiet)
    progress = [&err](const LoopProgress& p) {
      err << "bzg mesh: curved layer, round " << p.round << ", " << p.triangles << " triangles, queue " << p.queue << ", "
          << p.elements << " elements, " << std::fixed << std::setprecision(1) << p.seconds << " s" << std::defaultfloat
          << std::endl;
    };
  const VolumeMesh m = mesh_volume(nets, vo, progress);
  if (m.layer.outcome == LoopOutcome::TriangleLimit || m.layer.outcome == LoopOutcome::TimeLimit) {
    err << "bzg mesh: " << options.input << ": "
        << (m.layer.outcome == LoopOutcome::TimeLimit ? "--time-limit reached" : "--max-triangles reached")
        << " in the curved layer's round " << m.layer.last.round << " (" << m.layer.last.triangles
        << " triangles, queue " << m.layer.last.queue << "); nothing written\n";
    return ExitCode::LimitReached;
  }
  if (!m.problems.empty()) {
    constexpr std::size_t kShown = 10;
    for (std::size_t i = 0; i < m.problems.size() && i < kShown; ++i) out << "problem: " << m.problems[i] << '\n';
    if (m.problems.size() > kShown) out << "problem: ... and " << m.problems.size() - kShown << " more\n";
    err << "bzg mesh: " << options.input << ": " << m.problems.size()
        << " problems in the straight part (above); nothing written\n";
    return ExitCode::CheckFailed;
  }
  if (!options.quiet)
    err << "bzg mesh: " << m.straight.nets.size() << " straight elements; writing .bzg, .msh, .vtu" << std::endl;
  const std::string bzg_tmp = temporary_path(paths.bzg), msh_tmp = temporary_path(paths.msh),
                    vtu_tmp = temporary_path(paths.vtu), report_tmp = temporary_path(paths.report);
  const std::vector<std::string> temporaries{bzg_tmp, msh_tmp, vtu_tmp, report_tmp};
  MeshCertificate certificate;
  RoundedCertificate rounded;
  double certify_seconds = 0;
  try {
    // The exact file (mostly text conversion of large rationals) is written beside the .msh
    // and .vtu, on a thread of its own, when there are several; future::get rethrows its
    // exception here.
    const auto exact_file = [&] {
      ExactMesh e = exact_volume_mesh(m, in.degree);
      write_exact_mesh(bzg_tmp, e);
      return e;
    };
    std::future<ExactMesh> pending;
    if (options.threads > 1) pending = std::async(std::launch::async, exact_file);
    write_volume_msh(msh_tmp, m, in.degree, options.threads);
    write_volume_vtu(vtu_tmp, m, in.degree, options.threads);
    const ExactMesh exact = pending.valid() ? pending.get() : exact_file();
    if (options.certify) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!options.quiet)
        err << "bzg mesh: certifying the exact mesh (" << exact.elements.size()
            << " elements: regularity, facets, overlaps, injectivity, conformance)" << std::endl;
      certificate = certify_exact_mesh(exact, file, options.threads);
      if (!options.quiet) err << "bzg mesh: certifying the rounded .msh (regularity, Sec. 7.1)" << std::endl;
      rounded = certify_rounded_msh(msh_tmp, options.threads);
      certify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  } catch (const std::exception& e) {
    remove_files(temporaries);
    err << "bzg mesh: " << e.what() << '\n';
    return ExitCode::Usage;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const json row = table1(m, certify_seconds, total);
  out << "input                  " << in.patches.size() << " patches of degree " << in.degree << ", "
      << (options.skip_validation ? "not validated (--skip-validation)" : "valid (Sec. 3.2)") << '\n'
      << "domain                 "
      << (options.interior_only ? "the inside of the closed input (--interior-only)" : "a box around the input") << '\n';
  print_row(row, out);
  if (options.certify) {
    out << "certificate            "
        << (certificate.certified() ? "CERTIFIED: every element regular, facets conform, no overlaps, injective, conforming to the input (exact)"
                                    : "NOT CERTIFIED: " + std::to_string(certificate.elements - certificate.regular) +
                                          " elements not regular, " + std::to_string(certificate.facet_failures) +
                                          " facet failures, " + std::to_string(certificate.overlapping_pairs) +
                                          " overlapping pairs, injectivity " + certificate.injectivity + ", conformance " +
                                          certificate.conformance)
        << '\n'
        << "rounded .msh           " << rounded.regular << " of " << rounded.elements
        << " elements regular after rounding to doubles (Sec. 7.1)\n";
    for (const std::string& p : certificate.problems) out << "  " << p << '\n';
  } else {
    out << "certificate            not-checked (--no-certify)\n";
  }
  if (options.certify && !certificate.certified()) {
    remove_files(temporaries);
    err << "bzg mesh: " << options.input << ": the mesh is not certified (above); nothing written\n";
    return ExitCode::CheckFailed;
  }
  try {
    std::ofstream report(report_tmp);
    const json summary{{"input", options.input},
                       {"table1", row},
                       {"certifier", certificate_json(certificate, rounded, options.certify)}};
    // A path that is not UTF-8 (Linux allows any bytes) is written with U+FFFD, not thrown.
    report << summary.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
    if (!report) throw std::runtime_error("cannot write " + paths.report);
    report.close();
    std::filesystem::rename(bzg_tmp, paths.bzg);
    std::filesystem::rename(msh_tmp, paths.msh);
    std::filesystem::rename(vtu_tmp, paths.vtu);
    std::filesystem::rename(report_tmp, paths.report);
  } catch (const std::exception& e) {
    remove_files(temporaries);
    remove_files(paths.all());
    err << "bzg mesh: " << e.what() << '\n';
    return ExitCode::Usage;
  }
  out << "written                " << paths.bzg << " (exact), " << paths.msh << " (open with: gmsh " << paths.msh
      << "), " << paths.vtu << " (open with: paraview " << paths.vtu << "), " << paths.report << '\n';
  // The certificate is the exact mesh's; a rounded .msh that lost regularity (Sec. 7.1: very
  // thin elements, e.g. a tiny --mu) is said on stderr too, with its first element, so that
  // nobody takes the .msh for certified.
  if (options.certify && rounded.regular < rounded.elements)
    err << "bzg mesh: warning: " << rounded.elements - rounded.regular << " of " << rounded.elements
        << " elements of " << paths.msh << " are not regular after rounding to doubles (first: element "
        << rounded.not_regular.front() << "); the exact " << paths.bzg << " is the certified mesh\n";
  return ExitCode::Success;
}

}  // namespace bzg
