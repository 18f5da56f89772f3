// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/curved_layer_command.h"

#include <ostream>
#include <stdexcept>

#include "certify/io/exact_number.h"
#include "certify/io/msh_writer.h"
#include "reference/cli/cli_input.h"
#include "reference/elements/face_element.h"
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

// Front (+n side, the patch's own normal) and back elements alternate; the group names are
// those `bzg render` colours by (README, "Pictures").
std::vector<MshGroup> side_groups(std::size_t elements) {
  std::vector<MshGroup> groups = {{"Face +n", {}}, {"Face -n", {}}};
  for (std::size_t e = 0; e < elements; ++e) groups[e % 2].elements.push_back(e);
  return groups;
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
  std::vector<MshNodes> elements;
  std::vector<std::string> rejected;
  const auto lattice = gmsh_tetrahedron_lattice(in.degree);
  for (std::size_t i = 0; i < in.patches.size(); ++i) {
    const BezierTriangle& p = in.patches[i].net;
    const auto front = strong_face_element(p, FaceElementOptions{mu.value});
    const auto back = strong_face_element(reverse(p), FaceElementOptions{mu.value});
    if (!front || !back) {
      rejected.push_back(describe_patch(file, in, i) + ": orthogonally guardable in rotations " +
                         rotations_text(orthogonally_guardable_rotations(p)));
      continue;
    }
    elements.push_back(rounded(lagrange_nodes(front->net, lattice)));
    elements.push_back(rounded(lagrange_nodes(back->net, lattice)));
  }
  const std::string path = options.prefix + ".msh";
  if (!elements.empty()) {
    try {
      write_msh_tetrahedra(path, in.degree, elements, side_groups(elements.size()));
    } catch (const std::runtime_error& e) {
      err << "bzg curved-layer: " << e.what() << '\n';
      return ExitCode::Usage;
    }
  }
  out << "patches                " << in.patches.size() << " of degree " << in.degree << '\n'
      << "strongly guardable     " << in.patches.size() - rejected.size() << '\n'
      << "face elements          " << elements.size() << " (both sides)"
      << (elements.empty() ? ", nothing written" : " written to " + path) << '\n'
      << "not strongly guardable " << rejected.size() << '\n';
  for (const std::string& r : rejected) out << "  " << r << '\n';
  return ExitCode::Success;
}

}  // namespace bzg
