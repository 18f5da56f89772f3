// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/workers.h"

#include <flint/flint.h>

namespace bzg::certify {

Workers::Workers(unsigned threads) {
  // Reserved first, so that an allocation failure can only come before any thread runs (it
  // then reaches the caller) or from a thread's start, which leaves the team smaller: a
  // running thread is never abandoned joinable (std::terminate; found by review).
  if (threads > 1) threads_.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) {
    try {
      threads_.emplace_back([this] { serve(); });
    } catch (...) {  // std::system_error or std::bad_alloc: the others take its share
      break;
    }
  }
}

Workers::~Workers() {
  stop_ = true;  // published by the release below, read after the acquire in serve()
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void Workers::serve() {
  unsigned seen = 0;
  for (;;) {
    generation_.wait(seen, std::memory_order_acquire);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_) break;
    try {
      (*task_)();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) running_.notify_one();
  }
  // FLINT's per-thread cache of integers, freed by the thread that holds it (as in
  // parallel_map's threads; LeakSanitizer finds it otherwise).
  flint_cleanup();
}

void Workers::run(const std::function<void()>& task) {
  task_ = &task;
  failure_ = nullptr;
  running_.store(static_cast<unsigned>(threads_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  try {
    task();
  } catch (...) {
    const std::lock_guard<std::mutex> lock(failure_mutex_);
    if (!failure_) failure_ = std::current_exception();
  }
  for (unsigned r = running_.load(std::memory_order_acquire); r != 0;
       r = running_.load(std::memory_order_acquire))
    running_.wait(r, std::memory_order_acquire);
  if (failure_) std::rethrow_exception(failure_);
}

}  // namespace bzg::certify
