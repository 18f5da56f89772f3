// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg_parallel_ceiling STEPS THREADS: the best a whole process can do with threads on this
// machine, for `./run bench certify`. STEPS steps of a pseudo-random sequence, split evenly
// over THREADS threads that share nothing (no memory traffic, no locks, one start each): a
// perfectly parallel program. Its speedup, measured as a process of the same length as
// bzg-certify's, is the ceiling for bzg-certify's speedup on the same machine. Its threads
// start as bzg-certify's do, on another CPU than the main thread's (PlacedThread): with
// std::thread, Linux queued the second thread behind the main one on the development machine,
// and the "ceiling" was one that bzg-certify could beat (README, benchmark). Prints the
// checksum (so the work cannot be elided); exit 0, or 2 on bad arguments.
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

#include "certify/io/placed_thread.h"

namespace {

// Knuth's MMIX linear congruential generator: one multiply-add a step, each step needing the
// last, so the compiler can neither vectorize nor shorten it.
std::uint64_t steps_of(std::uint64_t steps, std::uint64_t seed) {
  std::uint64_t x = seed;
  for (std::uint64_t i = 0; i < steps; ++i) x = x * 6364136223846793005ull + 1442695040888963407ull;
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bzg_parallel_ceiling STEPS THREADS\n");
    return 2;
  }
  // Whole arguments, digits only (from_chars takes no sign but '-', refused here too).
  const auto whole = [](const char* text, std::uint64_t& out) {
    const char* end = text + std::strlen(text);
    const auto [last, error] = std::from_chars(text, end, out);
    return error == std::errc() && last == end && text[0] != '-';
  };
  std::uint64_t steps = 0, threads = 0;
  if (!whole(argv[1], steps) || !whole(argv[2], threads) || threads < 1 || threads > 1024) {
    std::fprintf(stderr, "bzg_parallel_ceiling: STEPS must be a count, THREADS 1 to 1024\n");
    return 2;
  }
  const auto count = static_cast<std::size_t>(threads);
  std::vector<std::uint64_t> result(count);
  std::vector<bzg::PlacedThread> pool;
  for (std::size_t t = 1; t < count; ++t)
    pool.emplace_back([&, t] { result[t] = steps_of(steps / count, t); });
  result[0] = steps_of(steps / count, 0);
  for (bzg::PlacedThread& t : pool) t.join();
  std::uint64_t sum = 0;
  for (std::uint64_t r : result) sum ^= r;
  std::printf("%llu\n", static_cast<unsigned long long>(sum));
  return 0;
}
