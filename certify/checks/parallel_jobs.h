// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier's work queue: independent jobs (elements) on K threads, each writing only its
// own result slot, so results do not depend on the number of threads. Exact arithmetic on
// separate GMP objects is thread-safe.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "certify/checks/workers.h"
#include "certify/io/placed_thread.h"

namespace bzg::certify {

// Jobs per claim: about this many chunks per worker, at most kMaxChunk jobs each.
constexpr std::size_t kChunksPerWorker = 16;
constexpr std::size_t kMaxChunk = 256;

namespace detail {

// The jobs of one parallel_map, claimed in chunks by any number of threads. Jobs are claimed
// in chunks: one atomic increment per job made two threads slower than one on cheap jobs (an
// order-2 element's filter takes a fraction of a microsecond), the counter's cache line moving
// between cores. Several chunks per worker keep the load balanced. The first exception a job
// throws is kept and stops the claims.
template <class Result, class Job>
struct ChunkedJobs {
  ChunkedJobs(std::vector<Result>& r, Job& j, unsigned workers)
      : results(r),
        job(j),
        chunk(std::clamp<std::size_t>(r.size() / (std::max(1u, workers) * kChunksPerWorker), 1,
                                      kMaxChunk)) {}
  void claim() {
    const std::size_t count = results.size();
    for (std::size_t begin = next.fetch_add(chunk); begin < count; begin = next.fetch_add(chunk)) {
      const std::size_t end = std::min(count, begin + chunk);
      for (std::size_t i = begin; i < end && !failed.load(std::memory_order_relaxed); ++i) {
        try {
          results[i] = job(i);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failure_mutex);
          if (!failure) failure = std::current_exception();
          failed = true;
          next = count;
        }
      }
      done += end - begin;
    }
  }

  std::vector<Result>& results;
  Job& job;
  const std::size_t chunk;
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
};

}  // namespace detail

// results[i] = job(i) for i < count on the team's threads (workers.h). The first exception a
// job throws (std::bad_alloc, std::invalid_argument, ...) stops the other workers and is
// rethrown here, in the caller's thread: never std::terminate.
template <class Result, class Job>
std::vector<Result> parallel_map(std::size_t count, Workers& workers, Job&& job) {
  std::vector<Result> results(count);
  // Nothing to share: the mesh checks ask for several empty lists (the facets no filter could
  // take, on every mesh the filters decide), and waking a thread costs more than one job.
  if (count <= 1 || workers.size() == 1) {
    for (std::size_t i = 0; i < count; ++i) results[i] = job(i);
    return results;
  }
  detail::ChunkedJobs<Result, Job> jobs(results, job, workers.size());
  workers.run([&] { jobs.claim(); });
  if (jobs.failure) std::rethrow_exception(jobs.failure);
  return results;
}

// The same on `threads` threads started for this call; with a progress callback the calling
// thread reports (done, total) once a second and runs no job.
template <class Result, class Job>
std::vector<Result> parallel_map(std::size_t count, unsigned threads,
                                 const std::function<void(std::size_t, std::size_t)>& progress,
                                 Job&& job) {
  if (!progress || count <= 1) {
    Workers workers(count <= 1 ? 1 : threads);
    return parallel_map<Result>(count, workers, job);
  }
  std::vector<Result> results(count);
  detail::ChunkedJobs<Result, Job> jobs(results, job, threads);
  const auto spawned = [&] { jobs.claim(); };
  // A thread that cannot be started (std::system_error) is done without: the workers that
  // run claim its jobs.
  std::vector<PlacedThread> pool;
  pool.reserve(std::max(1u, threads) - 1);
  for (unsigned t = 1; t < std::max(1u, threads); ++t) {
    try {
      pool.emplace_back(spawned);
    } catch (...) {  // std::system_error or std::bad_alloc (a thread's state)
      break;
    }
  }
  // The calling thread's share, on a plain std::thread: the caller only sleeps and reports,
  // so starting beside it, where Linux puts a new thread, is right (placed_thread.h would put
  // it on another CPU, with the pool's).
  std::thread main_worker;
  try {
    main_worker = std::thread(spawned);
  } catch (...) {  // then no progress: this thread works instead
  }
  // A progress callback that throws stops the jobs; its exception comes after the joins (a
  // running thread left joinable would be std::terminate).
  std::exception_ptr progress_failure;
  if (main_worker.joinable()) {
    auto last = std::chrono::steady_clock::now();
    try {
      while (jobs.done < count && !jobs.failed) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (std::chrono::steady_clock::now() - last < std::chrono::seconds(1)) continue;
        last = std::chrono::steady_clock::now();
        progress(jobs.done, count);
      }
    } catch (...) {
      progress_failure = std::current_exception();
      jobs.failed = true;
      jobs.next = count;
    }
    main_worker.join();
  } else {
    jobs.claim();
  }
  for (PlacedThread& t : pool) t.join();
  if (jobs.failure) std::rethrow_exception(jobs.failure);
  if (progress_failure) std::rethrow_exception(progress_failure);
  return results;
}

// Sorts [first, last) by `less` (a strict total order, so the result is the same on any number
// of threads): with two or more threads, the two halves on two threads, then merged.
template <class It, class Less>
void parallel_sort(It first, It last, unsigned threads, Less less) {
  constexpr long kMinParallel = 1 << 14;  // below this, a thread costs more than it saves
  if (threads < 2 || last - first < kMinParallel) {
    std::sort(first, last, less);
    return;
  }
  const It middle = first + (last - first) / 2;
  std::exception_ptr failure;
  PlacedThread half;
  try {
    half = PlacedThread([&] {
      try {
        std::sort(first, middle, less);
      } catch (...) {
        failure = std::current_exception();
      }
    });
  } catch (...) {  // no thread to be had (std::system_error, std::bad_alloc): one sort
    std::sort(first, last, less);
    return;
  }
  std::sort(middle, last, less);
  half.join();
  if (failure) std::rethrow_exception(failure);
  std::inplace_merge(first, middle, last, less);
}

// regularity() and geometry(), geometry's result returned. With `beside`, regularity runs on
// a thread of its own beside geometry (issue 14: neither needs the other's result until the
// verdict, and each has serial stretches, reading the mesh's structure or waiting for its
// slowest element, that the other fills). Geometry, which allocates the large arrays (the
// view's ids, the facets, the boundary's tables), stays on the calling thread and so in the
// main malloc arena. An exception in either reaches the caller once both have stopped.
template <class Regularity, class Geometry>
auto run_beside(bool beside, Regularity&& regularity, Geometry&& geometry) {
  PlacedThread elements;
  std::exception_ptr regularity_failure;
  if (beside) {
    try {
      elements = PlacedThread([&] {
        try {
          regularity();
        } catch (...) {
          regularity_failure = std::current_exception();
        }
      });
    } catch (...) {  // no thread to be had (std::system_error, std::bad_alloc): one after the other
    }
  }
  if (!elements.joinable()) {
    regularity();
    return geometry();
  }
  // Regularity's exception first when both throw, as when regularity ran on this thread.
  std::optional<decltype(geometry())> result;
  std::exception_ptr geometry_failure;
  try {
    result.emplace(geometry());
  } catch (...) {
    geometry_failure = std::current_exception();
  }
  elements.join();
  if (regularity_failure) std::rethrow_exception(regularity_failure);
  if (geometry_failure) std::rethrow_exception(geometry_failure);
  return std::move(*result);
}

}  // namespace bzg::certify
