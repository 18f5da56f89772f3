// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/check_mesher_run.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

namespace bzg {

std::string shell_quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string substitute(std::string command, const std::string& name, const std::string& value) {
  const std::string key = "{" + name + "}";
  for (std::size_t at = command.find(key); at != std::string::npos;
       at = command.find(key, at + value.size()))
    command.replace(at, key.size(), value);
  return command;
}

namespace {

// In the child: own group, redirections, exec. Only async-signal-safe calls.
[[noreturn]] void exec_child(const char* command, const char* log_path) {
  setpgid(0, 0);
  const int in = open("/dev/null", O_RDONLY);
  const int log = open(log_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || log < 0) _exit(127);
  dup2(in, 0);
  dup2(log, 1);
  dup2(log, 2);
  execl("/bin/sh", "sh", "-c", command, static_cast<char*>(nullptr));
  _exit(127);
}

}  // namespace

ShellRun run_shell(const std::string& command, const std::string& log_path, double timeout_s) {
  ShellRun r;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(timeout_s));
  const pid_t pid = fork();
  if (pid < 0) {
    r.error = std::string("fork failed: ") + std::strerror(errno);
    return r;
  }
  if (pid == 0) exec_child(command.c_str(), log_path.c_str());
  setpgid(pid, pid);  // also here, so the group exists before any kill below
  r.started = true;
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      kill(-pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(-pid, SIGKILL);  // what the command left running in its group
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.timed_out) return r;
  if (WIFEXITED(status)) {
    r.exited = true;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  return r;
}

std::string last_line(const std::string& path, std::size_t max_chars) {
  std::ifstream f(path);
  std::string line, last;
  while (std::getline(f, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > max_chars) last = last.substr(0, max_chars - 3) + "...";
  return last;
}

}  // namespace bzg
