// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators for the certifier's inputs: Bezier tetrahedra as raw control nets
// (certify::ElementNet), built without reference/ so certifier tests stay independent of the
// mesher. Elements are affine lattice tetrahedra (possibly inverted or flat) whose control
// points are perturbed by a random amount, which yields regular, irregular and near-singular
// elements of every degree.
#pragma once

#include <rapidcheck.h>

#include <ostream>

#include "certify/bernstein/simplex.h"
#include "certify/checks/element.h"

namespace bzg::certify {

inline std::ostream& operator<<(std::ostream& os, const ElementNet& e) {
  os << "ElementNet(degree " << e.degree << ":";
  for (const RawPoint& p : e.points) os << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return os << ')';
}

namespace gen {

inline mpq_class rational(long num, long den) {
  mpq_class q{mpz_class(num), mpz_class(den)};
  q.canonicalize();
  return q;
}

// The degree-n net of the affine map with corners c0 (p_000), c1 (p_n00), c2 (p_0n0), c3 (p_00n).
inline ElementNet affine_element(int n, const std::array<RawPoint, 4>& c) {
  ElementNet e{n, {}};
  for_each_index4(n, [&](const Index4& a) {
    RawPoint p;
    for (std::size_t k = 0; k < 3; ++k)
      p[k] = (a[3] * c[0][k] + a[0] * c[1][k] + a[1] * c[2][k] + a[2] * c[3][k]) / n;
    e.points.push_back(p);
  });
  return e;
}

inline rc::Gen<RawPoint> small_point(int range, int den) {
  return rc::gen::exec([=] {
    RawPoint p;
    for (auto& x : p) x = rational(*rc::gen::inRange(-range, range + 1), den);
    return p;
  });
}

// Degree in [min_degree, max_degree]; corners near the unit tetrahedron (so mostly positive,
// sometimes flat or inverted), every control point moved by up to `scale`/16 per coordinate.
inline rc::Gen<ElementNet> perturbed_element(int min_degree, int max_degree) {
  return rc::gen::exec([=] {
    const int n = *rc::gen::inRange(min_degree, max_degree + 1);
    std::array<RawPoint, 4> c{RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0},
                              RawPoint{0, 0, 1}};
    for (auto& corner : c) {
      const RawPoint d = *small_point(4, 8);
      for (std::size_t k = 0; k < 3; ++k) corner[k] += d[k];
    }
    ElementNet e = affine_element(n, c);
    const int scale = *rc::gen::element(0, 1, 2, 4);
    for (RawPoint& p : e.points) {
      const RawPoint d = *small_point(scale, 16);
      for (std::size_t k = 0; k < 3; ++k) p[k] += d[k];
    }
    return e;
  });
}

}  // namespace gen
}  // namespace bzg::certify
