// SPDX-License-Identifier: AGPL-3.0-or-later
// Exact integer directions for sign tests: a rational vector v != 0 scaled by the positive
// factor lcm(denominators) / gcd(numerators) to the primitive integer vector on its ray.
// Signs of dot(v, cross(b, r)) = det(v, b, r) do not change under positive scaling of v, b
// and r, so tangent_planes (Sec. 4.1.1) can decide every side test on these integers
// without rational canonicalisation (no gcd per product). Exact: 128-bit integers when every
// coordinate of the set has |c| < 2^40 (then |det| < 3 * 2^121 < 2^127), GMP integers otherwise.
#pragma once

#include <array>
#include <vector>

#include "reference/core/vec3.h"

namespace bzg {

struct PrimitiveDirection {
  mpz_class x, y, z;
  friend bool operator==(const PrimitiveDirection&, const PrimitiveDirection&) = default;
};

// The primitive integer vector on the ray of v; (0, 0, 0) for v = 0.
PrimitiveDirection primitive_direction(const Vec3& v);

// Whether no det(v, b, r) is negative, and whether none is positive (both when all are 0).
struct DirectionSides {
  bool positive = true, negative = true;
};

// A set of directions with exact signs of det(v, b, r) for members v, b, r (indices).
class DirectionSet {
 public:
  explicit DirectionSet(std::vector<PrimitiveDirection> dirs);
  std::size_t size() const { return dirs_.size(); }
  const PrimitiveDirection& operator[](std::size_t i) const { return dirs_[i]; }
  // Whether b x r = 0, for members b, r.
  bool parallel(std::size_t b, std::size_t r) const;
  // The sides of the plane with normal b x r on which the members v in [first, last) lie;
  // stops early once both flags are false.
  DirectionSides sides(std::size_t b, std::size_t r, std::size_t first, std::size_t last) const;

 private:
  std::vector<PrimitiveDirection> dirs_;
  bool small_ = true;  // every coordinate below 2^40 in magnitude: __int128 is exact
  std::vector<std::array<__int128, 3>> wide_;
};

}  // namespace bzg
