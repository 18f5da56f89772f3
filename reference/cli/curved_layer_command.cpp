// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/curved_layer_command.h"

#include <filesystem>
#include <map>
#include <ostream>
#include <stdexcept>

#include "certify/io/exact_number.h"
#include "certify/io/msh_writer.h"
#include "reference/cli/cli_input.h"
#include "reference/elements/curved_layer.h"
#include "reference/elements/lagrange_nodes.h"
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

// The layer's elements with one physical group per kind, named as `bzg render` reads them
// (README, "Pictures"): face elements by side, inner-edge, boundary-edge (red) and the
// auxiliary elements of Algorithm 4 (purple in Fig. 9).
struct LayerMsh {
  std::vector<MshNodes> elements;
  std::vector<MshGroup> groups;
};

LayerMsh layer_msh(const CurvedLayer& layer, int degree) {
  const auto lattice = gmsh_tetrahedron_lattice(degree);
  LayerMsh out;
  out.groups = {{"Face +n", {}}, {"Face -n", {}}, {"InnerEdge", {}}, {"BoundaryEdge", {}},
                {"BoundaryEdge auxiliary", {}}};
  const auto add = [&](const BezierTet& net, std::size_t group) {
    out.groups[group].elements.push_back(out.elements.size());
    out.elements.push_back(rounded(lagrange_nodes(net, lattice)));
  };
  for (const FaceElement& f : layer.face_elements) add(f.net, f.side == Side::Positive ? 0 : 1);
  for (const EdgeElement& e : layer.edge_elements)
    add(e.net, e.kind == ElementKind::InnerEdge ? 2 : e.role == EdgeElementRole::Auxiliary ? 4 : 3);
  std::erase_if(out.groups, [](const MshGroup& g) { return g.elements.empty(); });
  return out;
}

void print_counts(const CurvedLayer& layer, const PatchMesh& mesh, std::ostream& out) {
  std::map<std::string, std::size_t> roles;
  std::size_t inner = 0, boundary = 0;
  for (const EdgeElement& e : layer.edge_elements) {
    ++roles[to_string(e.role)];
    (e.kind == ElementKind::InnerEdge ? inner : boundary) += 1;
  }
  const EdgeCounts counts = count_edges(mesh);
  out << "edges                  " << mesh.edges.size() << " (" << counts.boundary << " boundary, "
      << counts.manifold << " manifold, " << counts.non_manifold << " non-manifold)\n"
      << "edge elements          " << inner + boundary << ": " << inner << " inner-edge, " << boundary
      << " boundary-edge (";
  bool first = true;
  for (const auto& [role, n] : roles) {
    out << (first ? "" : ", ") << role << " " << n;
    first = false;
  }
  out << ")\n"
      << "uncovered edges        " << layer.uncovered.size() << '\n';
}

}  // namespace

ExitCode run_curved_layer(const CurvedLayerOptions& options, std::ostream& out, std::ostream& err) {
  const ParsedNumber mu = parse_exact_number(options.mu);
  if (!mu.ok || mu.value <= 0) {
    err << "bzg curved-layer: --mu must be a positive number, got '" << options.mu << "'\n";
    return ExitCode::Usage;
  }
  const auto input = read_input(options.input, "curved-layer", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  const std::vector<BezierTriangle> nets = patch_nets(in);
  PatchMesh mesh;
  try {
    mesh = build_patch_mesh(nets, LensPolicy::AllowLenses);
  } catch (const AdjacencyError& e) {
    err << "bzg curved-layer: " << options.input << ": " << e.what() << '\n';
    return ExitCode::CheckFailed;
  }
  const CurvedLayer layer = build_curved_layer(nets, mesh, FaceElementOptions{mu.value, input_length_unit(nets)});
  const std::string path = options.prefix + ".msh";
  const LayerMsh msh = layer_msh(layer, in.degree);
  std::error_code ignored;
  std::filesystem::remove(path, ignored);  // an old PREFIX.msh must not pass for this run's result
  if (!msh.elements.empty()) {
    try {
      write_msh_tetrahedra(path, in.degree, msh.elements, msh.groups);
    } catch (const std::runtime_error& e) {
      err << "bzg curved-layer: " << e.what() << '\n';
      return ExitCode::Usage;
    }
  }
  out << "patches                " << in.patches.size() << " of degree " << in.degree << '\n'
      << "strongly guardable     " << in.patches.size() - layer.not_strongly_guardable.size() << '\n'
      << "face elements          " << layer.face_elements.size() << " (both sides)\n";
  print_counts(layer, mesh, out);
  out << "overlaps between fans  not-checked (Algorithm 1's disjointness pass, Sec. 4.6)\n"
      << "input                  not validated here (bzg validate checks Sec. 3.2)\n"
      << "written                " << (msh.elements.empty() ? "nothing" : path + " (nodes rounded to doubles; bzg-certify it)")
      << '\n'
      << "not strongly guardable " << layer.not_strongly_guardable.size() << '\n';
  for (std::size_t p : layer.not_strongly_guardable)
    out << "  " << describe_patch(file, in, p) << ": orthogonally guardable in rotations "
        << rotations_text(orthogonally_guardable_rotations(nets[p])) << '\n';
  if (!layer.uncovered.empty()) out << "uncovered edges:\n";
  for (const UncoveredEdge& u : layer.uncovered) {
    const EdgeUse& use = mesh.edges[u.edge].uses.front();
    out << "  edge " << u.edge << " (local edge " << use.local_edge << " of "
        << describe_patch(file, in, use.patch) << "): " << u.reason << '\n';
  }
  return ExitCode::Success;
}

}  // namespace bzg
