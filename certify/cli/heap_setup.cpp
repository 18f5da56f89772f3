// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/cli/heap_setup.h"

#include <cstddef>

#if defined(__GLIBC__) && defined(__linux__)
#if __GLIBC_PREREQ(2, 33)
#define BZG_GLIBC_HEAP 1
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#endif
#endif

#include "certify/io/fresh_memory.h"

namespace bzg::certify {

#ifdef BZG_GLIBC_HEAP
namespace {
constexpr std::size_t kHeapPadBytes = std::size_t{64} << 20;  // a 20 MB mesh's arrays fit
// Blocks below this come from the heap (glibc's largest allowed threshold), so the view's and
// the checks' large arrays land in advised memory rather than in fresh 4 KiB-page mappings.
constexpr std::size_t kMmapThresholdBytes = std::size_t{32} << 20;
constexpr std::size_t kProbeBytes = std::size_t{64} << 10;
constexpr std::size_t kFillerSlackBytes = 64;  // more than malloc's header and alignment
// glibc's own defaults (DEFAULT_TOP_PAD, DEFAULT_MMAP_THRESHOLD_MIN).
constexpr int kDefaultTopPad = 128 << 10;
constexpr std::size_t kDefaultMmapThreshold = std::size_t{128} << 10;

bool limited(int resource) {
  rlimit r{};
  return ::getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY;
}

// The user tuned malloc: then the heap is left as glibc sets it.
bool user_tuned() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.") != nullptr) return true;
  for (const char* name : {"MALLOC_TOP_PAD_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_ARENA_MAX"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

}  // namespace
#endif

void prepare_heap() {
#ifdef BZG_GLIBC_HEAP
  if (user_tuned()) return;
  if (limited(RLIMIT_AS) || limited(RLIMIT_DATA)) {
    // No pad: it would take headroom that small inputs need (the review of issue 14 found a
    // tiny mesh needing 82 MiB instead of 20). One arena: each thread arena glibc adds reserves
    // 64 MiB of address space, and which threads add one depends on scheduling (that review
    // saw the order-2 shell certified under 100 MiB, out of memory under 150, certified under
    // 180). Contention on one arena costs a little speed, under a limit only.
    ::mallopt(M_ARENA_MAX, 1);
    return;
  }
  if (::mallopt(M_TOP_PAD, static_cast<int>(kHeapPadBytes)) == 0) return;
  ::malloc_trim(0);  // what is free at the top goes back, so that a small block grows the heap
  // A block larger than the heap's free top (keepcost), yet below glibc's smallest mmap
  // threshold, makes glibc grow the heap now, by the pad; the whole huge pages between the
  // block and the new top are then advised.
  const std::size_t free_top = ::mallinfo2().keepcost;
  void* probe = free_top + kProbeBytes < kDefaultMmapThreshold ? std::malloc(free_top + kProbeBytes)
                                                               : nullptr;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  void* top = ::sbrk(0);
  const auto end = reinterpret_cast<std::uintptr_t>(top);
  // Only a probe just below the break lies in the heap glibc grew: another allocator (a
  // sanitizer's, valgrind's) keeps its blocks elsewhere, and nothing is advised then.
  const bool in_heap = probe != nullptr && top != reinterpret_cast<void*>(-1) && at < end &&
                       end - at <= free_top + kProbeBytes + kHeapPadBytes + kHugePageBytes;
  const std::uintptr_t lo = huge_page_ceil(at);
  const std::uintptr_t hi = end / kHugePageBytes * kHugePageBytes;
  const bool advised =
      in_heap && hi > lo && ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) == 0;
  std::free(probe);
  if (advised) {
    ::mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThresholdBytes));
    // The heap below the first advised huge page (up to 2 MiB) has 4 KiB pages, and the first
    // blocks asked for came from it: the reader's node arrays and the certificate's first
    // tables faulted in some 300 pages one by one (perf, order-2 sphere). A block that is
    // never touched (its header aside) and never freed fills it, so that later blocks start
    // in the advised pages. Address space only: its pages are never faulted in.
    // Volatile: GCC removes a malloc whose block is never used.
    [[maybe_unused]] static void* volatile below_huge_pages = nullptr;
    if (lo - at > kFillerSlackBytes) below_huge_pages = std::malloc(lo - at - kFillerSlackBytes);
  } else {
    ::mallopt(M_TOP_PAD, kDefaultTopPad);  // glibc's default again: nothing gained by the pad
  }
#endif
}

}  // namespace bzg::certify
