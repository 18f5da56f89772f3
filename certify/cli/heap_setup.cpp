// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/cli/heap_setup.h"

#include <cstddef>

#if defined(__GLIBC__) && defined(__linux__) && __GLIBC_PREREQ(2, 33)
#define BZG_GLIBC_HEAP 1
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace bzg::certify {

#ifdef BZG_GLIBC_HEAP
namespace {
constexpr std::size_t kHeapPadBytes = std::size_t{64} << 20;  // a 20 MB mesh's arrays fit
// Blocks below this come from the heap (glibc's largest allowed threshold), so the view's and
// the checks' large arrays land in advised memory rather than in fresh 4 KiB-page mappings.
constexpr std::size_t kMmapThresholdBytes = std::size_t{32} << 20;
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kProbeBytes = std::size_t{64} << 10;
}  // namespace
#endif

void prepare_heap() {
#ifdef BZG_GLIBC_HEAP
  if (::mallopt(M_TOP_PAD, static_cast<int>(kHeapPadBytes)) == 0 ||
      ::mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThresholdBytes)) == 0)
    return;
  // A block larger than the heap's free top (keepcost) makes glibc grow the heap now, by the
  // pad; the whole huge pages between the block and the new top are then advised. A failed
  // sbrk (a memory limit) leaves glibc to its mmap fallback, and this to nothing.
  const std::size_t free_top = ::mallinfo2().keepcost;
  if (free_top >= kMmapThresholdBytes - kProbeBytes) return;
  void* probe = std::malloc(free_top + kProbeBytes);
  if (probe == nullptr) return;
  const auto at = reinterpret_cast<std::uintptr_t>(probe);
  void* top = ::sbrk(0);
  const auto end = reinterpret_cast<std::uintptr_t>(top);
  // Only a probe just below the break lies in the heap glibc grew: another allocator (a
  // sanitizer's) keeps its blocks elsewhere, and nothing else is advised then.
  const bool in_heap = top != reinterpret_cast<void*>(-1) && at < end &&
                       end - at <= free_top + kProbeBytes + kHeapPadBytes + kHugePage;
  const std::uintptr_t lo = (at + kHugePage - 1) / kHugePage * kHugePage;
  const std::uintptr_t hi = end / kHugePage * kHugePage;
  if (in_heap && hi > lo) ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  std::free(probe);
#endif
}

}  // namespace bzg::certify
