// SPDX-License-Identifier: AGPL-3.0-or-later
// BulkVector: a std::vector for the reader's large arrays (node coordinates, element nodes).
// Issue 14: on this kind of (virtual) machine fresh memory is slow to touch (fresh_memory.h),
// and reading a 20 MB mesh touched some 15,000 fresh 4 KiB pages one fault at a time. Blocks
// of kFreshMemoryBytes and more come from map_fresh (huge pages, populated in one call);
// elements are default-initialised, so resize() does not first write zeros over what the
// reader's threads then write.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "certify/io/fresh_memory.h"

namespace bzg {

template <class T>
struct BulkAllocator {
  using value_type = T;
  BulkAllocator() = default;
  template <class U>
  BulkAllocator(const BulkAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
    if (n * sizeof(T) < kFreshMemoryBytes) return std::allocator<T>().allocate(n);
    return static_cast<T*>(map_fresh(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kFreshMemoryBytes)
      std::allocator<T>().deallocate(p, n);
    else
      unmap_fresh(p, n * sizeof(T));
  }
  // resize(n) default-initialises: trivial elements are left as they are.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const BulkAllocator&, const BulkAllocator&) { return true; }
  friend bool operator!=(const BulkAllocator&, const BulkAllocator&) { return false; }
};

template <class T>
using BulkVector = std::vector<T, BulkAllocator<T>>;

// Room for `more` elements after the last: at least double the capacity when it grows, so that
// many small reservations (a file of many small element blocks) cost amortized constant time
// each. reserve(size() + more) reallocated to the exact size every time: the token reader
// took quadratic time on a file of many small tetrahedron blocks (20,000 blocks of one
// element: 0.27 s, now 0.006 s).
template <class V>
void reserve_more(V& v, std::size_t more) {
  const std::size_t needed = v.size() + more;
  if (needed > v.capacity()) v.reserve(std::max(needed, 2 * v.capacity()));
}

}  // namespace bzg
