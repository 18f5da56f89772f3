// SPDX-License-Identifier: AGPL-3.0-or-later
// Fresh memory for the reader's buffers (certify/io/fresh_memory.h) and the certifier's heap
// (certify/cli/heap_setup.h): aligned, zeroed, writable to the end, and advised to use huge
// pages wherever the kernel has them.
#include <doctest/doctest.h>

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <thread>
#include <csignal>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "certify/cli/heap_setup.h"
#include "certify/io/fresh_memory.h"

namespace {

constexpr std::size_t kPage = 4096;
constexpr std::size_t kHugePage = bzg::kHugePageBytes;

// The kernel's transparent huge page mode: "always", "madvise" or "never" (empty if unknown).
std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos
             ? std::string()
             : line.substr(open + 1, close - open - 1);
}

// The address range of a /proc/self/maps or smaps mapping's first line ("lo-hi perms ...");
// false for smaps' field lines.
bool mapping_range(const std::string& line, std::uintptr_t& lo, std::uintptr_t& hi) {
  char dash = 0;
  std::istringstream head(line);
  return static_cast<bool>(head >> std::hex >> lo >> dash >> hi) && dash == '-';
}

// Whether a mapping of /proc/self/smaps chosen by `chosen` (its header line and its address
// range) has "THPeligible: 1".
template <class Chosen>
bool any_thp_eligible(Chosen&& chosen) {
  std::ifstream in("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    std::uintptr_t lo = 0, hi = 0;
    if (mapping_range(line, lo, hi)) {
      inside = chosen(line, lo, hi);
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0 && line.find('1') != std::string::npos)
      return true;
  }
  return false;
}

// Whether p lies in the [heap] mapping (the break's heap, glibc's malloc).
[[maybe_unused]] bool in_brk_heap(const void* p) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    std::uintptr_t lo = 0, hi = 0;
    if (mapping_range(line, lo, hi) && line.find("[heap]") != std::string::npos && lo <= at &&
        at < hi)
      return true;
  }
  return false;
}

bool thp_eligible(const void* p) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  return any_thp_eligible([at](const std::string&, std::uintptr_t lo, std::uintptr_t hi) {
    return lo <= at && at < hi;
  });
}

}  // namespace

TEST_CASE("map_fresh: aligned, zeroed and writable to the end; huge-page aligned from 1 MiB") {
  for (std::size_t bytes : {std::size_t{1}, kPage - 1, kPage, bzg::kFreshMemoryBytes - 1,
                            bzg::kFreshMemoryBytes, 3 * kHugePage + 5, std::size_t{20} << 20}) {
    CAPTURE(bytes);
    auto* p = static_cast<unsigned char*>(bzg::map_fresh(bytes));
    const auto at = reinterpret_cast<std::uintptr_t>(p);
    CHECK(at % kPage == 0);
    if (bytes >= bzg::kFreshMemoryBytes) CHECK(at % kHugePage == 0);
    std::size_t nonzero = 0;
    for (std::size_t i = 0; i < bytes; ++i) nonzero += p[i] != 0 ? 1 : 0;
    CHECK(nonzero == 0);
    p[0] = 1;
    p[bytes - 1] = 2;
    CHECK(p[bytes - 1] == 2);
    bzg::unmap_fresh(p, bytes);
  }
}

TEST_CASE("map_fresh refuses what cannot be mapped with std::bad_alloc") {
  CHECK_THROWS_AS(bzg::map_fresh(0), std::bad_alloc);
  CHECK_THROWS_AS(bzg::map_fresh(SIZE_MAX), std::bad_alloc);
  CHECK_THROWS_AS(bzg::map_fresh(SIZE_MAX / 2), std::bad_alloc);  // more than any address space
}

// Whether this process may have huge pages: the kernel's mode is "always" or "madvise" and
// they are not disabled for the process (prctl PR_SET_THP_DISABLE: "THP_enabled: 0").
bool huge_pages_possible() {
  const std::string mode = thp_mode();
  std::ifstream status("/proc/self/status");
  std::string line;
  bool disabled = false;
  while (std::getline(status, line))
    if (line.rfind("THP_enabled:", 0) == 0) disabled = line.find('0') != std::string::npos;
  MESSAGE("transparent huge pages: '" << mode << "'" << std::string(disabled ? ", off for this process" : ""));
  return (mode == "always" || mode == "madvise") && !disabled;
}

TEST_CASE("map_fresh asks for huge pages where the process may have them") {
  if (!huge_pages_possible()) return;  // nothing to ask for (reported above)
  const std::size_t bytes = 4 * kHugePage;
  void* p = bzg::map_fresh(bytes);
  CHECK(thp_eligible(p));
  bzg::unmap_fresh(p, bytes);
}

#if defined(__GLIBC__) && defined(__linux__)
TEST_CASE("prepare_heap advises glibc's heap, and leaves it alone under an address-space limit") {
  // The malloc settings it makes hold for the rest of this process (ctest runs each case in a
  // process of its own).
  if (!huge_pages_possible() || thp_mode() != "madvise") return;  // "always": eligible anyway
  const auto heap = [](const std::string& header, std::uintptr_t, std::uintptr_t) {
    return header.find("[heap]") != std::string::npos;
  };
  // The block lies in the [heap] mapping only when malloc is glibc's.
  void* block = std::malloc(64);
  const bool glibc_heap = in_brk_heap(block);
  std::free(block);
  if (!glibc_heap) {
    MESSAGE("malloc is not glibc's (a sanitizer or valgrind): nothing to check");
    return;
  }
  // prepare_heap is made for a fresh process (first thing in main). After other test cases in
  // this process, free chunks inside the heap can serve its probe below the top, and nothing
  // is advised: the check means something only where the heap has no such chunks (ctest runs
  // this case alone, and there it always holds).
  const struct mallinfo2 before = ::mallinfo2();
  if (before.fordblks > before.keepcost + (std::size_t{64} << 10)) {
    MESSAGE("the heap has " << before.fordblks - before.keepcost
                            << " bytes free below its top (earlier test cases in this process): "
                               "run this case alone, as ctest does");
    return;
  }
  CHECK_FALSE(any_thp_eligible(heap));  // nothing else advised it
  rlimit saved{};
  REQUIRE(getrlimit(RLIMIT_AS, &saved) == 0);
  rlimit tight = saved;
  tight.rlim_cur = std::min<rlim_t>(saved.rlim_max, rlim_t{1} << 46);  // finite, ample
  REQUIRE(setrlimit(RLIMIT_AS, &tight) == 0);
  bzg::certify::prepare_heap();
  CHECK_FALSE(any_thp_eligible(heap));  // a limit: left as glibc set it
  REQUIRE(setrlimit(RLIMIT_AS, &saved) == 0);
  bzg::certify::prepare_heap();
  CHECK(any_thp_eligible(heap));
  // The next blocks come from the advised pages, not from the 4 KiB pages below the first
  // huge page boundary (up to 2 MiB, where they came from before the filler block).
  constexpr std::size_t kBlock = std::size_t{1} << 20;
  char* next = static_cast<char*>(std::malloc(kBlock));
  REQUIRE(next != nullptr);
  CHECK(thp_eligible(next + kBlock / 16));
  std::free(next);
}

namespace {

// Large reserved (PROT_NONE) mappings of this process: what each glibc thread arena keeps of
// its 64 MiB reservation (thread stacks' guard pages are a page each).
int reserved_regions() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  int count = 0;
  while (std::getline(maps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    if (mapping_range(line, lo, hi) && line.find(" ---p ") != std::string::npos &&
        hi - lo >= (std::uintptr_t{1} << 20))
      ++count;
  }
  return count;
}

// In a child under an ample RLIMIT_AS: with or without prepare_heap, two threads allocate at
// once; the exit status is the number of reserved regions that appeared.
int arenas_added(bool prepare) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGABRT, SIG_DFL);  // not doctest's crash handler, inherited from the parent
    rlimit limit{};
    ::getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = std::min<rlim_t>(limit.rlim_max, rlim_t{1} << 46);  // finite, ample
    ::setrlimit(RLIMIT_AS, &limit);
    if (prepare) bzg::certify::prepare_heap();
    const int before = reserved_regions();
    std::atomic<int> arrived{0};
    const auto allocate = [&] {
      ++arrived;
      while (arrived.load() < 2) {
      }
      void* block = std::malloc(1000);
      std::free(block);
    };
    std::thread a(allocate), b(allocate);
    a.join();
    b.join();
    ::_exit(std::clamp(reserved_regions() - before, 0, 100));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("prepare_heap keeps one malloc arena under an address-space limit") {
  // Each thread arena reserves 64 MiB of address space; under ulimit -v whether a mesh fits
  // must not depend on which threads made one (heap_setup.h).
  const int without = arenas_added(false);
  if (without <= 0) {
    MESSAGE("no thread arena seen without prepare_heap (not glibc's malloc, or arenas left free "
            "by earlier cases in this process): nothing to compare");
    return;
  }
  CHECK(arenas_added(true) == 0);
}
#endif
