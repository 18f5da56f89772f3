// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/boundary_check.h"

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>

#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/simplex.h"
#include "certify/checks/aabb_tree.h"
#include "certify/checks/boundary_embedding.h"
#include "certify/checks/embedding_filter.h"
#include "certify/checks/enclosed_volume.h"
#include "certify/checks/fixed_vector.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/parallel_jobs.h"

namespace bzg::certify {

namespace {

using Ids = std::vector<std::uint32_t>;
// Parts of the box tree's traversal per thread: enough for the threads to balance the load.
constexpr std::size_t kPartsPerThread = 32;
// The exact phase's first batch of pairs (then twice as many each time): on the meshes of the
// test suite and the benchmark, all the pairs the filter leaves, in one batch.
constexpr std::size_t kFirstExactBatch = 4096;
// At least one part of the box tree's pairs per this many boundary facets: small first waves
// where facets lie on one another (check_pairs).
constexpr std::size_t kFacetsPerPart = 64;
// A table indexed by point id (the sides' counting sort, the vertex fans) while the largest id
// is below this many per entry; a comparison sort or a hash map beyond.
constexpr std::size_t kDenseIdsFactor = 16;
// The ids along a facet's side, in place (fixed_vector.h): the sides are sorted as keys.
using EdgeIds = FixedVector<std::uint32_t, kMaxCertifyDegree + 1>;

struct Facet {
  std::size_t element = 0;
  int facet = 0;
  int degree = 1;
  Ids ids;                                           // simplex2_index order
  std::optional<std::vector<BoundedPoint>> bounded;  // nothing: outside the filter's range
  std::optional<TrianglePatch> exact;                // only where a filter could not decide
};

std::uint32_t corner_id(const Facet& f, int c) {
  const int n = f.degree;
  return f.ids[c == 0   ? simplex2_index(n, 0, 0)
               : c == 1 ? simplex2_index(n, n, 0)
                        : simplex2_index(n, 0, n)];
}

// Side s of the facet's corner triangle as ids, oriented by its end ids (a canonical key).
EdgeIds side_ids(const Facet& f, int side) {
  const int n = f.degree;
  EdgeIds out;
  for (int s = 0; s <= n; ++s) {
    if (side == 0) out.push_back(f.ids[simplex2_index(n, s, 0)]);
    if (side == 1) out.push_back(f.ids[simplex2_index(n, n - s, s)]);
    if (side == 2) out.push_back(f.ids[simplex2_index(n, 0, n - s)]);
  }
  if (out.back() < out.front()) std::reverse(out.begin(), out.end());
  return out;
}

// The facets' sides grouped by their ids (canonical_ids): `sides` sorted by (ids, facet), and
// where each group starts. A group is an edge of the boundary surface, its users the facets
// that have it as a side, in facet order (as a std::map<Ids, ...> would hold them; a sorted
// vector of ranges builds faster, with no list per edge).
struct BoundaryEdges {
  std::vector<std::pair<EdgeIds, std::size_t>> sides;
  std::vector<std::size_t> starts;  // group k: sides[starts[k], starts[k + 1])
  std::size_t size() const { return starts.size() - 1; }
  const EdgeIds& ids(std::size_t k) const { return sides[starts[k]].first; }
  std::size_t user_count(std::size_t k) const { return starts[k + 1] - starts[k]; }
  std::size_t user(std::size_t k, std::size_t j) const { return sides[starts[k] + j].second; }
};

// The ids along corners from -> to (boundary_embedding.cpp's edge_points).
EdgeIds edge_ids(const Facet& f, int from, int to) {
  const int n = f.degree;
  EdgeIds out;
  for (int s = 0; s <= n; ++s) {
    std::array<int, 3> x{0, 0, 0};
    x[static_cast<std::size_t>(from)] = n - s;
    x[static_cast<std::size_t>(to)] = s;
    out.push_back(f.ids[simplex2_index(n, x[1], x[2])]);
  }
  return out;
}

// boundary_embedding.cpp's contact_of on ids: equal corner ids are equal corners, equal edge
// ids equal edge nets (mesh_view.h).
FacetContact contact_of(const Facet& a, const Facet& b) {
  FacetContact c;
  for (int ka = 0; ka < 3; ++ka)
    for (int kb = 0; kb < 3; ++kb)
      if (corner_id(a, ka) == corner_id(b, kb)) c.vertices.push_back({ka, kb});
  for (std::size_t p = 0; p < c.vertices.size() && !c.edge; ++p)
    for (std::size_t q = 0; q < c.vertices.size() && !c.edge; ++q) {
      const auto [a1, b1] = c.vertices[p];
      const auto [a2, b2] = c.vertices[q];
      if (a1 == a2 || b1 == b2) continue;
      if (edge_ids(a, a1, a2) == edge_ids(b, b1, b2)) c.edge = std::array<int, 4>{a1, a2, b1, b2};
    }
  return c;
}

// The exact nets of the facets listed (each converted once, in parallel).
void make_exact(const MeshView& mesh, std::vector<Facet>& facets, std::vector<std::size_t> which,
                Workers& workers) {
  std::sort(which.begin(), which.end());
  which.erase(std::unique(which.begin(), which.end()), which.end());
  which.erase(std::remove_if(which.begin(), which.end(),
                             [&](std::size_t i) { return facets[i].exact.has_value(); }),
              which.end());
  const auto nets = parallel_map<TrianglePatch>(which.size(), workers, [&](std::size_t k) {
    const Facet& f = facets[which[k]];
    return TrianglePatch{f.degree, element_facet(mesh.exact(f.element), f.facet)};
  });
  for (std::size_t k = 0; k < which.size(); ++k) facets[which[k]].exact = nets[k];
}

// The sides sorted by (ids, facet), as std::sort would: a stable counting sort by the first id
// (a view's ids are small integers, mesh_view.h), then each run of equal first ids sorted by
// comparison (a few sides: the edges at one point). Sorting the 48-byte pairs by comparison
// alone took 0.8 ms for the order-2 sphere's 9,498 sides. Sparse ids sort by comparison.
void sort_sides(std::vector<std::pair<EdgeIds, std::size_t>>& sides) {
  std::uint32_t most = 0;
  for (const auto& side : sides) most = std::max(most, side.first.front());
  if (most >= kDenseIdsFactor * sides.size()) {
    std::sort(sides.begin(), sides.end());
    return;
  }
  std::vector<std::uint32_t> start(std::size_t{most} + 2, 0);
  for (const auto& side : sides) ++start[side.first.front() + 1];
  for (std::size_t v = 0; v + 1 < start.size(); ++v) start[v + 1] += start[v];
  std::vector<std::pair<EdgeIds, std::size_t>> out(sides.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (auto& side : sides) out[fill[side.first.front()]++] = std::move(side);
  for (std::size_t v = 0; v + 1 < start.size(); ++v)
    if (start[v + 1] - start[v] > 1) std::sort(out.begin() + start[v], out.begin() + start[v + 1]);
  sides.swap(out);
}

// A closed surface is a 2-manifold at its vertices too: the boundary facets around each corner
// point form one fan, joined through the edges at that point. Two fans at one point (a pinch:
// two parts of the boundary touching at a vertex) make the boundary not a closed surface.
void check_vertex_fans(const MeshView& mesh, const std::vector<Facet>& facets,
                       const BoundaryEdges& edges,
                       BoundaryCheck& out) {
  std::vector<std::size_t> parent(3 * facets.size());  // node 3 f + c: corner c of facet f
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto corner_of = [&](std::size_t f, std::uint32_t id) {
    for (int c = 0; c < 3; ++c)
      if (corner_id(facets[f], c) == id) return 3 * f + static_cast<std::size_t>(c);
    return 3 * f;  // not reached: an edge's endpoints are corners of its facets
  };
  for (std::size_t k = 0; k < edges.size(); ++k)
    for (std::uint32_t end : {edges.ids(k).front(), edges.ids(k).back()})
      for (std::size_t j = 0; j < edges.user_count(k); ++j)
        parent[root(corner_of(edges.user(k, j), end))] = root(corner_of(edges.user(k, 0), end));
  // The first fan seen at each corner id: a table indexed by the id while ids are dense (a
  // view's ids number its points), a hash map otherwise.
  std::uint32_t most = 0;
  for (const Facet& f : facets)
    for (int c = 0; c < 3; ++c) most = std::max(most, corner_id(f, c));
  const bool dense = most < kDenseIdsFactor * parent.size();
  constexpr std::size_t kNone = ~std::size_t{0};
  std::vector<std::size_t> table(dense ? std::size_t{most} + 1 : 0, kNone);
  std::unordered_map<std::uint32_t, std::size_t> map;
  const auto first_fan = [&](std::uint32_t id, std::size_t node) {
    if (!dense) return map.emplace(id, root(node)).first->second;
    if (table[id] == kNone) table[id] = root(node);
    return table[id];
  };
  for (std::size_t f = 0; f < facets.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::size_t node = 3 * f + static_cast<std::size_t>(c);
      if (root(first_fan(corner_id(facets[f], c), node)) == root(node)) continue;
      const int n = facets[f].degree;
      const auto net = element_facet(mesh.exact(facets[f].element), facets[f].facet);
      const RawPoint& p = net[c == 0   ? simplex2_index(n, 0, 0)
                              : c == 1 ? simplex2_index(n, n, 0)
                                       : simplex2_index(n, 0, n)];
      out.closed = false;
      out.problem = "the boundary is pinched at the vertex (" + std::to_string(p[0].get_d()) +
                    ", " + std::to_string(p[1].get_d()) + ", " + std::to_string(p[2].get_d()) +
                    "): two fans of boundary facets meet only there";
      return;
    }
}

// Flat facets: the filter calls most curved facets curved; the exact test decides the rest.
bool all_flat(std::vector<Facet>& facets, const MeshView& mesh, Workers& workers) {
  std::vector<std::size_t> unknown;
  for (std::size_t i = 0; i < facets.size(); ++i) {
    if (facets[i].bounded && flat_by_filter(*facets[i].bounded, facets[i].degree) == false)
      return false;
    unknown.push_back(i);
  }
  make_exact(mesh, facets, unknown, workers);
  for (std::size_t i : unknown)
    if (!is_flat(*facets[i].exact)) return false;
  return true;
}

// Each component's volume sign: the filter first, the exact sum only where it cannot tell.
void component_volumes(const MeshView& mesh, std::vector<Facet>& facets,
                       const std::map<std::size_t, std::vector<std::size_t>>& members,
                       Workers& workers, BoundaryCheck& out) {
  for (const auto& [component, list] : members) {
    // A facet outside the filter's range contributes its exact term, rounded once.
    std::vector<std::size_t> unfiltered;
    for (std::size_t i : list)
      if (!facets[i].bounded) unfiltered.push_back(i);
    make_exact(mesh, facets, unfiltered, workers);
    // The terms on the team's threads, summed here in facet order: the same sum on any number.
    const auto terms = parallel_map<std::optional<BoundedDouble>>(
        list.size(), workers, [&](std::size_t k) -> std::optional<BoundedDouble> {
          const Facet& f = facets[list[k]];
          return f.bounded ? std::optional(facet_volume_bounded(*f.bounded, f.degree))
                           : bounded_input(facet_volume_term(*f.exact));
        });
    std::optional<BoundedDouble> filtered = BoundedDouble(0);
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (!terms[k]) {
        filtered.reset();
        break;
      }
      *filtered += BoundedDouble(outward_sign(facets[list[k]].facet)) * *terms[k];
    }
    int sign = filtered ? filtered->sign_if_certain().value_or(0) : 0;
    double approx = filtered ? filtered->value : 0;
    if (sign == 0) {
      make_exact(mesh, facets, list, workers);
      mpq_class exact = 0;
      for (std::size_t i : list)
        exact += outward_sign(facets[i].facet) * facet_volume_term(*facets[i].exact);
      sign = sgn(exact);
      approx = exact.get_d();
    }
    out.component_volumes.push_back(approx);
    out.component_signs.push_back(sign);
  }
}

DoubleBox box_of(const Facet& f) {
  if (f.bounded) {
    const auto b = enclosing_box(*f.bounded);
    return DoubleBox{b[0], b[1]};
  }
  Box exact{f.exact->net[0], f.exact->net[0]};
  for (const RawPoint& p : f.exact->net)
    for (std::size_t c = 0; c < 3; ++c) {
      exact.lo[c] = std::min(exact.lo[c], p[c]);
      exact.hi[c] = std::max(exact.hi[c], p[c]);
    }
  return enclosing(exact);
}

// One part of the box tree's pairs through the filter: the pairs it cannot decide, each with
// the number of the part's pairs tested up to it.
struct PartPairs {
  std::size_t tested = 0;
  std::vector<std::pair<std::size_t, std::size_t>> rest;
  std::vector<std::size_t> tested_at;
};

PartPairs filter_part(const AabbTree& tree, const AabbTree::Part& part,
                      const std::vector<Facet>& facets) {
  PartPairs r;
  tree.for_each_part_pair(part, [&](std::size_t i, std::size_t j) {
    ++r.tested;
    const Facet& a = facets[i];
    const Facet& b = facets[j];
    if (!(a.bounded && b.bounded && a.degree == b.degree &&
          separate_by_filter(*a.bounded, *b.bounded, a.degree, contact_of(a, b)))) {
      r.rest.emplace_back(i, j);
      r.tested_at.push_back(r.tested);
    }
    return true;
  });
  return r;
}

// The exact subdivision on `rest` in batches in its order (the same batches on any number of
// threads): crossing and undecided pairs into `out`. Returns the index of the pair that brings
// the crossing pairs to kCrossingWitnessLimit, or rest.size() when none does.
std::size_t exact_pairs(const MeshView& mesh, std::vector<Facet>& facets, Workers& workers,
                        const std::vector<std::pair<std::size_t, std::size_t>>& rest,
                        BoundaryCheck& out) {
  for (std::size_t begin = 0, batch = kFirstExactBatch; begin < rest.size(); batch *= 2) {
    const std::size_t end = std::min(rest.size(), begin + batch);
    std::vector<std::size_t> need;
    for (std::size_t i = begin; i < end; ++i)
      need.insert(need.end(), {rest[i].first, rest[i].second});
    make_exact(mesh, facets, need, workers);
    const auto verdicts = parallel_map<EmbeddingVerdict>(end - begin, workers, [&](std::size_t i) {
      const auto& [a, b] = rest[begin + i];
      return check_facet_pair(*facets[a].exact, *facets[b].exact).verdict;
    });
    for (std::size_t i = begin; i < end; ++i) {
      if (verdicts[i - begin] == EmbeddingVerdict::Undecided) out.undecided.push_back(rest[i]);
      if (verdicts[i - begin] != EmbeddingVerdict::Crossing) continue;
      out.crossing.push_back(rest[i]);
      if (out.crossing.size() == kCrossingWitnessLimit) return i;
    }
    begin = end;
  }
  return rest.size();
}

// Embedding of every pair whose boxes meet: the filter on the whole facets, the exact
// subdivision (check_facet_pair) for the pairs it cannot decide, until kCrossingWitnessLimit
// pairs are proven to cross: one already leaves the certificate unproven, and pieces of a mesh
// lying on one another cross quadratically often (300 random tetrahedra in a cube: 186,447
// crossing pairs, 22 s). The tree's parts go in waves: the first part alone, then, while the
// last wave found crossing pairs, twice as many parts as before, else all the others (an
// embedded boundary: two waves). Pairs, verdicts and counts are those of one serial pass that
// stops at the limit-th crossing pair, on any number of threads.
void check_pairs(const MeshView& mesh, std::vector<Facet>& facets, Workers& workers,
                 BoundaryCheck& out) {
  std::vector<std::size_t> no_filter;
  for (std::size_t i = 0; i < facets.size(); ++i)
    if (!facets[i].bounded) no_filter.push_back(i);
  make_exact(mesh, facets, no_filter, workers);
  const AabbTree tree(parallel_map<DoubleBox>(facets.size(), workers,
                                              [&](std::size_t i) { return box_of(facets[i]); }));
  // Found and filtered part by part on the team's threads (the tree's traversal was a serial
  // 0.8 ms beside the filter's 7.6 on the order-2 sphere).
  const auto parts =
      tree.parts(std::max(kPartsPerThread * workers.size(), facets.size() / kFacetsPerPart));
  std::size_t tested = 0, left = 0;  // over the waves so far
  for (std::size_t begin = 0, wave = 1; begin < parts.size();) {
    const std::size_t end = std::min(parts.size(), begin + wave);
    const auto filtered = parallel_map<PartPairs>(end - begin, workers, [&](std::size_t k) {
      return filter_part(tree, parts[begin + k], facets);
    });
    std::vector<std::pair<std::size_t, std::size_t>> rest;
    std::vector<std::size_t> tested_at;
    for (const PartPairs& part : filtered) {
      rest.insert(rest.end(), part.rest.begin(), part.rest.end());
      for (std::size_t t : part.tested_at) tested_at.push_back(tested + t);
      tested += part.tested;
    }
    const std::size_t crossing_before = out.crossing.size();
    const std::size_t stop = exact_pairs(mesh, facets, workers, rest, out);
    if (stop < rest.size()) {
      out.stopped = true;
      out.pairs_tested = tested_at[stop];
      out.pairs_by_filter = out.pairs_tested - (left + stop + 1);
      return;
    }
    left += rest.size();
    wave = out.crossing.size() > crossing_before ? 2 * wave : parts.size();
    begin = end;
  }
  out.pairs_tested = tested;
  out.pairs_by_filter = tested - left;
}

}  // namespace

BoundaryCheck check_boundary(const MeshView& mesh, const std::vector<BoundaryFacet>& boundary,
                             unsigned threads) {
  Workers workers(threads);
  return check_boundary(mesh, boundary, workers);
}

BoundaryCheck check_boundary(const MeshView& mesh, const std::vector<BoundaryFacet>& boundary,
                             Workers& workers) {
  BoundaryCheck out;
  std::vector<Facet> facets(boundary.size());
  BoundaryEdges edges;
  std::vector<std::pair<EdgeIds, std::size_t>>& sides = edges.sides;
  sides.resize(3 * boundary.size());
  parallel_map<char>(boundary.size(), workers, [&](std::size_t i) -> char {
    Facet& f = facets[i];
    f.element = boundary[i].element_index;
    f.facet = boundary[i].facet;
    f.degree = mesh.degree(f.element);
    facet_ids(mesh, f.element, f.facet, f.ids);
    for (int side = 0; side < 3; ++side)
      sides[3 * i + static_cast<std::size_t>(side)] = {side_ids(f, side), i};
    return 0;
  });
  sort_sides(sides);
  for (std::size_t k = 0; k < sides.size(); ++k)
    if (k == 0 || sides[k].first != sides[k - 1].first) edges.starts.push_back(k);
  edges.starts.push_back(sides.size());
  out.closed = !boundary.empty();
  std::vector<std::size_t> parent(facets.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const std::size_t users = edges.user_count(k);
    if (users != 2 && out.closed) {
      out.closed = false;
      out.problem = "a boundary edge is used by " + std::to_string(users) + " boundary facets";
    }
    for (std::size_t j = 0; j < users; ++j) parent[root(edges.user(k, j))] = root(edges.user(k, 0));
  }
  for (std::size_t i = 0; i < parent.size(); ++i) out.components += root(i) == i ? 1 : 0;
  if (out.closed) check_vertex_fans(mesh, facets, edges, out);
  // The control points in bounded doubles, each facet's element converted once per facet.
  parallel_map<char>(facets.size(), workers, [&](std::size_t i) -> char {
    Facet& f = facets[i];
    std::array<BoundedPoint, simplex3_count(kMaxCertifyDegree)> all;
    if (!mesh.bounded(f.element, all)) return 0;
    const std::vector<std::uint32_t>& points = facet_points(f.degree, f.facet);
    f.bounded.emplace(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) (*f.bounded)[k] = all[points[k]];
    return 0;
  });
  out.planar = !facets.empty() && all_flat(facets, mesh, workers);
  if (!out.closed) {
    out.exact_facets = static_cast<std::size_t>(std::count_if(
        facets.begin(), facets.end(), [](const Facet& f) { return f.exact.has_value(); }));
    return out;  // neither the embedding nor the volumes mean anything then
  }
  std::map<std::size_t, std::vector<std::size_t>> members;  // facets by component root
  for (std::size_t i = 0; i < facets.size(); ++i) members[root(i)].push_back(i);
  component_volumes(mesh, facets, members, workers, out);
  check_pairs(mesh, facets, workers, out);
  out.exact_facets = static_cast<std::size_t>(std::count_if(
      facets.begin(), facets.end(), [](const Facet& f) { return f.exact.has_value(); }));
  out.checked = out.crossing.size() + out.undecided.size() == 0 || !out.crossing.empty();
  out.embedded = out.crossing.empty() && out.undecided.empty();
  if (!out.crossing.empty())
    out.problem = "two boundary facets intersect outside their common corners";
  else if (!out.undecided.empty())
    out.problem = std::to_string(out.undecided.size()) + " pairs of boundary facets undecided";
  return out;
}

}  // namespace bzg::certify
