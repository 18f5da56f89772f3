// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/facets.h"

#include <algorithm>
#include <map>

#include "certify/bernstein/simplex.h"
#include "certify/checks/mesh_view.h"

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

void facet_ids(const MeshView& mesh, std::size_t e, int f, std::vector<std::uint32_t>& out) {
  const int n = mesh.degree(e);
  const std::uint32_t* ids = mesh.ids(e);
  out.resize(simplex2_count(n));
  for (int b = 0; b <= n; ++b)
    for (int a = 0; a + b <= n; ++a) out[simplex2_index(n, a, b)] = ids[facet_point(n, f, a, b)];
}

namespace {

// matching_sign on ids: the sign of the re-indexing that maps b onto a, or 0 if none does.
int matching_sign_ids(const std::vector<std::uint32_t>& a, std::vector<std::uint32_t>& b, int n,
                      std::vector<std::uint32_t>& scratch) {
  if (a.size() != b.size()) return 0;
  for (int flip = 0; flip < 2; ++flip) {
    for (int r = 0; r < 3; ++r) {
      if (b == a) return flip ? -1 : 1;
      scratch.resize(b.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i + j <= n; ++i) scratch[simplex2_index(n, i, j)] = b[simplex2_index(n, n - i - j, i)];
      b.swap(scratch);
    }
    scratch.resize(b.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) scratch[simplex2_index(n, i, j)] = b[simplex2_index(n, j, i)];
    b.swap(scratch);
  }
  return 0;
}

struct IdFacet {
  std::array<std::uint32_t, 3> corners;  // sorted
  std::uint32_t element;
  int facet;
};

}  // namespace

FacetCheck check_facets(const MeshView& mesh) {
  std::vector<IdFacet> all;
  all.reserve(4 * mesh.size());
  for (std::size_t e = 0; e < mesh.size(); ++e) {
    const int n = mesh.degree(e);
    for (int f = 0; f < 4; ++f) {
      std::array<std::uint32_t, 3> c{mesh.ids(e)[facet_point(n, f, 0, 0)],
                                     mesh.ids(e)[facet_point(n, f, n, 0)],
                                     mesh.ids(e)[facet_point(n, f, 0, n)]};
      std::sort(c.begin(), c.end());
      all.push_back(IdFacet{c, static_cast<std::uint32_t>(e), f});
    }
  }
  std::sort(all.begin(), all.end(), [](const IdFacet& x, const IdFacet& y) {
    return x.corners != y.corners ? x.corners < y.corners
                                  : std::make_pair(x.element, x.facet) < std::make_pair(y.element, y.facet);
  });
  FacetCheck out;
  std::vector<std::uint32_t> ia, ib, scratch;
  for (std::size_t g = 0; g < all.size();) {
    std::size_t end = g;
    while (end < all.size() && all[end].corners == all[g].corners) ++end;
    const IdFacet& a = all[g];
    const std::size_t count = end - g;
    if (count == 1) {
      out.boundary.push_back(BoundaryFacet{a.element, a.facet});
    } else if (count > 2) {
      out.failures.push_back(FacetFailure{mesh.tag(a.element), mesh.tag(all[g + 2].element), a.facet,
                                          "facet shared by " + std::to_string(count) + " elements"});
    } else {
      const IdFacet& b = all[g + 1];
      facet_ids(mesh, a.element, a.facet, ia);
      facet_ids(mesh, b.element, b.facet, ib);
      const int sign = mesh.degree(a.element) == mesh.degree(b.element)
                           ? matching_sign_ids(ia, ib, mesh.degree(a.element), scratch)
                           : 0;
      if (sign == 0)
        out.failures.push_back(FacetFailure{mesh.tag(a.element), mesh.tag(b.element), a.facet,
                                            "shared facet with different control points (not C0)"});
      else if (outward_sign(a.facet) * outward_sign(b.facet) * sign != -1)
        out.failures.push_back(FacetFailure{mesh.tag(a.element), mesh.tag(b.element), a.facet,
                                            "both elements on the same side of their shared facet"});
      else
        ++out.interior;
    }
    g = end;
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
