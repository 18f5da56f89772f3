// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/part_team.h"

namespace bzg {

void PartTeam::start() {
  if (started_) return;
  started_ = true;
  // Reserved first: an allocation failure comes before any thread runs, or from a thread's
  // start, which leaves the team smaller (a running thread is never left joinable).
  threads_.reserve(wanted_ - 1);
  for (unsigned t = 1; t < wanted_; ++t) {
    try {
      threads_.emplace_back([this] { serve(); });
    } catch (...) {  // std::system_error or std::bad_alloc: the caller takes its share
      break;
    }
  }
}

void PartTeam::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
}

PartTeam::~PartTeam() {
  stop();
  for (PlacedThread& t : threads_) t.join();
}

void PartTeam::claim(std::size_t parts, const std::function<void(std::size_t)>& part) {
  for (std::size_t k = next_.fetch_add(1); k < parts; k = next_.fetch_add(1)) {
    try {
      part(k);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
  }
}

void PartTeam::serve() {
  unsigned seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || step_ != seen; });
    if (stop_) return;
    seen = step_;
    // A thread that wakes after the step is over (parts_ is then 0) has nothing to do; one
    // that joins it is counted, and the caller waits for it.
    if (next_.load() >= parts_) continue;
    ++active_;
    const std::size_t parts = parts_;
    const auto& part = *part_;
    lock.unlock();
    claim(parts, part);
    lock.lock();
    if (--active_ == 0) done_.notify_one();
  }
}

void PartTeam::run(std::size_t parts, const std::function<void(std::size_t)>& part) {
  if (parts > 1) start();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    part_ = &part;
    parts_ = parts;
    next_.store(0);
    failure_ = nullptr;
    ++step_;
  }
  if (!threads_.empty() && parts > 1) wake_.notify_all();
  claim(parts, part);
  std::exception_ptr failure;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return active_ == 0; });
    parts_ = 0;
    part_ = nullptr;
    failure = std::exchange(failure_, nullptr);
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace bzg
