// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators for the certifier's inputs: Bezier tetrahedra as raw control nets
// (certify::ElementNet), built without reference/ so certifier tests stay independent of the
// mesher. Elements are affine lattice tetrahedra (possibly inverted or flat) whose control
// points are perturbed by a random amount, which yields regular, irregular and near-singular
// elements of every degree.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <ostream>
#include <vector>

#include "certify/bernstein/simplex.h"
#include "certify/checks/element.h"

namespace bzg::certify {

// Tetrahedra given by point ids alone (the facet check's input, mesh_view.h): ids[e] holds
// simplex3_count(degree) ids in storage order.
struct IdMesh {
  int degree = 1;
  std::vector<std::vector<std::uint32_t>> ids;
};

inline std::ostream& operator<<(std::ostream& os, const IdMesh& m) {
  os << "IdMesh(degree " << m.degree << ":";
  for (const auto& e : m.ids) {
    os << " [";
    for (std::size_t k = 0; k < e.size(); ++k) os << (k ? " " : "") << e[k];
    os << ']';
  }
  return os << ')';
}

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

// Facets shared in every way the facet check tells apart. Element 0 has fresh ids; each later
// one is fresh, or a copy of an earlier element with its corners permuted (a random
// re-indexing, either orientation) that keeps one facet and, unless it stays a whole copy,
// takes fresh ids off that facet: a facet shared by two (or, for whole copies, three)
// elements, on opposite sides or the same side. Sometimes a kept facet's non-corner id is
// changed (not C0), sometimes a fresh element's first two corners share an id (a collapsed
// facet, so that several re-indexings match its corners). Ids are dense (0, 1, ...) or spread
// over the 32-bit range (the comparison-sort path of check_facets).
inline rc::Gen<IdMesh> id_mesh() {
  return rc::gen::exec([] {
    IdMesh m;
    m.degree = *rc::gen::element(1, 2, 3, 4, 5, 6, 7);  // every degree the certifier supports
    const int n = m.degree;
    const std::size_t count = simplex3_count(n);
    const bool sparse = *rc::gen::arbitrary<bool>();
    std::uint32_t next = 0;
    const auto fresh = [&] { return sparse ? next++ * 0x0fffffffu + 7u : next++; };
    const std::size_t elements = *rc::gen::inRange<std::size_t>(1, 16);
    for (std::size_t e = 0; e < elements; ++e) {
      std::vector<std::uint32_t> ids(count);
      const int kind = e == 0 ? 0 : *rc::gen::inRange(0, 4);
      if (kind == 0) {  // fresh, sometimes collapsed
        for (auto& id : ids) id = fresh();
        if (*rc::gen::inRange(0, 4) == 0) ids[simplex3_index(n, {n, 0, 0, 0})] = ids[0];
        m.ids.push_back(ids);
        continue;
      }
      const auto& from = m.ids[*rc::gen::inRange<std::size_t>(0, e)];
      std::array<int, 4> perm{0, 1, 2, 3};
      for (int k = 3; k > 0; --k) std::swap(perm[k], perm[*rc::gen::inRange(0, k + 1)]);
      for_each_index4(n, [&](const Index4& a) {
        Index4 b{};
        for (std::size_t k = 0; k < 4; ++k) b[static_cast<std::size_t>(perm[k])] = a[k];
        ids[simplex3_index(n, a)] = from[simplex3_index(n, b)];
      });
      if (kind != 1) {  // keep the facet with no weight on `keep` (storage a[keep] == 0)
        const auto keep = static_cast<std::size_t>(*rc::gen::inRange(0, 4));
        for_each_index4(n, [&](const Index4& a) {
          if (a[keep] != 0) ids[simplex3_index(n, a)] = fresh();
        });
        if (kind == 3 && n > 1) {  // not C0: a non-corner id of the kept facet changed
          std::vector<std::size_t> on_facet;
          for_each_index4(n, [&](const Index4& a) {
            if (a[keep] == 0 && std::count(a.begin(), a.end(), n) == 0)
              on_facet.push_back(simplex3_index(n, a));
          });
          ids[on_facet[*rc::gen::inRange<std::size_t>(0, on_facet.size())]] = fresh();
        }
      }
      m.ids.push_back(ids);
    }
    return m;
  });
}

}  // namespace gen
}  // namespace bzg::certify

namespace rc {
template <>
struct Arbitrary<bzg::certify::IdMesh> {
  static Gen<bzg::certify::IdMesh> arbitrary() { return bzg::certify::gen::id_mesh(); }
};
}  // namespace rc
