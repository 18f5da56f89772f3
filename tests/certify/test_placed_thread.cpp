// SPDX-License-Identifier: AGPL-3.0-or-later
// PlacedThread (certify/io/placed_thread.h): it runs its function once and joins as a
// std::thread; its affinity, once it runs, is its creator's whole set (the hint chose only
// where it started); a creator allowed a single CPU still gets its thread; and where the
// creator may use two or more CPUs, threads start on another CPU than the creator's (what the
// hint is for: on the development machine Linux otherwise queued most new threads behind
// their creator).
#include <doctest/doctest.h>
#include <pthread.h>
#include <sched.h>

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
