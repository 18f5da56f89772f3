// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/check_mesher_cases.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <ostream>

namespace bzg {

const char* to_string(CaseOutcome outcome) {
  switch (outcome) {
    case CaseOutcome::Pass:
      return "pass";
    case CaseOutcome::Refused:
      return "refused";
    case CaseOutcome::Fail:
      return "fail";
    case CaseOutcome::TimedOut:
      return "timed-out";
  }
  return "?";
}

CaseTotals totals(const std::vector<CaseResult>& cases) {
  CaseTotals t;
  for (const CaseResult& c : cases) {
    switch (c.outcome) {
      case CaseOutcome::Pass:
        ++t.pass;
        break;
      case CaseOutcome::Refused:
        ++t.refused;
        break;
      case CaseOutcome::Fail:
        ++t.fail;
        break;
      case CaseOutcome::TimedOut:
        ++t.timed_out;
        break;
    }
  }
  return t;
}

void write_table(std::ostream& out, const std::vector<CaseResult>& cases) {
  std::size_t width = 4;
  for (const CaseResult& c : cases) width = std::max(width, c.name.size());
  out << std::left << std::setw(static_cast<int>(width) + 2) << "case" << std::setw(8) << "seed"
      << std::setw(11) << "outcome" << std::right << std::setw(9) << "seconds"
      << "  reason\n";
  for (const CaseResult& c : cases)
    out << std::left << std::setw(static_cast<int>(width) + 2) << c.name << std::setw(8) << c.seed
        << std::setw(11) << to_string(c.outcome) << std::right << std::setw(9) << std::fixed
        << std::setprecision(2) << c.seconds << "  " << c.reason << '\n';
  out.unsetf(std::ios::floatfield);
  const CaseTotals t = totals(cases);
  out << "totals: " << cases.size() << " cases: " << t.pass << " pass, " << t.fail << " fail, "
      << t.refused << " refused, " << t.timed_out
      << " timed out: " << (t.all_passed() ? "every case passed" : "FAILED") << '\n';
}

void write_json_report(std::ostream& out, const RunDescription& run,
                       const std::vector<CaseResult>& cases) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CaseResult& c : cases)
    list.push_back({{"name", c.name},
                    {"kind", c.kind},
                    {"seed", c.seed},
                    {"instance", c.instance},
                    {"intended", c.intended},
                    {"stated", c.stated},
                    {"outcome", to_string(c.outcome)},
                    {"exit", c.exit},
                    {"seconds", c.seconds},
                    {"reason", c.reason},
                    {"output", c.output}});
  const CaseTotals t = totals(cases);
  const nlohmann::ordered_json report{{"harness", "bzg check-mesher"},
                                      {"command", run.command},
                                      {"set", run.set},
                                      {"count", run.count},
                                      {"seed", run.seed},
                                      {"timeout", run.timeout},
                                      {"format", run.format},
                                      {"cases", list},
                                      {"totals",
                                       {{"cases", cases.size()},
                                        {"pass", t.pass},
                                        {"fail", t.fail},
                                        {"refused", t.refused},
                                        {"timed_out", t.timed_out}}},
                                      {"all_passed", t.all_passed()}};
  out << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace bzg
