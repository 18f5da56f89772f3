// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/workers.h"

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
  stop_background();
  stop_ = true;  // published by the release below, read after the acquire in serve()
  generation_.fetch_add(1, std::memory_order_release);
  notify();
  for (PlacedThread& t : threads_) t.join();
}

void Workers::notify() {
  events_.fetch_add(1, std::memory_order_release);
  events_.notify_all();
}

void Workers::serve() {
  unsigned seen = 0;
  for (;;) {
    // The event count before the generation: a step published after this load changes it,
    // so the wait below cannot sleep through a step (nor through a background's start).
    const unsigned event = events_.load(std::memory_order_acquire);
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (generation == seen) {
      if (!run_background()) events_.wait(event, std::memory_order_acquire);
      continue;
    }
    seen = generation;
    if (stop_) break;
    try {
      (*task_)();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) running_.notify_one();
  }
}

void Workers::run(const std::function<void()>& task) {
  task_ = &task;
  failure_ = nullptr;
  running_.store(static_cast<unsigned>(threads_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  notify();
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

bool Workers::run_background() {
  in_background_.fetch_add(1);
  bool more = false;
  if (const std::function<bool()>* piece = background_.load()) {
    try {
      more = (*piece)();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(background_failure_mutex_);
      if (!background_failure_) background_failure_ = std::current_exception();
    }
  }
  if (in_background_.fetch_sub(1) == 1) in_background_.notify_all();
  return more;
}

void Workers::start_background(const std::function<bool()>& piece) {
  background_failure_ = nullptr;  // no thread is in a piece: there is no background yet
  background_.store(&piece);
  notify();
}

void Workers::finish_background() {
  while (run_background()) {
  }
  stop_background();
  if (background_failure_) std::rethrow_exception(background_failure_);
}

void Workers::stop_background() noexcept {
  // Either a thread's load in run_background() comes after this store and sees no piece, or
  // its increment came before it, and the loads below see it (sequential consistency).
  background_.store(nullptr);
  for (unsigned in = in_background_.load(); in != 0; in = in_background_.load())
    in_background_.wait(in);
}

}  // namespace bzg::certify
