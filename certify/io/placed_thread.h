// SPDX-License-Identifier: AGPL-3.0-or-later
// PlacedThread: a std::thread that starts on another CPU than its creator's (issue 14, the
// whole-process two-thread target). On the two-core virtual machine this project is measured
// on, Linux puts a new thread on its creator's CPU: while the creator computes, the new thread
// waits there, and it runs only once the creator blocks (in join) or the load balancer moves
// it. In 200 trials, a thread created while its creator computed for 300 us started after
// those 300 us in 142-169 trials; started with the other CPU as its affinity, in 49 us
// (median), after 300 us in 0-1 (README, benchmark). So the reader's parts ran one after
// another in a fresh process, and two threads read no faster than one.
//
// A PlacedThread is created with its affinity set to the CPUs its creator may use minus the
// one it is on (none set when that leaves nothing), and its first act is to take back its
// creator's whole set, so it is not pinned: the hint only chooses where it starts. The price:
// when the other CPUs are all busy, the thread waits for one of them even if its creator's is
// about to be free (review: a spinner pinned to the other CPU made the worst of 200 starts
// 4.1 ms, against 0.1 ms with std::thread; the median was 57 against 32 us). Otherwise as
// std::thread: a start the system refuses throws std::system_error (callers fall back to
// fewer threads), f must not throw (std::terminate), and a joinable one must be joined
// before it is destroyed or assigned to.
#pragma once

#include <pthread.h>
#include <sched.h>

#include <cerrno>
#include <exception>
#include <functional>
#include <memory>
#include <system_error>
#include <utility>

namespace bzg {

class PlacedThread {
 public:
  PlacedThread() = default;
  template <class F>
  explicit PlacedThread(F&& f) {
    start(std::make_unique<Start>(std::function<void()>(std::forward<F>(f))));
  }
  PlacedThread(PlacedThread&& o) noexcept
      : id_(o.id_), joinable_(std::exchange(o.joinable_, false)) {}
  PlacedThread& operator=(PlacedThread&& o) noexcept {
    if (joinable_) std::terminate();  // as std::thread
    id_ = o.id_;
    joinable_ = std::exchange(o.joinable_, false);
    return *this;
  }
  PlacedThread(const PlacedThread&) = delete;
  PlacedThread& operator=(const PlacedThread&) = delete;
  ~PlacedThread() {
    if (joinable_) std::terminate();  // as std::thread
  }

  bool joinable() const { return joinable_; }
  void join() {
    if (!joinable_) throw std::system_error(std::make_error_code(std::errc::invalid_argument));
    const int error = pthread_join(id_, nullptr);
    if (error != 0) throw std::system_error(error, std::generic_category(), "pthread_join");
    joinable_ = false;
  }

 private:
  struct Start {
    explicit Start(std::function<void()> f) : body(std::move(f)) {}
    std::function<void()> body;
    cpu_set_t allowed{};
    bool restore = false;  // the affinity was narrowed: take back `allowed`
  };

  // noexcept: an exception escaping f ends the process (std::terminate), as from std::thread.
  static void* entry(void* raw) noexcept {
    const std::unique_ptr<Start> s(static_cast<Start*>(raw));
    // If this fails the thread keeps the hint's set (every allowed CPU but one): it runs, only
    // less freely. A set changed by `taskset -p` between the start and here is overwritten.
    if (s->restore) pthread_setaffinity_np(pthread_self(), sizeof s->allowed, &s->allowed);
    s->body();
    return nullptr;
  }

  void start(std::unique_ptr<Start> s) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0)
      throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    const int here = sched_getcpu();
    if (here >= 0 && sched_getaffinity(0, sizeof s->allowed, &s->allowed) == 0) {
      cpu_set_t elsewhere = s->allowed;
      CPU_CLR(here, &elsewhere);
      if (CPU_COUNT(&elsewhere) > 0 &&
          pthread_attr_setaffinity_np(&attr, sizeof elsewhere, &elsewhere) == 0)
        s->restore = true;
    }
    int error = pthread_create(&id_, &attr, &PlacedThread::entry, s.get());
    // Refused with the hint: once more without it. glibc sets a new thread's affinity itself,
    // so the hint can fail where a plain start would not: EINVAL when a CPU set changed
    // meanwhile, EPERM where a seccomp filter forbids sched_setaffinity (found by review: every
    // start refused, and the callers fell back to one thread).
    if (error != 0 && s->restore) {
      pthread_attr_destroy(&attr);
      pthread_attr_init(&attr);
      s->restore = false;
      error = pthread_create(&id_, &attr, &PlacedThread::entry, s.get());
    }
    pthread_attr_destroy(&attr);
    if (error != 0) throw std::system_error(error, std::generic_category(), "pthread_create");
    s.release();  // the thread owns it now
    joinable_ = true;
  }

  pthread_t id_{};
  bool joinable_ = false;
};

}  // namespace bzg
