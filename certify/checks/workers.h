// SPDX-License-Identifier: AGPL-3.0-or-later
// A team of threads kept across the parallel steps of one stage (issue 14, speed): the mesh
// checks run about ten parallel steps one after another, each a fraction of a millisecond on
// an order-2 mesh, and starting their threads anew for each cost about a tenth of a
// millisecond a step on the development machine (the order-2 sphere's mesh checks: 17.3 ms on
// two threads with a start per step, 16.5 ms with one team). Between steps the threads wait
// in std::atomic::wait (libstdc++ spins a few rounds, then sleeps on a futex), with no
// spinning of ours: on a shared machine a spinning thread takes a core from whoever needs it.
//
// Background work fills what the steps leave idle: about a tenth of the order-2 mesh checks
// runs on the caller alone (sorts, union-find, the tree's build), and a step's threads wait
// for its slowest chunk. The regularity check, whose elements are independent, is given to
// the team as background work (msh_certificate.h): a thread with no step runs a piece of it,
// and a step always goes first. On threads of its own beside the team's (4 threads on 2
// cores) the order-2 sphere's certificate took 24.4 ms on one thread and 17.2-17.7 ms on two;
// as background work, 12.9-13.1 ms on two (means of 30 runs in process).
#pragma once

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "certify/io/placed_thread.h"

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

  // Background work: piece() does one small piece (tens of microseconds: a thread that has
  // one in hand joins a new step only after it) and returns false once none is left. From
  // start_background() on, the started threads do pieces whenever they have no step;
  // finish_background() does the rest on the caller too, waits for the pieces in flight, and
  // rethrows the first exception a piece threw. A piece runs no step of this team. One
  // background at a time; piece must outlive finish_background() or stop_background().
  void start_background(const std::function<bool()>& piece);
  void finish_background();
  // No new piece starts; returns once those in flight have ended (their exceptions dropped).
  // For a caller that leaves the work unfinished (an exception of its own).
  void stop_background() noexcept;

 private:
  void notify();          // wakes the started threads for a new event
  void serve();           // a started thread's loop
  bool run_background();  // one piece, if there is background work; false when none is left

  std::vector<PlacedThread> threads_;
  std::atomic<unsigned> generation_{0};  // bumped once per step, and once to stop
  std::atomic<unsigned> events_{0};      // bumped with every step, background start and stop
  std::atomic<unsigned> running_{0};     // started threads still in the current step
  const std::function<void()>* task_ = nullptr;
  bool stop_ = false;
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
  // The background's piece, null when there is none; the threads inside run_background().
  // Sequentially consistent, so that stop_background() cannot miss a thread that still
  // sees the piece.
  std::atomic<const std::function<bool()>*> background_{nullptr};
  std::atomic<unsigned> in_background_{0};
  std::mutex background_failure_mutex_;
  std::exception_ptr background_failure_;
};

// Background work for a scope: started here; finish() does the rest; left unfinished (an
// exception), it is stopped before the scope's objects go.
class BackgroundWork {
 public:
  BackgroundWork(Workers& workers, const std::function<bool()>& piece) : workers_(workers) {
    workers_.start_background(piece);
  }
  ~BackgroundWork() {
    if (!finished_) workers_.stop_background();
  }
  BackgroundWork(const BackgroundWork&) = delete;
  BackgroundWork& operator=(const BackgroundWork&) = delete;
  void finish() {
    finished_ = true;
    workers_.finish_background();
  }

 private:
  Workers& workers_;
  bool finished_ = false;
};

}  // namespace bzg::certify
