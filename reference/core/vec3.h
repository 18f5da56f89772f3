// SPDX-License-Identifier: AGPL-3.0-or-later
// Vec3: a point or vector of R^3 with exact rational coordinates.
#pragma once

#include <compare>
#include <iosfwd>

#include "reference/core/scalar.h"

namespace bzg {

struct Vec3 {
  Scalar x, y, z;

  Vec3() = default;
  Vec3(Scalar x_, Scalar y_, Scalar z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}

  Vec3& operator+=(const Vec3& o);
  Vec3& operator-=(const Vec3& o);
  Vec3& operator*=(const Scalar& s);

  friend bool operator==(const Vec3& a, const Vec3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
};

Vec3 operator+(Vec3 a, const Vec3& b);
Vec3 operator-(Vec3 a, const Vec3& b);
Vec3 operator-(Vec3 a);
Vec3 operator*(const Scalar& s, Vec3 a);
Vec3 operator*(Vec3 a, const Scalar& s);

Scalar dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
// det[a b c] = (a x b) . c: positive iff (a, b, c) is right-handed (Sec. 3.1.1, eq. 2).
Scalar det(const Vec3& a, const Vec3& b, const Vec3& c);
// |x| + |y| + |z|: the rational norm Sec. 4.7 normalises with.
Scalar norm_1(const Vec3& v);

// Lexicographic order on (x, y, z), for exact keyed containers (patch adjacency).
bool lex_less(const Vec3& a, const Vec3& b);
struct Vec3LexLess {
  bool operator()(const Vec3& a, const Vec3& b) const { return lex_less(a, b); }
};

// Prints exact rationals, e.g. (1/2, 0, -3).
std::ostream& operator<<(std::ostream& os, const Vec3& v);

}  // namespace bzg
