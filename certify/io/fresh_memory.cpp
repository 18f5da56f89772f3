// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/fresh_memory.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <new>

namespace bzg {

namespace {

// Below kFreshMemoryBytes, a plain mapping: a huge page would be mostly zeros written for
// nothing.
bool huge(std::size_t bytes) {
  return bytes >= kFreshMemoryBytes;
}

// The length kept of map_fresh(bytes): with huge pages, whole ones, so the last one can be
// huge too.
std::size_t kept_length(std::size_t bytes) {
  return huge(bytes) ? huge_page_ceil(bytes) : bytes;
}

}  // namespace

void* map_fresh(std::size_t bytes) {
  if (bytes == 0 || bytes > SIZE_MAX - 2 * kHugePageBytes) throw std::bad_alloc();
  if (!huge(bytes)) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return p;
  }
  const std::size_t kept = kept_length(bytes);
  // One huge page more than kept, so that an aligned start lies inside; the rest is given back.
  const std::size_t mapped = kept + kHugePageBytes;
  void* raw = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = huge_page_ceil(start);
  if (aligned > start) ::munmap(raw, aligned - start);
  if (aligned + kept < start + mapped)
    ::munmap(reinterpret_cast<void*>(aligned + kept), start + mapped - (aligned + kept));
  void* p = reinterpret_cast<void*>(aligned);
  ::madvise(p, kept, MADV_HUGEPAGE);  // advice only: without huge pages, 4 KiB pages
  // Kernels before 5.14 do not know MADV_POPULATE_WRITE (EINVAL), and a signal can interrupt it
  // (EINTR): the pages are then faulted in as they are first written. ENOMEM means the memory
  // is not there.
  if (::madvise(p, kept, MADV_POPULATE_WRITE) != 0 && errno == ENOMEM) {
    ::munmap(p, kept);
    throw std::bad_alloc();
  }
  return p;
}

void unmap_fresh(void* p, std::size_t bytes) noexcept {
  ::munmap(p, kept_length(bytes));
}

}  // namespace bzg
