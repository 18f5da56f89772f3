// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/headless.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace bzg::render {

namespace {

constexpr const char* kUnderXvfb = "BZG_RENDER_UNDER_XVFB";
constexpr int kFirstServer = 100, kServerSpread = 10000;

// The program's path on PATH, or "" (what execvp would find).
std::string on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, colon - start);
    start = colon + 1;
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

}  // namespace

std::string ensure_display(int argc, char** argv, const ImageSize& size) {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return "";
  if (std::getenv(kUnderXvfb)) return "xvfb-run started but no X display is set (DISPLAY is empty)";
  const std::string xvfb_run = on_path("xvfb-run");
  if (xvfb_run.empty() || on_path("xauth").empty())
    return std::string("no X display (DISPLAY is unset) and ") +
           (xvfb_run.empty() ? "xvfb-run is not installed" : "xauth is not installed") +
           ": install the Debian packages xvfb and xauth (apt-get install xvfb xauth)";
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) return "cannot find this program to run it under xvfb-run: " + ec.message();
  // Room around the window for the window manager's decorations (there is none under Xvfb).
  const std::string screen = "-screen 0 " + std::to_string(size.width + 64) + "x" +
                             std::to_string(size.height + 64) + "x24";
  // xvfb-run -a takes the first free server number from -n on; two renders starting at once
  // from the same number could both take it and one Xvfb would fail, so each starts its
  // search at a number of its own.
  const std::string first = std::to_string(kFirstServer + getpid() % kServerSpread);
  std::vector<std::string> args = {"xvfb-run", "-a", "-n", first, "-s", screen, self};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> c_args;
  for (std::string& a : args) c_args.push_back(a.data());
  c_args.push_back(nullptr);
  setenv(kUnderXvfb, "1", 1);
  execv(xvfb_run.c_str(), c_args.data());
  return "cannot run " + xvfb_run + ": " + std::strerror(errno);
}

}  // namespace bzg::render
