// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/primitive_direction.h"

namespace bzg {

namespace {

// |c| < 2^40 (mpz_sizeinbase is exact in base 2; it is 1 for c = 0).
bool small(const mpz_class& c) {
  return mpz_sizeinbase(c.get_mpz_t(), 2) <= 40;
}

// Only for small c, which fits a signed long (64 bits).
__int128 wide(const mpz_class& c) {
  return static_cast<__int128>(c.get_si());
}

void add_sign(DirectionSides& s, int sign) {
  if (sign < 0) s.positive = false;
  if (sign > 0) s.negative = false;
}

}  // namespace

PrimitiveDirection primitive_direction(const Vec3& v) {
  mpz_class l;
  mpz_lcm(l.get_mpz_t(), v.x.get_den_mpz_t(), v.y.get_den_mpz_t());
  mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.z.get_den_mpz_t());
  PrimitiveDirection d{v.x.get_num() * (l / v.x.get_den()), v.y.get_num() * (l / v.y.get_den()),
                       v.z.get_num() * (l / v.z.get_den())};
  mpz_class g;
  mpz_gcd(g.get_mpz_t(), d.x.get_mpz_t(), d.y.get_mpz_t());
  mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), d.z.get_mpz_t());
  if (g > 1) {
    mpz_divexact(d.x.get_mpz_t(), d.x.get_mpz_t(), g.get_mpz_t());
    mpz_divexact(d.y.get_mpz_t(), d.y.get_mpz_t(), g.get_mpz_t());
    mpz_divexact(d.z.get_mpz_t(), d.z.get_mpz_t(), g.get_mpz_t());
  }
  return d;
}

DirectionSet::DirectionSet(std::vector<PrimitiveDirection> dirs) : dirs_(std::move(dirs)) {
  for (const PrimitiveDirection& d : dirs_)
    small_ = small_ && small(d.x) && small(d.y) && small(d.z);
  if (!small_) return;
  for (const PrimitiveDirection& d : dirs_) wide_.push_back({wide(d.x), wide(d.y), wide(d.z)});
}

bool DirectionSet::parallel(std::size_t b, std::size_t r) const {
  if (small_) {
    const auto &u = wide_[b], &w = wide_[r];
    return u[1] * w[2] == u[2] * w[1] && u[2] * w[0] == u[0] * w[2] && u[0] * w[1] == u[1] * w[0];
  }
  const PrimitiveDirection &u = dirs_[b], &w = dirs_[r];
  return u.y * w.z == u.z * w.y && u.z * w.x == u.x * w.z && u.x * w.y == u.y * w.x;
}

DirectionSides DirectionSet::sides(std::size_t b, std::size_t r, std::size_t first,
                                   std::size_t last) const {
  DirectionSides s;
  if (small_) {
    const auto &u = wide_[b], &w = wide_[r];
    // |u_i w_j| < 2^80, so each coordinate of m = u x w is below 2^81 and |a . m| < 3 * 2^121.
    const std::array<__int128, 3> m{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                                    u[0] * w[1] - u[1] * w[0]};
    for (std::size_t v = first; v < last && (s.positive || s.negative); ++v) {
      const auto& a = wide_[v];
      const __int128 d = a[0] * m[0] + a[1] * m[1] + a[2] * m[2];
      add_sign(s, (d > 0) - (d < 0));
    }
    return s;
  }
  const PrimitiveDirection &u = dirs_[b], &w = dirs_[r];
  const mpz_class m0 = u.y * w.z - u.z * w.y, m1 = u.z * w.x - u.x * w.z,
                  m2 = u.x * w.y - u.y * w.x;
  for (std::size_t v = first; v < last && (s.positive || s.negative); ++v) {
    const PrimitiveDirection& a = dirs_[v];
    add_sign(s, sgn(mpz_class(a.x * m0 + a.y * m1 + a.z * m2)));
  }
  return s;
}

}  // namespace bzg
