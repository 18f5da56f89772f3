// SPDX-License-Identifier: AGPL-3.0-or-later
// A team of threads kept across the parallel steps of one stage (issue 14, speed): the mesh
// checks run about ten parallel steps one after another, each a fraction of a millisecond on
// an order-2 mesh, and starting their threads anew for each cost about a tenth of a
// millisecond a step on the development machine (the order-2 sphere's mesh checks: 17.3 ms on
// two threads with a start per step, 16.5 ms with one team). Between steps the threads wait
// in std::atomic::wait (libstdc++ spins a few rounds, then sleeps on a futex), with no
// spinning of ours: on a shared machine a spinning thread takes a core from whoever needs it.
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bzg::certify {

class Workers {
 public:
  // `threads` in all, the calling thread included: threads - 1 are started here (fewer when
  // the system refuses one, for want of threads or memory; the others then take its share).
  explicit Workers(unsigned threads);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  // The threads a step runs on, the caller included (at least 1).
  unsigned size() const { return static_cast<unsigned>(threads_.size()) + 1; }

  // Runs task() on every thread of the team at once, the caller's included, and returns when
  // all have returned. The first exception a task throws is rethrown here, in the caller's
  // thread, after all have returned. One step at a time: not to be called concurrently.
  void run(const std::function<void()>& task);

 private:
  void serve();  // a started thread's loop

  std::vector<std::thread> threads_;
  std::atomic<unsigned> generation_{0};  // bumped once per step, and once to stop
  std::atomic<unsigned> running_{0};     // started threads still in the current step
  const std::function<void()>* task_ = nullptr;
  bool stop_ = false;
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
};

}  // namespace bzg::certify
