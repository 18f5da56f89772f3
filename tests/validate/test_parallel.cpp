// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg validate's work queue: an exception in a worker thread reaches the caller (issue 14).
#include <doctest/doctest.h>

#include <atomic>
#include <new>
#include <stdexcept>

#include "reference/validate/parallel.h"

TEST_CASE("parallel_for rethrows a job's exception in the calling thread") {
  for (unsigned threads : {1u, 2u, 4u}) {
    CAPTURE(threads);
    std::atomic<int> ran{0};
    CHECK_THROWS_WITH_AS(bzg::parallel_for(1000, threads, {},
                                           [&](std::size_t i) {
                                             ++ran;
                                             if (i == 11) throw std::invalid_argument("job 11");
                                           }),
                         "job 11", std::invalid_argument);
    CHECK(ran < 1000);
    CHECK_THROWS_AS(bzg::parallel_for(
                        50, threads, [](std::size_t, std::size_t) {},
                        [](std::size_t i) {
                          if (i == 49) throw std::bad_alloc();
                        }),
                    std::bad_alloc);
  }
  std::atomic<std::size_t> sum{0};
  bzg::parallel_for(100, 3, {}, [&](std::size_t i) { sum += i; });
  CHECK(sum == 4950);
}
