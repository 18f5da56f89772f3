// SPDX-License-Identifier: AGPL-3.0-or-later
// A team's background work (workers.h): every piece runs once, on the team's idle threads
// beside its steps; an exception in a piece reaches the caller; a stopped background starts
// no piece. Issue 14, speed (the regularity check beside the mesh checks, msh_certificate.h).
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "certify/checks/parallel_jobs.h"
#include "certify/checks/workers.h"

using namespace bzg::certify;

namespace {

// Pieces 0..count-1, each counted where it ran; piece `throw_at` throws (none by default).
struct Pieces {
  explicit Pieces(std::size_t count) : hits(count) {}
  bool operator()() {
    const std::size_t i = next++;
    if (i >= hits.size()) return false;
    if (i == throw_at) throw std::invalid_argument("piece " + std::to_string(i));
    ++hits[i];
    if (std::this_thread::get_id() != caller) ++elsewhere;
    return true;
  }
  std::vector<std::atomic<int>> hits;
  std::atomic<std::size_t> next{0}, elsewhere{0};
  std::size_t throw_at = static_cast<std::size_t>(-1);
  const std::thread::id caller = std::this_thread::get_id();
};

// Waits up to a generous bound for `done` (a liveness check, not a timing).
bool eventually(const std::function<bool()>& done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace

TEST_CASE("background work: every piece runs once, on the idle threads beside the steps") {
  for (unsigned threads : {1u, 2u, 3u}) {
    CAPTURE(threads);
    Workers workers(threads);
    for (int round = 0; round < 3; ++round) {  // one team, several backgrounds in turn
      CAPTURE(round);
      Pieces pieces(20000);
      const std::function<bool()> piece = std::ref(pieces);
      BackgroundWork background(workers, piece);
      // Steps while the background runs: their results are whole.
      std::size_t wrong = 0;
      for (int step = 0; step < 20; ++step) {
        const auto squares =
            parallel_map<std::size_t>(3000, workers, [](std::size_t i) { return i * i; });
        for (std::size_t i = 0; i < squares.size(); ++i) wrong += squares[i] == i * i ? 0 : 1;
      }
      CHECK(wrong == 0);
      // The started threads take pieces while the caller does not.
      if (threads > 1) CHECK(eventually([&] { return pieces.elsewhere > 0; }));
      background.finish();
      CHECK(pieces.next >= pieces.hits.size());
      std::size_t once = 0;
      for (const auto& h : pieces.hits) once += h == 1 ? 1 : 0;
      CHECK(once == pieces.hits.size());
      if (threads == 1) CHECK(pieces.elsewhere == 0);
    }
  }
}

TEST_CASE("background work: a piece's exception reaches the caller; the team works after it") {
  for (unsigned threads : {1u, 2u, 3u}) {
    CAPTURE(threads);
    Workers workers(threads);
    Pieces pieces(5000);
    pieces.throw_at = 1234;
    const std::function<bool()> piece = std::ref(pieces);
    BackgroundWork background(workers, piece);
    CHECK_THROWS_WITH_AS(background.finish(), "piece 1234", std::invalid_argument);
    std::atomic<unsigned> ran{0};
    workers.run([&] { ++ran; });
    CHECK(ran == threads);
    Pieces last(100);
    const std::function<bool()> last_piece = std::ref(last);
    BackgroundWork(workers, last_piece).finish();
    for (const auto& h : last.hits) CHECK(h == 1);
  }
}

TEST_CASE("background work left unfinished is stopped: no piece starts after its scope") {
  for (unsigned threads : {2u, 3u}) {
    CAPTURE(threads);
    Workers workers(threads);
    std::atomic<std::size_t> started{0};
    const std::function<bool()> slow = [&] {
      ++started;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      return true;  // never ends by itself
    };
    std::size_t at_stop = 0;
    try {
      BackgroundWork background(workers, slow);
      CHECK(eventually([&] { return started > 10; }));
      throw std::runtime_error("the caller's own failure");
    } catch (const std::runtime_error&) {
      at_stop = started;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(started == at_stop);
    std::atomic<unsigned> ran{0};
    workers.run([&] { ++ran; });
    CHECK(ran == threads);
  }
}
