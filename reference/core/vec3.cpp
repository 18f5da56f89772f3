// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/vec3.h"

#include <ostream>

namespace bzg {

Vec3& Vec3::operator+=(const Vec3& o) {
  x += o.x;
  y += o.y;
  z += o.z;
  return *this;
}

Vec3& Vec3::operator-=(const Vec3& o) {
  x -= o.x;
  y -= o.y;
  z -= o.z;
  return *this;
}

Vec3& Vec3::operator*=(const Scalar& s) {
  x *= s;
  y *= s;
  z *= s;
  return *this;
}

Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
Vec3 operator-(Vec3 a) { return a *= Scalar(-1); }
Vec3 operator*(const Scalar& s, Vec3 a) { return a *= s; }
Vec3 operator*(Vec3 a, const Scalar& s) { return a *= s; }

Scalar dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return Vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

Scalar det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(cross(a, b), c); }

Scalar norm_1(const Vec3& v) { return abs(v.x) + abs(v.y) + abs(v.z); }

bool lex_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

std::ostream& operator<<(std::ostream& os, const Vec3& v) {
  return os << '(' << v.x << ", " << v.y << ", " << v.z << ')';
}

}  // namespace bzg
