// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact reading of numbers from text: a decimal token is the rational it denotes, not the
// nearest double ("0.1" is exactly 1/10, and so is "1E-1"). "p/q" is accepted as an
// extension, so exact files round-trip. NaN, infinities and anything else are rejected.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

namespace bzg {

// Decimal exponents beyond this magnitude are rejected: 1e999999999 would need gigabytes of
// digits exactly, and no geometry in a patch file needs them.
constexpr int kMaxDecimalExponent = 1000;
// Longest numeric token accepted, in characters.
constexpr std::size_t kMaxNumberLength = 4096;

struct ParsedNumber {
  bool ok = false;
  mpq_class value;
  std::string error;  // why not, when !ok; names the token
};

// Grammar: [+-]? (digits ('.' digits?)? | '.' digits) ([eE] [+-]? digits)?
//        | [+-]? digits '/' digits   (denominator non-zero)
ParsedNumber parse_exact_number(std::string_view token);

// A non-negative decimal integer without sign, point or exponent, at most max_value.
struct ParsedCount {
  bool ok = false;
  long long value = 0;
  std::string error;
};
ParsedCount parse_count(std::string_view token, long long max_value);

// The token made printable for a one-line message: control bytes as \xNN, at most 24 chars.
std::string printable_token(std::string_view token);

}  // namespace bzg
