// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/facets.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/simplex.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/parallel_jobs.h"

namespace bzg::certify {

namespace {

using Key = std::array<RawPoint, 3>;

struct KeyLess {
  bool operator()(const Key& a, const Key& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), point_less);
  }
};

Key corner_key(const std::vector<RawPoint>& t, int n) {
  Key k{t[simplex2_index(n, 0, 0)], t[simplex2_index(n, n, 0)], t[simplex2_index(n, 0, n)]};
  std::sort(k.begin(), k.end(), point_less);
  return k;
}

struct FacetRef {
  std::size_t element;
  int facet;
};

// The sign of the re-indexing that maps b onto a, or 0 if none does.
int matching_sign(const std::vector<RawPoint>& a, std::vector<RawPoint> b, int n) {
  for (int flip = 0; flip < 2; ++flip) {
    for (int r = 0; r < 3; ++r) {
      if (b == a) return flip ? -1 : 1;
      b = rotate_triangle(b, n);
    }
    b = reverse_triangle(b, n);
  }
  return 0;
}

}  // namespace

bool point_less(const RawPoint& a, const RawPoint& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

std::vector<RawPoint> element_facet(const ElementNet& e, int f) {
  const int n = e.degree;
  std::vector<RawPoint> out(simplex2_count(n));
  for (int b = 0; b <= n; ++b)
    for (int a = 0; a + b <= n; ++a) {
      Index4 idx{0, 0, 0, 0};
      if (f == 0) idx = {0, a, b, n - a - b};
      if (f == 1) idx = {a, 0, b, n - a - b};
      if (f == 2) idx = {a, b, 0, n - a - b};
      if (f == 3) idx = {n - a - b, a, b, 0};
      out[simplex2_index(n, a, b)] = e.points[simplex3_index(n, idx)];
    }
  return out;
}

std::size_t facet_point(int n, int f, int a, int b) {
  Index4 idx{0, 0, 0, 0};
  if (f == 0) idx = {0, a, b, n - a - b};
  if (f == 1) idx = {a, 0, b, n - a - b};
  if (f == 2) idx = {a, b, 0, n - a - b};
  if (f == 3) idx = {n - a - b, a, b, 0};
  return simplex3_index(n, idx);
}

const std::vector<std::uint32_t>& facet_points(int n, int f) {
  // Per degree 1..kMaxCertifyDegree and facet: facet_point in triangle storage order, built
  // once (thread-safe static initialization), as jacobian.h's product tables.
  static const auto tables = [] {
    std::array<std::array<std::vector<std::uint32_t>, 4>, kMaxCertifyDegree + 1> t;
    for (int d = 1; d <= kMaxCertifyDegree; ++d)
      for (int g = 0; g < 4; ++g) {
        auto& out = t[static_cast<std::size_t>(d)][static_cast<std::size_t>(g)];
        out.resize(simplex2_count(d));
        for (int b = 0; b <= d; ++b)
          for (int a = 0; a + b <= d; ++a)
            out[simplex2_index(d, a, b)] = static_cast<std::uint32_t>(facet_point(d, g, a, b));
      }
    return t;
  }();
  if (n < 1 || n > kMaxCertifyDegree || f < 0 || f > 3)
    throw std::invalid_argument("facet_points: degree or facet out of range");
  return tables[static_cast<std::size_t>(n)][static_cast<std::size_t>(f)];
}

void facet_ids(const MeshView& mesh, std::size_t e, int f, std::vector<std::uint32_t>& out) {
  const std::uint32_t* ids = mesh.ids(e);
  const std::vector<std::uint32_t>& points = facet_points(mesh.degree(e), f);
  out.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = ids[points[i]];
}

namespace {

// A facet by its sorted corner ids, packed so that sorting compares two integers: (c0, c1)
// and (c2, element * 4 + facet), each field 32 bits. Ties in the corners are broken by element and facet, so the
// order, and every verdict, is the same on any number of threads.
struct IdFacet {
  std::uint64_t corners01, rest;
  std::uint32_t corner0() const { return static_cast<std::uint32_t>(corners01 >> 32); }
  std::uint32_t corner1() const { return static_cast<std::uint32_t>(corners01 & 0xffffffffu); }
  std::uint32_t corner2() const { return static_cast<std::uint32_t>(rest >> 32); }
  std::uint32_t element() const { return static_cast<std::uint32_t>((rest & 0xffffffffu) >> 2); }
  int facet() const { return static_cast<int>(rest & 3u); }
  bool same_corners(const IdFacet& o) const {
    return corners01 == o.corners01 && corner2() == o.corner2();
  }
  bool operator<(const IdFacet& o) const {
    return corners01 != o.corners01 ? corners01 < o.corners01 : rest < o.rest;
  }
};

// The facet-pair verdict of two facets with the same corners.
enum class PairVerdict { Interior, NotC0, SameSide };

// matching_sign_ids on the stack (a facet has at most simplex2_count(kMaxCertifyDegree) ids).
using FacetIds = std::array<std::uint32_t, simplex2_count(kMaxCertifyDegree)>;

void fill_facet_ids(const MeshView& mesh, std::size_t e, int f, FacetIds& out) {
  const std::uint32_t* ids = mesh.ids(e);
  const std::vector<std::uint32_t>& points = facet_points(mesh.degree(e), f);
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = ids[points[i]];
}

// The six re-indexings of a net of degree n, in matching_sign's order (three rotations, then
// the reversal and its three rotations): entry k maps position i of the re-indexed net to the
// position of the original it takes, so that a candidate is compared without being built.
using Reindexing = std::array<std::uint8_t, simplex2_count(kMaxCertifyDegree)>;

const std::array<Reindexing, 6>& reindexings(int n) {
  static const auto tables = [] {
    std::array<std::array<Reindexing, 6>, kMaxCertifyDegree + 1> t{};
    for (int d = 1; d <= kMaxCertifyDegree; ++d) {
      Reindexing b{};
      for (std::size_t i = 0; i < simplex2_count(d); ++i) b[i] = static_cast<std::uint8_t>(i);
      Reindexing scratch{};
      for (int flip = 0; flip < 2; ++flip) {
        for (int r = 0; r < 3; ++r) {
          t[static_cast<std::size_t>(d)][static_cast<std::size_t>(3 * flip + r)] = b;
          for (int j = 0; j <= d; ++j)
            for (int i = 0; i + j <= d; ++i)
              scratch[simplex2_index(d, i, j)] = b[simplex2_index(d, d - i - j, i)];
          b = scratch;
        }
        for (int j = 0; j <= d; ++j)
          for (int i = 0; i + j <= d; ++i)
            scratch[simplex2_index(d, i, j)] = b[simplex2_index(d, j, i)];
        b = scratch;
      }
    }
    return t;
  }();
  return tables[static_cast<std::size_t>(n)];
}

// matching_sign on ids: the first re-indexing of b that equals a, +1 for a rotation and -1 for
// a reversed one. The corners are compared first: two facets of one group have the same
// corner ids, so for a facet with three distinct corners one candidate at most passes them.
int matching_sign_ids(const FacetIds& a, const FacetIds& b, int n) {
  const std::size_t size = simplex2_count(n);
  const std::array<std::size_t, 3> corners{simplex2_index(n, 0, 0), simplex2_index(n, n, 0),
                                           simplex2_index(n, 0, n)};
  const auto& maps = reindexings(n);
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const Reindexing& m = maps[k];
    const auto same = [&](std::size_t i) { return a[i] == b[m[i]]; };
    if (!std::all_of(corners.begin(), corners.end(), same)) continue;
    bool all = true;
    for (std::size_t i = 0; i < size && all; ++i) all = same(i);
    if (all) return k < 3 ? 1 : -1;
  }
  return 0;
}

// all sorted by std::less<IdFacet>. The ids of a view are numbered from 0 (mesh_view.h), so
// they are small integers: a radix sort with whole ids as digits, stable counting sorts by the
// third, the second and then the least corner, three linear passes. `all` starts in (element,
// facet) order, which is operator<'s tie-break, and stable passes keep it. As a comparison
// sort this was the check's largest cost (5 ms of 11 on the 20,375-element order-2 sphere, one
// thread). Sparse ids (a view of another numbering) take the comparison sort: the same order.
void sort_by_corners(std::vector<IdFacet>& all, Workers& workers) {
  std::uint32_t most = 0;
  for (const IdFacet& f : all) most = std::max(most, f.corner2());
  // A view's ids number its points: at most simplex3_count(kMaxCertifyDegree) = 120 per
  // element, 30 per facet. Up to this many counts a facet, the table is worth it.
  constexpr std::size_t kDenseFactor = simplex3_count(kMaxCertifyDegree) / 4 + 2;
  if (most >= kDenseFactor * all.size()) {
    parallel_sort(all.begin(), all.end(), workers.size(), std::less<IdFacet>());
    return;
  }
  std::vector<IdFacet> other(all.size());
  std::vector<std::uint32_t> next(std::size_t{most} + 1);  // 4 * elements < 2^32 facets
  const auto pass = [&](auto digit) {
    std::fill(next.begin(), next.end(), 0);
    for (const IdFacet& f : all) ++next[digit(f)];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : next) sum += std::exchange(c, sum);
    for (const IdFacet& f : all) other[next[digit(f)]++] = f;
    all.swap(other);
  };
  pass([](const IdFacet& f) { return f.corner2(); });
  pass([](const IdFacet& f) { return f.corner1(); });
  pass([](const IdFacet& f) { return f.corner0(); });
}

PairVerdict pair_verdict(const MeshView& mesh, const IdFacet& a, const IdFacet& b) {
  const int n = mesh.degree(a.element());
  if (n != mesh.degree(b.element())) return PairVerdict::NotC0;
  FacetIds ia{}, ib{};
  fill_facet_ids(mesh, a.element(), a.facet(), ia);
  fill_facet_ids(mesh, b.element(), b.facet(), ib);
  const int sign = matching_sign_ids(ia, ib, n);
  if (sign == 0) return PairVerdict::NotC0;
  if (outward_sign(a.facet()) * outward_sign(b.facet()) * sign != -1) return PairVerdict::SameSide;
  return PairVerdict::Interior;
}

}  // namespace

// How far ahead the matching asks for a group's ids (measured: 4, 8 and 16 alike, 4 best).
constexpr std::size_t kPrefetchGroups = 4;

FacetCheck check_facets(const MeshView& mesh, unsigned threads) {
  Workers workers(threads);
  return check_facets(mesh, workers);
}

FacetCheck check_facets(const MeshView& mesh, Workers& workers) {
  // Element ids must fit the packing (element * 4 + facet in 32 bits, beside a 32-bit corner).
  constexpr std::size_t kMaxElements = std::size_t{1} << 30;
  if (mesh.size() >= kMaxElements)
    throw std::invalid_argument("check_facets: more than 2^30 elements");
  std::vector<IdFacet> all(4 * mesh.size());
  parallel_map<char>(mesh.size(), workers, [&](std::size_t e) -> char {
    const int n = mesh.degree(e);
    const std::uint32_t* ids = mesh.ids(e);
    for (int f = 0; f < 4; ++f) {
      const auto& points = facet_points(n, f);
      // Triangle storage order: (0, 0), (n, 0), (0, n) are its corners (simplex.h).
      std::array<std::uint32_t, 3> c{ids[points[simplex2_index(n, 0, 0)]],
                                     ids[points[simplex2_index(n, n, 0)]],
                                     ids[points[simplex2_index(n, 0, n)]]};
      std::sort(c.begin(), c.end());
      all[4 * e + static_cast<std::size_t>(f)] =
          IdFacet{(std::uint64_t{c[0]} << 32) | c[1],
                  (std::uint64_t{c[2]} << 32) | (std::uint64_t{e} << 2) | static_cast<std::uint64_t>(f)};
    }
    return 0;
  });
  sort_by_corners(all, workers);
  // Groups of equal corners; pairs are compared in parallel, in group order.
  std::vector<std::size_t> starts;
  for (std::size_t g = 0; g < all.size(); ++g)
    if (g == 0 || !all[g].same_corners(all[g - 1])) starts.push_back(g);
  starts.push_back(all.size());
  // The two elements of a group are anywhere in the mesh: their ids are asked for a few groups
  // ahead (a hint only), which took the matching from 2.0 to 1.55 ms on two threads (2.6 to
  // 2.4 on one) for the order-2 sphere.
  const auto prefetch = [&](std::size_t g) {
    if (g + 1 >= starts.size()) return;
    for (std::size_t k = starts[g]; k < starts[g + 1] && k < starts[g] + 2; ++k)
      __builtin_prefetch(mesh.ids(all[k].element()));
  };
  const auto verdicts = parallel_map<char>(starts.size() - 1, workers, [&](std::size_t i) -> char {
    prefetch(i + kPrefetchGroups);
    if (starts[i + 1] - starts[i] != 2) return 0;
    return static_cast<char>(pair_verdict(mesh, all[starts[i]], all[starts[i] + 1]));
  });
  FacetCheck out;
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
    const IdFacet& a = all[starts[i]];
    const std::size_t count = starts[i + 1] - starts[i];
    if (count == 1) {
      out.boundary.push_back(BoundaryFacet{a.element(), a.facet()});
    } else if (count > 2) {
      out.failures.push_back(FacetFailure{mesh.tag(a.element()), mesh.tag(all[starts[i] + 2].element()),
                                          a.facet(), "facet shared by " + std::to_string(count) + " elements"});
    } else {
      const IdFacet& b = all[starts[i] + 1];
      switch (static_cast<PairVerdict>(verdicts[i])) {
        case PairVerdict::NotC0:
          out.failures.push_back(FacetFailure{mesh.tag(a.element()), mesh.tag(b.element()), a.facet(),
                                              "shared facet with different control points (not C0)"});
          break;
        case PairVerdict::SameSide:
          out.failures.push_back(FacetFailure{mesh.tag(a.element()), mesh.tag(b.element()), a.facet(),
                                              "both elements on the same side of their shared facet"});
          break;
        case PairVerdict::Interior:
          ++out.interior;
          break;
      }
    }
  }
  return out;
}

int outward_sign(int f) { return (f == 1 || f == 3) ? 1 : -1; }

std::vector<RawPoint> rotate_triangle(const std::vector<RawPoint>& t, int n) {
  std::vector<RawPoint> out(t.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) out[simplex2_index(n, i, j)] = t[simplex2_index(n, n - i - j, i)];
  return out;
}

std::vector<RawPoint> reverse_triangle(const std::vector<RawPoint>& t, int n) {
  std::vector<RawPoint> out(t.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) out[simplex2_index(n, i, j)] = t[simplex2_index(n, j, i)];
  return out;
}

FacetCheck check_facets(const std::vector<ElementNet>& elements, const std::vector<std::size_t>& tags) {
  std::map<Key, std::vector<FacetRef>, KeyLess> by_corners;
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int f = 0; f < 4; ++f)
      by_corners[corner_key(element_facet(elements[e], f), elements[e].degree)].push_back(FacetRef{e, f});
  FacetCheck out;
  for (const auto& [key, refs] : by_corners) {
    if (refs.size() == 1) {
      out.boundary.push_back(BoundaryFacet{refs[0].element, refs[0].facet});
      continue;
    }
    const FacetRef& a = refs[0];
    const FacetRef& b = refs[1];
    if (refs.size() > 2) {
      out.failures.push_back(FacetFailure{tags[a.element], tags[refs[2].element], a.facet,
                                          "facet shared by " + std::to_string(refs.size()) + " elements"});
      continue;
    }
    const int n = elements[a.element].degree;
    const int sign = matching_sign(element_facet(elements[a.element], a.facet),
                                   element_facet(elements[b.element], b.facet), n);
    if (sign == 0) {
      out.failures.push_back(FacetFailure{tags[a.element], tags[b.element], a.facet,
                                          "shared facet with different control points (not C0)"});
    } else if (outward_sign(a.facet) * outward_sign(b.facet) * sign != -1) {
      out.failures.push_back(FacetFailure{tags[a.element], tags[b.element], a.facet,
                                          "both elements on the same side of their shared facet"});
    } else {
      ++out.interior;
    }
  }
  return out;
}

}  // namespace bzg::certify
