// SPDX-License-Identifier: AGPL-3.0-or-later
// The cases of `bzg check-mesher` (check_mesher_command.h) and their report: one table line
// per case (name, seed, outcome, seconds, reason), the totals, and the same as JSON.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace bzg {

enum class CaseOutcome { Pass, Refused, Fail, TimedOut };

const char* to_string(CaseOutcome outcome);

struct CaseResult {
  std::string name;  // e.g. set-a_0000: the file name `bzg generate` gives instance k
  std::string kind;  // set-a, invalid-crossing, ...
  std::uint64_t seed = 0, instance = 0;
  std::string intended;  // valid, invalid, unreadable (from the generator)
  std::string stated;    // the generator's construction and, if invalid, the defect
  CaseOutcome outcome = CaseOutcome::Fail;
  std::string exit;    // "exit 0", "killed by signal 11", "timed out", "not started"
  double seconds = 0;  // the mesher's wall time
  std::string reason;
  std::string output;  // the output file found, "" if none
};

struct CaseTotals {
  std::size_t pass = 0, fail = 0, refused = 0, timed_out = 0;
  bool all_passed() const { return fail == 0 && timed_out == 0; }
};

CaseTotals totals(const std::vector<CaseResult>& cases);

void write_table(std::ostream& out, const std::vector<CaseResult>& cases);

struct RunDescription {
  std::string command, set, format;
  int count = 0;
  std::uint64_t seed = 0;
  double timeout = 0;
};

void write_json_report(std::ostream& out, const RunDescription& run,
                       const std::vector<CaseResult>& cases);

}  // namespace bzg
