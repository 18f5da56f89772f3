// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/straight/free_boundary.h"

#include <algorithm>
#include <stdexcept>

#include "reference/elements/tet_disjoint.h"

namespace bzg {

namespace {

std::array<int, 4> weights(int n, int i, int j, int k) { return {n - i - j - k, i, j, k}; }

bool on_line(const Vec3& p, const Vec3& a, const Vec3& b) { return cross(b - a, p - a) == Vec3{}; }

// Lemma 6 for the control points of one facet (weight m zero): on the corners' plane, and on
// the corners' line where a second weight is zero.
bool flat(const BezierTet& h, const std::array<Vec3, 4>& c, int m) {
  const auto f = outward_facet(c, m);
  const Vec3 normal = cross(f[1] - f[0], f[2] - f[0]);
  bool ok = true;
  for_each_tet_index(h.degree(), [&](int i, int j, int k) {
    const auto w = weights(h.degree(), i, j, k);
    if (w[static_cast<std::size_t>(m)] != 0) return;
    const Vec3& p = h.at(i, j, k);
    if (dot(normal, p - f[0]) != 0) ok = false;
    for (int a = 0; a < 4; ++a)
      if (a != m && w[static_cast<std::size_t>(a)] == 0) {
        std::array<Vec3, 2> ends;
        int e = 0;
        for (int b = 0; b < 4; ++b)
          if (b != m && b != a) ends[static_cast<std::size_t>(e++)] = c[static_cast<std::size_t>(b)];
        if (!on_line(p, ends[0], ends[1])) ok = false;
      }
  });
  return ok;
}

}  // namespace

bool operator<(const LatticeKey& a, const LatticeKey& b) {
  return std::lexicographical_compare(a.terms.begin(), a.terms.end(), b.terms.begin(), b.terms.end(),
                                      [](const auto& x, const auto& y) {
                                        if (lex_less(x.first, y.first)) return true;
                                        if (lex_less(y.first, x.first)) return false;
                                        return x.second < y.second;
                                      });
}

LatticeKey lattice_key(const std::array<Vec3, 4>& corners, const std::array<int, 4>& w) {
  LatticeKey k;
  for (std::size_t a = 0; a < 4; ++a)
    if (w[a] > 0) k.terms.emplace_back(corners[a], w[a]);
  std::sort(k.terms.begin(), k.terms.end(), [](const auto& x, const auto& y) { return lex_less(x.first, y.first); });
  return k;
}

bool Vec3Less::operator()(const Vec3& a, const Vec3& b) const { return lex_less(a, b); }

std::array<bool, 4> free_corners(const std::array<Vec3, 4>& corners, const FreeBoundary& free) {
  std::array<bool, 4> out{};
  for (std::size_t a = 0; a < 4; ++a) out[a] = free.vertices.count(corners[a]) > 0;
  return out;
}

bool may_be_prescribed(const std::array<bool, 4>& free_corner, const std::array<int, 4>& w) {
  for (std::size_t a = 0; a < 4; ++a)
    if (w[a] > 0 && !free_corner[a]) return false;
  return true;
}

FacetKey facet_key(std::array<Vec3, 3> c) {
  std::sort(c.begin(), c.end(), [](const Vec3& a, const Vec3& b) { return lex_less(a, b); });
  return c;
}

bool FacetKeyLess::operator()(const FacetKey& a, const FacetKey& b) const {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                      [](const Vec3& x, const Vec3& y) { return lex_less(x, y); });
}

std::array<Vec3, 3> outward_facet(const std::array<Vec3, 4>& c, int m) {
  switch (m) {
    case 0: return {c[1], c[2], c[3]};
    case 1: return {c[0], c[3], c[2]};
    case 2: return {c[0], c[1], c[3]};
    case 3: return {c[0], c[2], c[1]};
  }
  throw std::invalid_argument("outward_facet: m must be 0..3");
}

FreeBoundary free_boundary(const std::vector<const BezierTet*>& elements) {
  FreeBoundary fb;
  if (elements.empty()) return fb;
  fb.degree = elements.front()->degree();
  struct Use {
    std::size_t element;
    int facet;
  };
  std::map<FacetKey, std::vector<Use>, FacetKeyLess> uses;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto c = linear_version(*elements[e]);
    for (int m = 0; m < 4; ++m) uses[facet_key(outward_facet(c, m))].push_back({e, m});
  }
  for (const auto& [key, list] : uses) {
    if (list.size() != 1) continue;
    const BezierTet& h = *elements[list.front().element];
    const int m = list.front().facet;
    const auto c = linear_version(h);
    fb.facets.push_back({outward_facet(c, m), list.front().element});
    for (const Vec3& v : fb.facets.back().corners) fb.vertices.insert(v);
    fb.keys.insert(key);
    if (!flat(h, c, m)) ++fb.not_flat;
    for_each_tet_index(h.degree(), [&](int i, int j, int k) {
      const auto w = weights(h.degree(), i, j, k);
      if (w[static_cast<std::size_t>(m)] == 0) fb.prescribed.emplace(lattice_key(c, w), h.at(i, j, k));
    });
  }
  return fb;
}

}  // namespace bzg
