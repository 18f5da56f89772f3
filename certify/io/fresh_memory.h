// SPDX-License-Identifier: AGPL-3.0-or-later
// Fresh memory for the reader's large buffers (file_data.cpp, bulk_vector.h).
//
// Issue 14: on this kind of (virtual) machine, the first write to each fresh 4 KiB page costs
// about a microsecond or more even after the kernel has filled the page tables (MAP_POPULATE):
// writing 20 MB into fresh memory took 22-27 ms, the same write into memory already touched
// 2 ms. With transparent huge pages (2 MiB) the same 20 MB cost 3-4 ms, populating included.
// So large buffers are aligned to 2 MiB, huge pages are asked for (madvise MADV_HUGEPAGE; a
// no-op where the kernel has them off) and the kernel fills them in one call.
#pragma once

#include <cstddef>

namespace bzg {

// Buffers of this size and more are worth huge pages.
constexpr std::size_t kFreshMemoryBytes = std::size_t{1} << 20;

// A transparent huge page on x86-64 and on arm64 with 4 KiB pages (elsewhere the advice gains
// nothing, and the alignment costs nothing).
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// x rounded up to a whole number of huge pages (x <= SIZE_MAX - kHugePageBytes).
constexpr std::size_t huge_page_ceil(std::size_t x) {
  return (x + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

// At least `bytes` (> 0) of zeroed, readable and writable memory, populated, page-aligned
// (2 MiB-aligned from kFreshMemoryBytes on): throws
// std::bad_alloc when the kernel refuses the mapping or cannot populate it.
void* map_fresh(std::size_t bytes);

// Frees what map_fresh(bytes) returned, with the same `bytes`.
void unmap_fresh(void* p, std::size_t bytes) noexcept;

}  // namespace bzg
