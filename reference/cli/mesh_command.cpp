// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_command.h"

#include <ostream>

#include "reference/cli/cli_input.h"
#include "reference/cli/validation_gate.h"

namespace bzg {

ExitCode run_mesh(const MeshOptions& options, std::ostream& out, std::ostream& err) {
  const auto input = read_input(options.input, "mesh", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  if (!options.skip_validation)
    if (const auto stop = validation_gate(file, in, {"mesh", options.max_depth, options.threads, options.quiet}, out, err))
      return *stop;
  err << "bzg mesh: " << file.path
      << (options.skip_validation ? ": validation skipped" : ": input valid")
      << "; the volume mesher (Algorithm 1, Sec. 3.3) is not in this version, nothing written to "
      << options.prefix << " (bzg curved-layer writes the face elements)\n";
  return ExitCode::Usage;
}

}  // namespace bzg
