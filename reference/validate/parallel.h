// SPDX-License-Identifier: AGPL-3.0-or-later
// A small work queue for independent jobs (the pairs of `bzg validate`): exact arithmetic on
// separate objects is thread-safe in GMP, and each job writes only its own result slot, so
// the results do not depend on the number of threads.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bzg {

using Progress = std::function<void(std::size_t done, std::size_t total)>;

// Runs job(i) for every i < count on `threads` threads (the caller's among them). With a
// progress callback, the calling thread reports once a second while jobs are left (so short
// runs report nothing) and does no job itself. The first exception a job throws stops the
// other workers and is rethrown in the calling thread (never std::terminate).
template <class Job>
void parallel_for(std::size_t count, unsigned threads, const Progress& progress, Job&& job) {
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
        next = count;
      }
      ++done;
    }
  };
  std::vector<std::thread> pool;
  const unsigned helpers = threads > 1 ? threads - 1 : 0;
  for (unsigned t = 0; t < helpers; ++t) pool.emplace_back(worker);
  if (progress) {
    std::thread own(worker);
    auto last = std::chrono::steady_clock::now();
    while (done < count && !failed) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (std::chrono::steady_clock::now() - last < std::chrono::seconds(1)) continue;
      last = std::chrono::steady_clock::now();
      progress(done, count);
    }
    own.join();
  } else {
    worker();
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace bzg
