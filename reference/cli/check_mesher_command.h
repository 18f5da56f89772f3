// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg check-mesher --command 'CMD {input} {output}' [--set a|b|c|d|invalid] [--count K]
// [--seed S] [--timeout S] [--report FILE.json] [--keep DIR] [--quiet]`: a cross-checking
// harness for another mesher. It makes inputs with the generator of `bzg generate`
// (generate_sets.h; instance k of seed S is the same bytes as `bzg generate`'s file k), runs
// CMD on each through /bin/sh with a wall-clock limit, and certifies what CMD wrote with the
// independent certifier (check_mesher_certify.h).
//
// Placeholders, each replaced by a single-quoted path (so do not quote them yourself):
//   {input}          the .bv file;
//   {output}         the file CMD must write, WORK/NAME.out.bzg (or .msh with --format msh);
//   {output_prefix}  WORK/NAME.out: CMD writes PREFIX.bzg or PREFIX.msh (the .bzg is
//                    certified if both exist), as `bzg mesh -o PREFIX` does.
// {input} and one of the two output placeholders are required.
//
// Outcomes. A valid input: pass if CMD exited 0 and the output is CERTIFIED, else fail (the
// reason: the exit code and CMD's last line, a missing output, or the certifier's verdict and
// first problem). An invalid input (--set invalid: every invalid-* kind, each wrong for one
// stated reason, --count of each): refused (a pass) if CMD exited with a code of 1..125 and
// wrote no output; fail if it wrote one, exited 0, crashed (a signal, or 128 + N) or the shell
// could not run it (126, 127). Past --timeout: timed out (CMD's process group is
// killed). Exit 0 if every case passed or was refused, 1 if any failed or timed out, 2 usage.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct CheckMesherOptions {
  std::string command;
  std::string set = "a";  // a, b, c, d, invalid
  int count = 1;
  std::uint64_t seed = 1;
  double timeout = 300;
  std::string format = "bzg";  // the extension of {output}: bzg or msh
  std::string report;          // JSON report path, empty for none
  std::string keep;            // keep the work files in this directory
  unsigned threads = 1;
  bool quiet = false;
};

ExitCode run_check_mesher(const CheckMesherOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
