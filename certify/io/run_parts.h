// SPDX-License-Identifier: AGPL-3.0-or-later
// Work split in parts for the reader (file_data.cpp, msh_lines.h): part 0 on the calling thread,
// each other part on a thread of its own.
#pragma once

#include <cstddef>
#include <system_error>
#include <vector>

#include "certify/io/placed_thread.h"

namespace bzg {

// part(k) for every k < parts, returning once all are done. A part whose thread cannot be
// started (std::system_error) runs on the calling thread. part must not throw: the callers
// catch and carry their own failures (an exception escaping a thread would end the process).
template <class Part>
void run_parts(std::size_t parts, const Part& part) {
  std::vector<PlacedThread> threads;
  threads.reserve(parts > 0 ? parts - 1 : 0);  // std::bad_alloc here, before any thread runs
  for (std::size_t k = 1; k < parts; ++k) {
    try {
      threads.emplace_back([&part, k] { part(k); });
    } catch (...) {  // std::system_error, or std::bad_alloc for the thread's state
      part(k);
    }
  }
  if (parts > 0) part(0);
  for (PlacedThread& t : threads) t.join();
}

}  // namespace bzg
