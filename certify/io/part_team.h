// SPDX-License-Identifier: AGPL-3.0-or-later
// The reader's threads (file_data.cpp, msh_lines.h), started once per file (issue 14, the
// whole-process two-thread target). The reader had about six parallel steps per file, each
// starting its threads anew: a start and a join cost 0.1-0.3 ms in a fresh process, and a
// step's threads were given equal halves, so the step lasted as long as its slower half
// (0.6-0.8 ms longer than the faster one on the order-2 benchmark sphere: the second thread
// runs on another CPU, which was often the slower one). Here a step is cut into many small
// parts, claimed one at a time by whichever thread is free, so a thread that wakes late or
// runs slowly simply takes fewer.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <utility>
#include <vector>

#include "certify/io/placed_thread.h"

namespace bzg {

class PartTeam {
 public:
  // `threads` in all, the calling thread included: threads - 1 are started at the first step
  // of several parts (none for a small file, read in one part; fewer when the system refuses
  // one, and the caller then does their share).
  explicit PartTeam(unsigned threads) : wanted_(threads > 0 ? threads : 1) {}
  ~PartTeam();
  PartTeam(const PartTeam&) = delete;
  PartTeam& operator=(const PartTeam&) = delete;

  // The threads a step may run on, the caller's included (at least 1).
  unsigned size() const { return wanted_; }

  // Starts the threads now, if not yet started: a caller that knows steps of several parts
  // will come calls it before its serial set-up (FileData: before mapping the buffer), so
  // that the threads' starts (0.3-0.6 ms in a fresh process) overlap that set-up.
  void start();

  // Asks the started threads to end once their current step is over, without waiting for
  // them: a caller that keeps the team alive past its last step (bzg-certify keeps it to the
  // end) then finds them ended when the destructor joins them, instead of waiting for each to
  // wake, end and be joined there (about 0.2 ms at the end of a read in a fresh process).
  // Later steps run on the caller's thread alone.
  void stop();

  // part(k) once for every k < parts, on the caller's thread and those of the team that are
  // free, each taking the next k in turn; returns when all are done. The first exception a
  // part throws is rethrown here, in the caller's thread, after all parts are done. One step
  // at a time: not to be called concurrently.
  void run(std::size_t parts, const std::function<void(std::size_t)>& part);

 private:
  void serve();  // a started thread's loop
  void claim(std::size_t parts, const std::function<void(std::size_t)>& part);

  unsigned wanted_;
  bool started_ = false;
  std::vector<PlacedThread> threads_;
  std::mutex mutex_;              // guards everything below but next_
  std::condition_variable wake_;  // a new step, or the end
  std::condition_variable done_;  // the last started thread left a step
  const std::function<void(std::size_t)>* part_ = nullptr;
  std::size_t parts_ = 0;             // of the current step; 0 once it is over
  std::atomic<std::size_t> next_{0};  // the next part to claim
  unsigned step_ = 0;                 // bumped once per step
  unsigned active_ = 0;               // started threads inside the current step
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace bzg
