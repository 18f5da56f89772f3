// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_command.h"

#include <ostream>

#include "reference/cli/cli_input.h"
#include "reference/cli/validate_command.h"

namespace bzg {

ExitCode run_mesh(const MeshOptions& options, std::ostream& out, std::ostream& err) {
  const auto input = read_input(options.input, "mesh", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  if (!options.skip_validation) {
    if (!options.quiet)
      err << "bzg mesh: validating " << in.patches.size()
          << " patches (Sec. 3.2: regular, non-intersecting, "
          << "non-degenerate) ..." << std::endl;
    const Validation v =
        validate_input(in, options.max_depth, options.threads, options.quiet, "mesh", err);
    if (v.verdict != Validity::Valid) {
      write_validation_text(file, in, v, out);
      if (v.verdict == Validity::Invalid)
        err << "bzg mesh: " << file.path << " violates the input conditions of Sec. 3.2 ("
            << v.problems.size()
            << " problems above); nothing written (--skip-validation meshes it anyway)\n";
      else
        err << "bzg mesh: " << file.path << ": validation inconclusive at depth "
            << options.max_depth
            << " (problems above); nothing written (raise --max-depth, or --skip-validation)\n";
      return exit_code(v.verdict);
    }
  }
  err << "bzg mesh: " << file.path
      << (options.skip_validation ? ": validation skipped" : ": input valid")
      << "; the volume mesher (Algorithm 1, Sec. 3.3) is not in this version, nothing written to "
      << options.prefix << " (bzg curved-layer writes the face elements)\n";
  return ExitCode::Usage;
}

}  // namespace bzg
