// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/validation_gate.h"

#include <ostream>

#include "reference/cli/validate_command.h"
#include "reference/elements/tangent_corners.h"

namespace bzg {

std::optional<ExitCode> validation_gate(const PatchFile& file, const InputPatches& in, const GateOptions& options,
                                        std::ostream& out, std::ostream& err) {
  const std::string who = "bzg " + options.command + ": ";
  if (!options.quiet)
    err << who << "validating " << in.patches.size()
        << " patches (Sec. 3.2: regular, non-intersecting, non-degenerate) ..." << std::endl;
  const Validation v = validate_input(in, options.max_depth, options.threads, options.quiet, options.command, err);
  if (v.verdict == Validity::Valid) return std::nullopt;
  write_validation_text(file, in, v, out);
  if (v.verdict == Validity::Invalid)
    err << who << file.path << " violates the input conditions of Sec. 3.2 (" << v.problems.size()
        << " problems above); nothing written (--skip-validation runs anyway)\n";
  else
    err << who << file.path << ": validation inconclusive at depth " << options.max_depth
        << " (problems above); nothing written (raise --max-depth, or --skip-validation)\n";
  return exit_code(v.verdict);
}

std::optional<ExitCode> termination_gate(const PatchFile& file, const InputPatches& in,
                                         const std::vector<BezierTriangle>& nets, const PatchMesh& mesh,
                                         const std::string& command, std::ostream& err) {
  const std::vector<TangentCornerContact> found = tangent_corner_contacts(nets, mesh);
  if (found.empty()) return std::nullopt;
  const TangentCornerContact& c = found.front();
  err << "bzg " << command << ": " << file.path << ": " << describe_patch(file, in, c.other) << " and "
      << describe_patch(file, in, c.patch) << " touch only at corner (" << c.corner.x.get_str() << ", "
      << c.corner.y.get_str() << ", " << c.corner.z.get_str() << "), tangent there, the first within pi/3 of the "
      << "second's boundary edge " << c.boundary_edge
      << ": Algorithm 1 is not known to terminate on this (Theorem 1's gap, proofs_notes/theorem1_termination.md)"
      << (found.size() > 1 ? "; " + std::to_string(found.size() - 1) + " more such contacts" : std::string())
      << "; nothing written\n";
  return ExitCode::CheckFailed;
}

}  // namespace bzg
