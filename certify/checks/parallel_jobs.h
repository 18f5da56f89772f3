// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier's work queue: independent jobs (elements) on K threads, each writing only its
// own result slot, so results do not depend on the number of threads. Exact arithmetic on
// separate GMP/FLINT objects is thread-safe.
#pragma once

#include <flint/flint.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bzg::certify {

// results[i] = job(i) for i < count on `threads` threads; with a progress callback the calling
// thread reports (done, total) once a second and runs no job. The
// first exception a job throws (std::bad_alloc, std::invalid_argument, ...) stops the other
// workers and is rethrown here, in the caller's thread: never std::terminate.
template <class Result, class Job>
std::vector<Result> parallel_map(std::size_t count, unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress,
                                 Job&& job) {
  std::vector<Result> results(count);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        results[i] = job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
        next = count;
      }
      ++done;
    }
  };
  // FLINT keeps a per-thread cache of integers (fmpz) that a thread must free itself before it
  // ends (flint_cleanup); without it every worker thread leaks it (found by LeakSanitizer in
  // ./run sanitize). The calling thread keeps its cache for its later work.
  const auto spawned = [&] {
    worker();
    flint_cleanup();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(spawned);
  if (progress) {
    std::thread main_worker(spawned);
    auto last = std::chrono::steady_clock::now();
    while (done < count && !failed) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (std::chrono::steady_clock::now() - last < std::chrono::seconds(1)) continue;
      last = std::chrono::steady_clock::now();
      progress(done, count);
    }
    main_worker.join();
  } else {
    worker();
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace bzg::certify
