// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/validation_gate.h"

#include <ostream>

#include "reference/cli/validate_command.h"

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

}  // namespace bzg
