// SPDX-License-Identifier: AGPL-3.0-or-later
// PlacedThread (certify/io/placed_thread.h): it runs its function once and joins as a
// std::thread; its affinity, once it runs, is its creator's whole set (the hint chose only
// where it started); a creator allowed a single CPU still gets its thread; and where the
// creator may use two or more CPUs, threads start on another CPU than the creator's (what the
// hint is for: on the development machine Linux otherwise queued most new threads behind
// their creator); and where setting an affinity is forbidden, threads still start.
#include <doctest/doctest.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>

#include <atomic>
#include <stdexcept>
#include <thread>

#include "certify/io/placed_thread.h"

using bzg::PlacedThread;

namespace {

cpu_set_t own_affinity() {
  cpu_set_t s;
  CPU_ZERO(&s);
  REQUIRE(sched_getaffinity(0, sizeof s, &s) == 0);
  return s;
}

}  // namespace

TEST_CASE("a PlacedThread runs its function once, joins, and ends with its creator's affinity") {
  const cpu_set_t creator = own_affinity();
  std::atomic<int> runs{0};
  cpu_set_t inside;
  CPU_ZERO(&inside);
  PlacedThread t([&] {
    ++runs;
    inside = own_affinity();
  });
  CHECK(t.joinable());
  t.join();
  CHECK_FALSE(t.joinable());
  CHECK(runs == 1);
  CHECK(CPU_EQUAL(&inside, &creator));
  CHECK_THROWS_AS(t.join(), std::system_error);  // as std::thread: nothing left to join
  PlacedThread moved(std::move(t));
  CHECK_FALSE(moved.joinable());
}

TEST_CASE("a creator allowed one CPU gets its thread there, allowed that CPU alone") {
  // On a thread of its own, so that the test runner keeps its affinity.
  std::thread([] {
    cpu_set_t one;
    CPU_ZERO(&one);
    const int cpu = sched_getcpu();
    REQUIRE(cpu >= 0);
    CPU_SET(cpu, &one);
    REQUIRE(pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0);
    cpu_set_t inside;
    CPU_ZERO(&inside);
    int ran_on = -1;
    PlacedThread t([&] {
      inside = own_affinity();
      ran_on = sched_getcpu();
    });
    t.join();
    CHECK(CPU_EQUAL(&inside, &one));
    CHECK(ran_on == cpu);
  }).join();
}

TEST_CASE("where the creator may use two or more CPUs, its threads start on another CPU") {
  const cpu_set_t creator = own_affinity();
  if (CPU_COUNT(&creator) < 2) {
    MESSAGE("one CPU allowed: no other CPU to start on, nothing to check");
    return;
  }
  // Trials where the creator stayed on one CPU across the construction; the thread's CPU read
  // first thing (it may migrate later, so most trials, not all, are asked for).
  constexpr int kTrials = 40;
  int counted = 0, elsewhere = 0;
  for (int i = 0; i < kTrials; ++i) {
    const int before = sched_getcpu();
    std::atomic<int> started_on{-1};
    PlacedThread t([&] { started_on = sched_getcpu(); });
    const int after = sched_getcpu();
    t.join();
    if (before != after) continue;
    ++counted;
    elsewhere += started_on != before ? 1 : 0;
  }
  MESSAGE("started on another CPU than the creator's in " << elsewhere << " of " << counted
                                                          << " trials");
  CHECK(counted > 0);
  CHECK(2 * elsewhere > counted);
}

TEST_CASE("where sched_setaffinity is forbidden (a seccomp filter), a PlacedThread still starts") {
  // In a child process: a filter that fails sched_setaffinity with EPERM, as a sandbox or a
  // systemd SystemCallFilter may. glibc then refuses a start with an affinity (EPERM); the
  // thread must start without it (review: every start was refused, and the certifier fell
  // back to one thread). Exit 0: started and joined; 1: refused; 2: no filter to be had.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    sock_filter filter[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_sched_setaffinity, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA)),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW)};
    sock_fprog program{static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
    if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0 ||
        ::prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) != 0)
      ::_exit(2);
    try {
      PlacedThread t([] {});
      t.join();
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 2) {
    MESSAGE("no seccomp filter could be installed here: nothing to check");
    return;
  }
  CHECK(WEXITSTATUS(status) == 0);
}
