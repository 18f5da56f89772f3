// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/check_mesher_command.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <system_error>
#include <vector>

#include "reference/cli/check_mesher_cases.h"
#include "reference/cli/check_mesher_certify.h"
#include "reference/cli/check_mesher_run.h"
#include "reference/cli/generate_sets.h"

namespace bzg {

namespace fs = std::filesystem;

namespace {

struct CaseSpec {
  std::string kind_name;
  GenerateKind kind;
  std::uint64_t instance = 0;
};

// --set invalid: every kind that is wrong for one stated reason (generate_sets.h).
const std::vector<std::string>& invalid_kinds() {
  static const std::vector<std::string> kinds{
      "invalid-irregular",         "invalid-crossing",     "invalid-touching", "invalid-zero-angle",
      "invalid-self-intersecting", "invalid-partial-edge", "invalid-text"};
  return kinds;
}

std::vector<CaseSpec> case_specs(const CheckMesherOptions& o) {
  const std::vector<std::string> kinds =
      o.set == "invalid" ? invalid_kinds() : std::vector<std::string>{"set-" + o.set};
  std::vector<CaseSpec> specs;
  for (const std::string& name : kinds)
    for (int k = 0; k < o.count; ++k)
      specs.push_back({name, *parse_generate_kind(name, ""), static_cast<std::uint64_t>(k)});
  return specs;
}

std::string case_name(const CaseSpec& s) {
  std::string index = std::to_string(s.instance);
  while (index.size() < 4) index = "0" + index;
  return s.kind_name + "_" + index;
}

std::string exit_text(const ShellRun& r) {
  if (!r.started) return "not started";
  if (r.timed_out) return "timed out";
  if (r.exited) return "exit " + std::to_string(r.exit_code);
  return "killed by signal " + std::to_string(r.signal);
}

// Where the mesher was told to write, in the order they are certified.
struct OutputPlan {
  std::vector<fs::path> candidates;
  std::string command;
};

OutputPlan plan_outputs(const CheckMesherOptions& o, const fs::path& work, const std::string& name,
                        const fs::path& input) {
  OutputPlan p;
  const fs::path prefix = work / (name + ".out");
  std::string c = substitute(o.command, "input", shell_quote(input.string()));
  if (o.command.find("{output}") != std::string::npos) {
    p.candidates.push_back(prefix.string() + "." + o.format);
    c = substitute(c, "output", shell_quote(p.candidates.back().string()));
  }
  if (o.command.find("{output_prefix}") != std::string::npos) {
    p.candidates.push_back(prefix.string() + ".bzg");
    p.candidates.push_back(prefix.string() + ".msh");
    c = substitute(c, "output_prefix", shell_quote(prefix.string()));
  }
  p.command = c;
  return p;
}

std::string found_output(const OutputPlan& plan) {
  std::error_code ec;
  for (const fs::path& p : plan.candidates)
    if (fs::exists(p, ec)) return p.string();
  return {};
}

std::string with_last_line(std::string text, const std::string& log) {
  const std::string line = last_line(log);
  return line.empty() ? text : text + ": " + line;
}

void judge_valid(CaseResult& c, const ShellRun& r, const std::string& input, const std::string& log,
                 unsigned threads) {
  if (!r.exited || r.exit_code != 0) {
    c.reason = with_last_line(c.exit, log);
    return;
  }
  if (c.output.empty()) {
    c.reason = "exit 0 but no output written";
    return;
  }
  const OutputCertificate cert = certify_output(c.output, input, threads);
  c.outcome = cert.certified ? CaseOutcome::Pass : CaseOutcome::Fail;
  c.reason = cert.summary;
}

// A refusal is a normal exit with a code of 1..125: 126 and 127 are the shell's own "cannot
// execute" and "not found" (a misspelt --command must not pass every invalid case), and a
// signal (or the shell's 128 + N for one) is a crash, not a refusal.
bool is_refusal(const ShellRun& r) {
  return r.exited && r.exit_code > 0 && r.exit_code < 126;
}

void judge_invalid(CaseResult& c, const ShellRun& r, const std::string& log) {
  const std::string file = fs::path(c.output).filename().string();
  if (r.exited && r.exit_code == 0) {
    c.reason = "exit 0 on an invalid input (" + c.kind + ")" +
               (c.output.empty() ? std::string(", no output") : ", wrote " + file);
  } else if (!c.output.empty()) {
    c.reason = c.exit + " but wrote " + file + " for an invalid input (" + c.kind + ")";
  } else if (!is_refusal(r)) {
    c.reason = with_last_line(c.exit +
                                  " is not a refusal (a crash, or the shell could not run "
                                  "the command)",
                              log);
  } else {
    c.outcome = CaseOutcome::Refused;
    c.reason = with_last_line(c.exit + ", nothing written", log);
  }
}

CaseResult run_case(const CheckMesherOptions& o, const CaseSpec& s, const GeneratedInstance& g,
                    const fs::path& work) {
  CaseResult c;
  c.name = case_name(s);
  c.kind = s.kind_name;
  c.seed = o.seed;
  c.instance = s.instance;
  c.intended = g.intended;
  c.stated = g.reason;
  const fs::path input = work / (c.name + ".bv");
  std::ofstream(input, std::ios::binary) << g.text;
  const OutputPlan plan = plan_outputs(o, work, c.name, input);
  std::error_code ec;
  for (const fs::path& p : plan.candidates) fs::remove(p, ec);  // a --keep DIR's earlier run
  const std::string log = (work / (c.name + ".log")).string();
  const ShellRun r = run_shell(plan.command, log, o.timeout);
  c.exit = exit_text(r);
  c.seconds = r.seconds;
  c.output = found_output(plan);
  if (!r.started) {
    c.reason = r.error;
  } else if (r.timed_out) {
    c.outcome = CaseOutcome::TimedOut;
    std::ostringstream reason;
    reason << "killed after --timeout " << o.timeout << " s";
    c.reason = reason.str();
  } else if (g.intended == "valid") {
    judge_valid(c, r, input.string(), log, o.threads);
  } else {
    judge_invalid(c, r, log);
  }
  return c;
}

bool make_work_dir(const CheckMesherOptions& o, fs::path& work, std::ostream& err) {
  std::error_code ec;
  if (!o.keep.empty()) {
    fs::create_directories(o.keep, ec);
    work = o.keep;
    if (!ec && fs::is_directory(work)) return true;
    err << "bzg check-mesher: " << o.keep << ": cannot create the directory\n";
    return false;
  }
  std::string tmpl = (fs::temp_directory_path(ec) / "bzg-check-mesher-XXXXXX").string();
  if (!ec && mkdtemp(tmpl.data()) != nullptr) {
    work = tmpl;
    return true;
  }
  err << "bzg check-mesher: cannot create a temporary directory\n";
  return false;
}

std::string usage_problem(const CheckMesherOptions& o) {
  if (o.command.find("{input}") == std::string::npos)
    return "--command needs the placeholder {input}";
  if (o.command.find("{output}") == std::string::npos &&
      o.command.find("{output_prefix}") == std::string::npos)
    return "--command needs the placeholder {output} or {output_prefix}";
  if (o.set != "a" && o.set != "b" && o.set != "c" && o.set != "d" && o.set != "invalid")
    return "--set must be a, b, c, d or invalid, got '" + o.set + "'";
  if (o.format != "bzg" && o.format != "msh")
    return "--format must be bzg or msh, got '" + o.format + "'";
  if (!(o.timeout > 0)) return "--timeout must be positive";
  if (o.count < 1) return "--count must be at least 1";
  return {};
}

}  // namespace

ExitCode run_check_mesher(const CheckMesherOptions& o, std::ostream& out, std::ostream& err) {
  if (const std::string problem = usage_problem(o); !problem.empty()) {
    err << "bzg check-mesher: " << problem << '\n';
    return ExitCode::Usage;
  }
  if (!o.report.empty() && !std::ofstream(o.report)) {  // before the cases, not after them
    err << "bzg check-mesher: " << o.report << ": cannot write the report\n";
    return ExitCode::Usage;
  }
  fs::path work;
  if (!make_work_dir(o, work, err)) return ExitCode::Usage;
  std::error_code ec;
  const auto cleanup = [&] {
    if (o.keep.empty()) fs::remove_all(work, ec);
  };
  const std::vector<CaseSpec> specs = case_specs(o);
  std::vector<CaseResult> cases;
  for (const CaseSpec& s : specs) {
    const GeneratedInstance g = generate_instance(s.kind, o.seed, s.instance, o.threads);
    if (!g.made) {
      cleanup();
      err << "bzg check-mesher: " << case_name(s) << " (seed " << o.seed
          << "): the generator made no " << g.intended << " instance in " << g.attempts
          << " attempts (" << g.reason << ")\n";
      return ExitCode::CheckFailed;
    }
    cases.push_back(run_case(o, s, g, work));
    const CaseResult& c = cases.back();
    if (!o.quiet)
      err << "bzg check-mesher: " << c.name << " (" << cases.size() << " of " << specs.size()
          << "): " << to_string(c.outcome) << ", " << c.seconds << " s" << std::endl;
  }
  cleanup();
  write_table(out, cases);
  if (!o.report.empty()) {
    std::ofstream f(o.report);
    write_json_report(f, RunDescription{o.command, o.set, o.format, o.count, o.seed, o.timeout},
                      cases);
    if (!f.flush()) {
      err << "bzg check-mesher: " << o.report << ": cannot write the report\n";
      return ExitCode::Usage;
    }
  }
  return totals(cases).all_passed() ? ExitCode::Success : ExitCode::CheckFailed;
}

}  // namespace bzg
