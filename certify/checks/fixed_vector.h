// SPDX-License-Identifier: AGPL-3.0-or-later
// A vector of at most N elements kept in place (no heap): the boundary filter's temporaries
// (embedding_filter.cpp), whose sizes the degree bounds (kMaxCertifyDegree). Allocating them
// was about a fifth of the boundary check's time (malloc and free in its profile, issue 14).
// Elements are constructed as they are added, not N at a time. Growing past N throws
// std::length_error: a bound that is wrong fails loudly, never silently.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>

namespace bzg::certify {

template <class T, std::size_t N>
class FixedVector {
  static_assert(std::is_trivially_destructible_v<T> && std::is_trivially_copyable_v<T>,
                "FixedVector holds plain values");

 public:
  FixedVector() {}  // NOLINT: the elements are constructed as they are added
  explicit FixedVector(std::size_t size) { resize(size); }
  FixedVector(const FixedVector& o) : size_(o.size_) {
    std::uninitialized_copy(o.begin(), o.end(), items_);
  }
  FixedVector& operator=(const FixedVector& o) {
    size_ = o.size_;
    std::uninitialized_copy(o.begin(), o.end(), items_);
    return *this;
  }

  void push_back(const T& x) {
    if (size_ == N) throw std::length_error("FixedVector: capacity exceeded");
    std::construct_at(items_ + size_++, x);
  }
  void resize(std::size_t size) {
    if (size > N) throw std::length_error("FixedVector: capacity exceeded");
    for (std::size_t i = size_; i < size; ++i) std::construct_at(items_ + i);
    size_ = size;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& front() { return items_[0]; }
  T& back() { return items_[size_ - 1]; }
  const T& front() const { return items_[0]; }
  const T& back() const { return items_[size_ - 1]; }
  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T* begin() { return items_; }
  T* end() { return items_ + size_; }
  const T* begin() const { return items_; }
  const T* end() const { return items_ + size_; }
  operator std::span<const T>() const { return {items_, size_}; }  // NOLINT: as a vector's

  friend bool operator==(const FixedVector& a, const FixedVector& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator<(const FixedVector& a, const FixedVector& b) {  // lexicographic
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  union {
    T items_[N];  // the first size_ constructed
  };
  std::size_t size_ = 0;
};

}  // namespace bzg::certify
