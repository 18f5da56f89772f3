// SPDX-License-Identifier: AGPL-3.0-or-later
// The exit codes of every bzg command (DEVELOPERS.md, "Bad input"). Lives in bzg_io because
// it is the one library that both command lines share; it holds no geometry.
#pragma once

namespace bzg {

enum class ExitCode : int {
  Success = 0,        // the check or command succeeded
  CheckFailed = 1,    // the mesh or the input fails a check
  Usage = 2,          // bad usage or unreadable input
  LimitReached = 3,   // a resource limit was reached (depth, time, memory)
};

constexpr int to_int(ExitCode c) { return static_cast<int>(c); }

}  // namespace bzg
