// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/conformance.h"

#include <algorithm>
#include <map>
#include <set>

#include "certify/bernstein/simplex.h"
#include "certify/checks/facets.h"

namespace bzg::certify {

namespace {

using Param = std::array<mpq_class, 2>;
using ParamTri = std::array<Param, 3>;

mpq_class binomial(int n, int k) {
  mpz_class b;
  mpz_bin_uiui(b.get_mpz_t(), static_cast<unsigned long>(n), static_cast<unsigned long>(k));
  return mpq_class(b);
}

RawPoint scale_add(const RawPoint& acc, const mpq_class& w, const RawPoint& p) {
  return {acc[0] + w * p[0], acc[1] + w * p[1], acc[2] + w * p[2]};
}

TriangleNetRaw elevate(const TriangleNetRaw& t) {
  const int n = t.degree;
  TriangleNetRaw out{n + 1, std::vector<RawPoint>(simplex2_count(n + 1), RawPoint{0, 0, 0})};
  for (int j = 0; j <= n + 1; ++j)
    for (int i = 0; i + j <= n + 1; ++i) {
      const int k = n + 1 - i - j;
      RawPoint q{0, 0, 0};
      if (i > 0) q = scale_add(q, mpq_class(i), t.points[simplex2_index(n, i - 1, j)]);
      if (j > 0) q = scale_add(q, mpq_class(j), t.points[simplex2_index(n, i, j - 1)]);
      if (k > 0) q = scale_add(q, mpq_class(k), t.points[simplex2_index(n, i, j)]);
      for (auto& x : q) x /= n + 1;
      out.points[simplex2_index(n + 1, i, j)] = q;
    }
  return out;
}

// Goldman-Filip (paper Sec. 3.2) for a rectangle p_jk, j <= m, k <= n, row-major.
TriangleNetRaw goldman_filip(const std::vector<RawPoint>& p, int m, int n) {
  const int d = m + n;
  TriangleNetRaw out{d, std::vector<RawPoint>(simplex2_count(d), RawPoint{0, 0, 0})};
  for (int b = 0; b <= d; ++b)
    for (int a = 0; a + b <= d; ++a) {
      RawPoint sum{0, 0, 0};
      for (int j = 0; j <= std::min(a, m); ++j)
        for (int k = std::max(0, b - m + j); k <= std::min({b, n - a + j, n}); ++k)
          sum = scale_add(sum, binomial(a, j) * binomial(b, k) * binomial(d - a - b, m + k - j - b),
                          p[static_cast<std::size_t>(j * (n + 1) + k)]);
      for (auto& x : sum) x /= binomial(d, n);
      out.points[simplex2_index(d, a, b)] = sum;
    }
  return out;
}

mpq_class area2(const ParamTri& t) {
  return (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[1][1] - t[0][1]) * (t[2][0] - t[0][0]);
}

// Interiors of two parameter triangles are disjoint: a weakly separating line normal to an edge.
bool interiors_disjoint(const ParamTri& a, const ParamTri& b) {
  for (const ParamTri* t : {&a, &b})
    for (std::size_t e = 0; e < 3; ++e) {
      const Param d{(*t)[(e + 1) % 3][0] - (*t)[e][0], (*t)[(e + 1) % 3][1] - (*t)[e][1]};
      const Param n{-d[1], d[0]};
      auto proj = [&](const Param& p) { return mpq_class(n[0] * p[0] + n[1] * p[1]); };
      mpq_class amin = proj(a[0]), amax = amin, bmin = proj(b[0]), bmax = bmin;
      for (const Param& p : a) amin = std::min(amin, proj(p)), amax = std::max(amax, proj(p));
      for (const Param& p : b) bmin = std::min(bmin, proj(p)), bmax = std::max(bmax, proj(p));
      if (amax <= bmin || bmax <= amin) return true;
    }
  return false;
}

bool inside_unit(const Param& p) { return p[0] >= 0 && p[1] >= 0 && p[0] + p[1] <= 1; }

}  // namespace

std::vector<TriangleNetRaw> patch_triangles(const PatchFile& file) {
  std::vector<TriangleNetRaw> out;
  for (const RawPatch& r : file.records) {
    switch (r.kind) {
      case PatchKind::Triangle: out.push_back(TriangleNetRaw{r.degree_u, r.points}); break;
      case PatchKind::TensorSquare:
      case PatchKind::Tensor: {
        out.push_back(goldman_filip(r.points, r.degree_u, r.degree_v));
        std::vector<RawPoint> reversed(r.points.rbegin(), r.points.rend());
        out.push_back(goldman_filip(reversed, r.degree_u, r.degree_v));
        break;
      }
      case PatchKind::Polyhedron:
        for (const auto& f : r.faces) {
          out.push_back(TriangleNetRaw{1, {r.points[f[0]], r.points[f[1]], r.points[f[2]]}});
          if (f.size() == 4) out.push_back(TriangleNetRaw{1, {r.points[f[0]], r.points[f[2]], r.points[f[3]]}});
        }
        break;
    }
  }
  int degree = 1;
  for (const TriangleNetRaw& t : out) degree = std::max(degree, t.degree);
  for (TriangleNetRaw& t : out)
    while (t.degree < degree) t = elevate(t);
  return out;
}

TriangleNetRaw sub_triangle(const TriangleNetRaw& p, const ParamTri& t) {
  const int n = p.degree;
  TriangleNetRaw out{n, std::vector<RawPoint>(simplex2_count(n))};
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      std::vector<const Param*> args;
      for (int s = 0; s < n - i - j; ++s) args.push_back(&t[0]);
      for (int s = 0; s < i; ++s) args.push_back(&t[1]);
      for (int s = 0; s < j; ++s) args.push_back(&t[2]);
      std::vector<RawPoint> net = p.points;  // de Casteljau steps, one at each argument
      for (int m = n, a = 0; m > 0; --m, ++a) {
        const Param& x = *args[static_cast<std::size_t>(a)];
        const mpq_class b0 = 1 - x[0] - x[1];
        std::vector<RawPoint> next(simplex2_count(m - 1));
        for (int jj = 0; jj < m; ++jj)
          for (int ii = 0; ii + jj < m; ++ii) {
            RawPoint q = scale_add(RawPoint{0, 0, 0}, b0, net[simplex2_index(m, ii, jj)]);
            q = scale_add(q, x[0], net[simplex2_index(m, ii + 1, jj)]);
            q = scale_add(q, x[1], net[simplex2_index(m, ii, jj + 1)]);
            next[simplex2_index(m - 1, ii, jj)] = q;
          }
        net = std::move(next);
      }
      out.points[simplex2_index(n, i, j)] = net.front();
    }
  return out;
}

Conformance check_conformance(const ExactMesh& mesh, const std::vector<ElementNet>& elements,
                              const std::vector<TriangleNetRaw>& patches) {
  Conformance out;
  const auto fail = [&](const std::string& what) {
    out.verdict = "failed";
    out.problems.push_back(what);
  };
  std::map<std::size_t, std::size_t> index_of;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) index_of[mesh.elements[i].tag] = i;
  std::map<std::size_t, std::set<std::vector<mpq_class>>> tiles;  // per patch, distinct triangles
  std::map<std::size_t, std::vector<ParamTri>> tile_list;
  for (const PatchFacet& f : mesh.facets) {
    const std::string where = "element " + std::to_string(f.element) + " facet " + std::to_string(f.facet);
    const auto it = index_of.find(f.element);
    if (it == index_of.end()) { fail(where + ": no such element"); continue; }
    if (f.patch >= patches.size()) { fail(where + ": no patch " + std::to_string(f.patch)); continue; }
    TriangleNetRaw patch = patches[f.patch];
    if (patch.degree > mesh.degree) { fail(where + ": patch degree above the mesh degree"); continue; }
    while (patch.degree < mesh.degree) patch = elevate(patch);
    bool inside = true;
    for (const Param& c : f.corners) inside = inside && inside_unit(c);
    if (!inside || area2(f.corners) == 0) { fail(where + ": parameter triangle outside the domain or flat"); continue; }
    if (sub_triangle(patch, f.corners).points != element_facet(elements[it->second], f.facet))
      fail(where + ": not the sub-patch of patch " + std::to_string(f.patch) + " over its parameter triangle");
    std::vector<mpq_class> key;
    std::vector<Param> sorted(f.corners.begin(), f.corners.end());
    std::sort(sorted.begin(), sorted.end());
    for (const Param& c : sorted) key.insert(key.end(), c.begin(), c.end());
    if (tiles[f.patch].insert(key).second) tile_list[f.patch].push_back(f.corners);
  }
  for (const auto& [patch, list] : tile_list) {
    mpq_class area = 0;
    for (const ParamTri& t : list) area += abs(area2(t));
    if (area != 1) fail("patch " + std::to_string(patch) + ": its parameter triangles cover area " + mpq_class(area / 2).get_str() + ", not 1/2");
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b)
        if (!interiors_disjoint(list[a], list[b]))
          fail("patch " + std::to_string(patch) + ": two parameter triangles overlap");
  }
  for (std::size_t p = 0; p < patches.size(); ++p)
    if (!tile_list.count(p)) fail("patch " + std::to_string(p) + ": no facet conforms to it");
  return out;
}

}  // namespace bzg::certify
