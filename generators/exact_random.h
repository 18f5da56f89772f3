// SPDX-License-Identifier: AGPL-3.0-or-later
// Random sources for the patch generators (header-only, installed as bzg::generators).
//
// The shapes in patch_shapes.h are templates on a Source with one member
//   long in_range(long lo, long hi);   // uniform in [lo, hi), hi > lo
// so the same construction runs under RapidCheck (patch_generators.h: RcSource, shrinking and
// printed seeds) and in `bzg generate` (SplitMix64: the same seed gives byte-identical files on
// every machine). No std:: distribution is used anywhere: their output is implementation-defined.
#pragma once

#include <gmpxx.h>

#include <concepts>
#include <cstdint>
#include <stdexcept>

namespace bzg::patchgen {

template <class S>
concept Source = requires(S& s, long lo, long hi) {
  { s.in_range(lo, hi) } -> std::convertible_to<long>;
};

// SplitMix64 (Steele, Lea, Flood 2014; the public-domain reference by Vigna): one 64-bit state,
// defined on unsigned 64-bit arithmetic only, so it is the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // Uniform in [lo, hi) by rejection (no modulo bias): the accepted range is the largest
  // multiple of the span below 2^64.
  long in_range(long lo, long hi) {
    if (hi <= lo) throw std::invalid_argument("SplitMix64::in_range: empty range");
    const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % span;
    std::uint64_t x = next();
    while (x >= limit) x = next();
    return static_cast<long>(static_cast<std::uint64_t>(lo) + x % span);
  }

  // An independent stream for instance k of a run: the k-th output of a generator seeded by
  // seed, mixed once more, so instance k does not depend on how many draws instance k-1 made.
  static SplitMix64 stream(std::uint64_t seed, std::uint64_t k) {
    SplitMix64 s(seed ^ (0x632be59bd9b4e019ULL * (k + 1)));
    return SplitMix64(s.next());
  }

 private:
  std::uint64_t state_;
};

// p / q in lowest terms.
inline mpq_class rational(long p, long q) {
  mpq_class r{mpz_class(p), mpz_class(q)};
  r.canonicalize();
  return r;
}

// A rational k / den with den drawn from [1, max_den] and |k / den| <= bound (bound > 0).
template <Source S>
mpq_class rational_within(S& s, const mpq_class& bound, long max_den) {
  const long den = s.in_range(1, max_den + 1);
  const mpq_class reach = bound * den;
  const long top = mpz_class(reach.get_num() / reach.get_den()).get_si();  // floor, reach >= 0
  return rational(s.in_range(-top, top + 1), den);
}

}  // namespace bzg::patchgen
