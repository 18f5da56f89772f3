// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators of closed curved polyhedra for Algorithm 1's loop: the octahedron with
// corners +-e_i whose quadratic faces bulge out, each middle control point f (a + b) between
// corners a and b (fixtures/octahedron_quadratic.bv has f = 7/10), with f drawn per edge, each
// face randomly reversed and re-indexed, and the whole moved by a random rational rotation.
// Every f in [11/20, 4/5] gives a valid input (Sec. 3.2): each face is a graph over the plane
// x_1 + x_2 + x_3 = const of its octant's corners, the faces meet only along the octant
// boundaries, and the angle between neighbours stays positive; the property test checks
// validity with bzg validate's code anyway.
#pragma once

#include <rapidcheck.h>

#include <array>
#include <map>
#include <utility>
#include <vector>

#include "generators/guard_generators.h"

namespace bzg::gen {

struct ClosedPolyhedron {
  std::vector<BezierTriangle> patches;
  std::vector<Scalar> bulges;  // f per octahedron edge, for the report
};

inline std::ostream& operator<<(std::ostream& os, const ClosedPolyhedron& c) {
  os << "ClosedPolyhedron(bulges";
  for (const Scalar& f : c.bulges) os << ' ' << f;
  os << ")\n";
  for (const BezierTriangle& p : c.patches) os << "  " << p << '\n';
  return os;
}

inline rc::Gen<ClosedPolyhedron> curved_octahedron() {
  return rc::gen::exec([] {
    const std::array<Scalar, 6> choices{rational(11, 20), rational(3, 5), rational(13, 20), rational(7, 10),
                                        rational(3, 4), rational(4, 5)};
    const auto rot = rational_rotation(rational(*rc::gen::inRange(-6, 7), 5), rational(*rc::gen::inRange(-6, 7), 5),
                                       rational(*rc::gen::inRange(-6, 7), 5));
    ClosedPolyhedron out;
    std::map<std::pair<int, int>, Scalar> bulge;  // by corner pair (corner = 2 axis + sign)
    const auto corner = [](int c) {
      Vec3 v;
      const Scalar s = c % 2 == 0 ? 1 : -1;
      (c / 2 == 0 ? v.x : c / 2 == 1 ? v.y : v.z) = s;
      return v;
    };
    const auto f_of = [&](int a, int b) -> Scalar {
      const auto key = std::minmax(a, b);
      auto it = bulge.find(key);
      if (it == bulge.end()) {
        it = bulge.emplace(key, choices[static_cast<std::size_t>(*rc::gen::inRange(0, 6))]).first;
        out.bulges.push_back(it->second);
      }
      return it->second;
    };
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 0; sy < 2; ++sy)
        for (int sz = 0; sz < 2; ++sz) {
          std::array<int, 3> c{sx, 2 + sy, 4 + sz};
          // Outward orientation: (b - a) x (c - a) along (+-1, +-1, +-1).
          if ((sx + sy + sz) % 2 == 1) std::swap(c[1], c[2]);
          auto p = BezierTriangle::filled(2, Vec3{});
          p.at(0, 0) = corner(c[0]);
          p.at(2, 0) = corner(c[1]);
          p.at(0, 2) = corner(c[2]);
          p.at(1, 0) = f_of(c[0], c[1]) * (corner(c[0]) + corner(c[1]));
          p.at(1, 1) = f_of(c[1], c[2]) * (corner(c[1]) + corner(c[2]));
          p.at(0, 1) = f_of(c[0], c[2]) * (corner(c[0]) + corner(c[2]));
          if (*rc::gen::arbitrary<bool>()) p = reverse(p);
          p = rotated(p, *rc::gen::inRange(0, 3));
          for_each_triangle_index(2, [&](int i, int j) { p.at(i, j) = gen::apply(rot, p.at(i, j)); });
          out.patches.push_back(std::move(p));
        }
    return out;
  });
}

}  // namespace bzg::gen
