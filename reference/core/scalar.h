// SPDX-License-Identifier: AGPL-3.0-or-later
// The exact number type of reference/: GMP rationals (DEVELOPERS.md, "Exact").
#pragma once

#include <gmpxx.h>

namespace bzg {

// Every coordinate, parameter and coefficient in reference/ is an exact rational.
using Scalar = mpq_class;

// num / den in canonical form. Use this, never Scalar(num, den): GMP does not canonicalize
// that constructor, and arithmetic and == on non-canonical rationals are wrong.
inline Scalar rational(long num, long den) {
  Scalar q{mpz_class(num), mpz_class(den)};
  q.canonicalize();
  return q;
}

}  // namespace bzg
