// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 14, item 2-3: bad input and worker-thread failures reach the caller as exceptions
// (the CLI turns them into a one-line message and exit 2 or 3), never std::terminate.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <new>
#include <set>
#include <stdexcept>
#include <thread>

#include "certify/checks/lagrange.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/checks/parallel_jobs.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_file.h"

using namespace bzg::certify;

TEST_CASE("an exception in a worker thread reaches the caller, whatever the thread count") {
  for (unsigned threads : {1u, 2u, 4u}) {
    CAPTURE(threads);
    std::atomic<int> ran{0};
    const auto throwing = [&](std::size_t i) -> int {
      ++ran;
      if (i == 37) throw std::invalid_argument("job 37");
      return static_cast<int>(i);
    };
    CHECK_THROWS_WITH_AS(parallel_map<int>(1000, threads, {}, throwing), "job 37",
                         std::invalid_argument);
    CHECK(ran < 1000);  // the others stop early
    CHECK_THROWS_AS(parallel_map<int>(
                        100, threads, [](std::size_t, std::size_t) {},
                        [](std::size_t i) -> int {
                          if (i % 10 == 9) throw std::bad_alloc();
                          return 0;
                        }),
                    std::bad_alloc);
  }
  const auto squares = parallel_map<std::size_t>(500, 3, {}, [](std::size_t i) { return i * i; });
  for (std::size_t i = 0; i < squares.size(); ++i) CHECK(squares[i] == i * i);
}

TEST_CASE("a progress callback that throws stops the jobs and reaches the caller") {
  // From review: the threads were left joinable (std::terminate). The callback runs once a
  // second, so the jobs last about two.
  std::atomic<int> ran{0};
  CHECK_THROWS_WITH_AS(
      parallel_map<int>(
          800, 2, [](std::size_t, std::size_t) { throw std::runtime_error("progress"); },
          [&](std::size_t) -> int {
            ++ran;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            return 0;
          }),
      "progress", std::runtime_error);
  CHECK(ran < 800);  // stopped early, about halfway
}

TEST_CASE("a team of workers runs step after step; a worker's exception reaches the caller") {
  for (unsigned threads : {1u, 2u, 3u}) {
    CAPTURE(threads);
    Workers workers(threads);
    CHECK(workers.size() == threads);
    // Each step runs the task once on every thread of the team, the caller's included.
    for (int step = 0; step < 50; ++step) {
      std::atomic<unsigned> ran{0};
      std::mutex m;
      std::set<std::thread::id> ids;
      workers.run([&] {
        ++ran;
        const std::lock_guard<std::mutex> lock(m);
        ids.insert(std::this_thread::get_id());
      });
      CHECK(ran == threads);
      CHECK(ids.size() == threads);
      CHECK(ids.count(std::this_thread::get_id()) == 1);
    }
    // Steps of parallel_map on the same team: the results of one thread, every time.
    for (std::size_t count : {0, 1, 2, 7, 1000, 4099}) {
      const auto squares =
          parallel_map<std::size_t>(count, workers, [](std::size_t i) { return i * i; });
      REQUIRE(squares.size() == count);
      for (std::size_t i = 0; i < count; ++i) CHECK(squares[i] == i * i);
    }
    // A task that throws on a started thread (or on the caller's, with one thread): rethrown
    // here once all have returned, and the team still works after it.
    const std::thread::id caller = std::this_thread::get_id();
    CHECK_THROWS_WITH_AS(workers.run([&] {
      if (threads == 1 || std::this_thread::get_id() != caller)
        throw std::invalid_argument("worker");
    }),
                         "worker", std::invalid_argument);
    CHECK_THROWS_WITH_AS(parallel_map<int>(1000, workers,
                                           [](std::size_t i) -> int {
                                             if (i == 500) throw std::invalid_argument("job 500");
                                             return 0;
                                           }),
                         "job 500", std::invalid_argument);
    std::atomic<unsigned> after{0};
    workers.run([&] { ++after; });
    CHECK(after == threads);
  }
}

TEST_CASE("run_beside: either stage's exception reaches the caller once both have stopped") {
  for (bool beside : {false, true}) {
    CAPTURE(beside);
    std::atomic<bool> regularity_done{false}, geometry_done{false};
    const auto slow = [](std::atomic<bool>& done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      done = true;
    };
    // Geometry throws at once, regularity is still running: the caller waits for it.
    CHECK_THROWS_WITH_AS(run_beside(
                             beside, [&] { slow(regularity_done); },
                             [&]() -> int { throw std::invalid_argument("geometry"); }),
                         "geometry", std::invalid_argument);
    CHECK(regularity_done);
    // Regularity throws at once, geometry is still running.
    CHECK_THROWS_WITH_AS(run_beside(
                             beside, [] { throw std::bad_alloc(); },
                             [&] {
                               slow(geometry_done);
                               return 1;
                             }),
                         "std::bad_alloc", std::bad_alloc);
    // Both throw: regularity's, as when the two ran one after the other on the caller.
    CHECK_THROWS_AS(run_beside(
                        beside, [] { throw std::bad_alloc(); },
                        []() -> int { throw std::invalid_argument("geometry"); }),
                    std::bad_alloc);
    // A result that can only be moved comes back whole.
    const auto result = run_beside(
        beside, [] {}, [] { return std::make_unique<int>(7); });
    REQUIRE(result != nullptr);
    CHECK(*result == 7);
  }
}

TEST_CASE("a net of an unsupported degree is refused before any work, naming the element") {
  const int n = kMaxCertifyDegree + 1;
  ElementNet net{n, std::vector<bzg::RawPoint>(simplex3_count(n))};
  MeshRegularityOptions options;
  options.threads = 2;
  CHECK_THROWS_WITH_AS(certify_nets({net}, {42}, options),
                       doctest::Contains("element 42 has degree 8"), std::invalid_argument);
  ElementNet short_net{2, std::vector<bzg::RawPoint>(7)};
  CHECK_THROWS_WITH_AS(certify_nets({short_net}, {5}, options),
                       doctest::Contains("element 5 has 7 control points"), std::invalid_argument);
  // The same refusals alone, as bzg-certify makes them before the mesh checks start.
  CHECK_THROWS_WITH_AS(check_certifiable({net}, {42}), doctest::Contains("element 42 has degree 8"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(check_certifiable({short_net}, {5}),
                       doctest::Contains("element 5 has 7 control points"), std::invalid_argument);
  CHECK_NOTHROW(check_certifiable({ElementNet{2, std::vector<bzg::RawPoint>(10)}}, {5}));
}

TEST_CASE("reference nodes must be lattice points up to rounding, not within half a step") {
  // Order 3, lattice in storage order; 1/3 as Gmsh computes it is accepted.
  std::vector<double> coords;
  for_each_index4(3, [&](const Index4& a) {
    for (std::size_t c = 0; c < 3; ++c) coords.push_back(a[c] * (1.0 / 3));
  });
  CHECK_NOTHROW(LagrangeToBernstein(3, coords));
  for (double& x : coords)
    if (x > 0.3 && x < 0.4) {
      x = 0.34;  // rounds to 1/3 within the old +-0.5 window, but is not a lattice point
      break;
    }
  CHECK_THROWS_WITH_AS(LagrangeToBernstein(3, coords), doctest::Contains("is not a lattice point"),
                       std::invalid_argument);
}

TEST_CASE("bad .msh files are refused with one line naming the file") {
  const std::string dir = std::string(BZG_FIXTURES) + "/meshes/malformed/";
  const auto message = [&](const std::string& name) {
    try {
      bzg::read_msh(dir + name);
    } catch (const bzg::InputError& e) {
      return std::string(e.what());
    }
    return std::string("read without error");
  };
  // Line 8 of each holds the bad coordinate.
  CHECK(message("nan.msh") == dir + "nan.msh:8: node 2 has a non-finite coordinate (nan)");
  CHECK(message("inf.msh") == dir + "inf.msh:8: node 2 has a non-finite coordinate (inf)");
  CHECK(message("tag0.msh") ==
        dir + "tag0.msh: node tag 0 (outside the format: .msh node tags start at 1)");
  CHECK(message("truncated.msh").find("truncated file") != std::string::npos);
  CHECK(message("empty.msh") == dir + "empty.msh: empty file");
  CHECK(message("") == dir + ": is a directory");
}

TEST_CASE("3-D elements other than tetrahedra are refused unless only tetrahedra are asked for") {
  const bzg::MshFile mesh =
      bzg::read_msh(std::string(BZG_FIXTURES) + "/meshes/malformed/tet_and_inverted_hex.msh");
  REQUIRE(mesh.other_volume_elements.size() == 1);
  CHECK(mesh.other_volume_elements[0].second == 1);
  MeshRegularityOptions options;
  CHECK_THROWS_WITH_AS(certify_mesh_regularity(mesh, options), doctest::Contains("1 Hexahedron 8"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(check_certifiable(mesh, options), doctest::Contains("1 Hexahedron 8"),
                       std::invalid_argument);
  options.tetrahedra_only = true;
  CHECK_NOTHROW(check_certifiable(mesh, options));
  const MeshRegularity r = certify_mesh_regularity(mesh, options);
  CHECK(r.elements == 1);
  CHECK(r.regular == 1);
  REQUIRE(r.skipped.size() == 1);
  CHECK(r.skipped[0].first == "Hexahedron 8");
}
