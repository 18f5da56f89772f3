// SPDX-License-Identifier: AGPL-3.0-or-later
// Running another mesher for `bzg check-mesher`: one command line through /bin/sh -c, in its
// own process group, stdin from /dev/null, stdout and stderr into a log file, with a
// wall-clock limit. On the limit the whole group gets SIGKILL (the shell and whatever it
// started); after a normal exit, processes the command left behind in its group are killed
// too, so nothing of one case runs on into the next.
#pragma once

#include <string>

namespace bzg {

struct ShellRun {
  bool started = false;    // fork succeeded
  bool timed_out = false;  // killed at the limit
  bool exited = false;     // exited normally (exit_code valid)
  int exit_code = -1;
  int signal = 0;      // the terminating signal when !exited && !timed_out
  double seconds = 0;  // wall time
  std::string error;   // why it could not be started
};

// Single-quotes text for /bin/sh (a ' becomes '\'').
std::string shell_quote(const std::string& text);

// Replaces every "{name}" in command by value (already quoted by the caller).
std::string substitute(std::string command, const std::string& name, const std::string& value);

ShellRun run_shell(const std::string& command, const std::string& log_path, double timeout_s);

// The last non-empty line of a file, at most max_chars long ("" if none or unreadable).
std::string last_line(const std::string& path, std::size_t max_chars = 160);

}  // namespace bzg
