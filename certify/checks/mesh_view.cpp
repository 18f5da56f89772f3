// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/mesh_view.h"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "certify/bernstein/simplex.h"
#include "certify/checks/parallel_jobs.h"

namespace bzg::certify {

namespace {

using Key = std::array<double, 3>;

// -0.0 and 0.0 are the same rational: one key.
Key key_of(double x, double y, double z) {
  return {x + 0.0, y + 0.0, z + 0.0};
}

std::uint64_t key_hash(const Key& k) {
  std::uint64_t h = 0;
  for (double x : k) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 0x9e3779b97f4a7c15ull;  // multiplicative mixing (Knuth)
    h ^= h >> 29;
  }
  return h;
}

struct KeyHash {
  std::size_t operator()(const Key& k) const { return static_cast<std::size_t>(key_hash(k)); }
};

// One id per distinct point, numbered in order of first appearance: open addressing over the
// node indices (a node-based std::unordered_map spent most of MshView's construction walking
// its chains). A hash's top bits pick one of several tables (partitions, linear probing inside
// each), filled one after the other with their nodes in index order, so a slot keeps the first
// node of its key; the small tables stay in cache (one table of all nodes took 1.0 ms for the
// order-2 sphere's 30,149 nodes, these 0.3 ms). On one thread: the pass is light and memory-
// bound, and on two threads (the hashes or the tables filled in parallel, with compare-and-swap
// in one table or without it in partitions) it was slower on both meshes measured, 0.46-0.67
// against 0.30 ms for that sphere and 1.25-1.52 against 0.9 ms for order 3, the data moving
// between the cores. The numbering by first appearance is then a serial pass.
std::vector<std::uint32_t> canonical_ids(const BulkVector<std::array<double, 3>>& xyz) {
  constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
  constexpr std::size_t kNodesPerPartition = 1024, kMaxPartitionBits = 8;
  const std::size_t count = xyz.size();
  if (count >= kEmpty) throw std::invalid_argument("more than 2^32 - 1 nodes");
  const auto key = [&](std::size_t i) { return key_of(xyz[i][0], xyz[i][1], xyz[i][2]); };
  std::vector<std::uint64_t> hash(count);
  for (std::size_t i = 0; i < count; ++i) hash[i] = key_hash(key(i));
  int bits = 0;
  while (bits < static_cast<int>(kMaxPartitionBits) && (kNodesPerPartition << (bits + 1)) <= count)
    ++bits;
  const std::size_t partitions = std::size_t{1} << bits;
  const auto partition = [&](std::size_t i) {
    return bits == 0 ? std::size_t{0} : static_cast<std::size_t>(hash[i] >> (64 - bits));
  };
  // The nodes by partition, in index order within each (a stable counting sort).
  std::vector<std::size_t> begin(partitions + 1, 0);
  for (std::size_t i = 0; i < count; ++i) ++begin[partition(i) + 1];
  for (std::size_t p = 0; p < partitions; ++p) begin[p + 1] += begin[p];
  std::vector<std::uint32_t> order(count);
  std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
  for (std::size_t i = 0; i < count; ++i)
    order[fill[partition(i)]++] = static_cast<std::uint32_t>(i);
  // Each partition's table: a power of two at least twice its nodes, so probes stay short.
  std::vector<std::uint32_t> slot, first(count);
  for (std::size_t p = 0; p < partitions; ++p) {
    std::size_t capacity = 16;
    while (capacity < 2 * (begin[p + 1] - begin[p])) capacity <<= 1;
    slot.assign(capacity, kEmpty);
    const std::size_t mask = capacity - 1;
    for (std::size_t k = begin[p]; k < begin[p + 1]; ++k) {
      const std::uint32_t i = order[k];
      for (std::size_t h = hash[i] & mask;; h = (h + 1) & mask) {
        const std::uint32_t j = slot[h];
        if (j == kEmpty) {
          slot[h] = first[i] = i;
          break;
        }
        if (hash[j] == hash[i] && key(j) == key(i)) {
          first[i] = j;
          break;
        }
      }
    }
  }
  std::vector<std::uint32_t> id(count);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < count; ++i) id[i] = first[i] == i ? next++ : id[first[i]];
  return id;
}

// A finite double as mantissa * 2^exponent exactly, |mantissa| < 2^53 (IEEE 754 binary64:
// the significand with its hidden bit, or a subnormal's without).
void split_double(double v, std::int64_t& mantissa, int& exponent) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  constexpr std::uint64_t kFraction = (std::uint64_t{1} << 52) - 1;
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const auto m = static_cast<std::int64_t>(biased == 0 ? bits & kFraction
                                                       : (bits & kFraction) | (kFraction + 1));
  mantissa = (bits >> 63) != 0 ? -m : m;
  exponent = (biased == 0 ? 1 : biased) - 1075;
}

// sum factor_i v_i == 0 exactly, for doubles v_i and small integers factor_i: each nonzero
// v_i is M_i 2^E_i with an integer |M_i| < 2^53 (split_double); with E the least exponent,
// sum factor_i M_i 2^(E_i - E) is an integer that is zero iff the sum is. While the exponents
// span at most kSpan128 it fits a 128-bit integer (53 + kSpan128 bits a term, times
// |factor_i| < 2^kFactorBits, five terms: below 2^127), the common case (the nodes of an
// element have close magnitudes), with no call into GMP; otherwise GMP's mpz, exact however
// large it gets. Non-finite inputs never get here: the readers refuse them.
constexpr int kSpan128 = 64;
constexpr int kFactorBits = 7;
bool is_zero_combination(const std::array<double, 5>& v, const std::array<long, 5>& factor) {
  std::array<std::int64_t, 5> mantissa{};
  std::array<int, 5> exponent{};
  int least = 0, most = 0;
  bool any = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == 0 || factor[i] == 0) continue;
    if (factor[i] <= -(1L << kFactorBits) || factor[i] >= (1L << kFactorBits))
      throw std::invalid_argument("is_zero_combination: factor out of range");
    split_double(v[i], mantissa[i], exponent[i]);
    least = any ? std::min(least, exponent[i]) : exponent[i];
    most = any ? std::max(most, exponent[i]) : exponent[i];
    any = true;
  }
  if (!any) return true;
  if (most - least <= kSpan128) {
    __int128 sum = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (mantissa[i] != 0)
        sum += (static_cast<__int128>(mantissa[i]) << (exponent[i] - least)) * factor[i];
    return sum == 0;
  }
  mpz_class sum = 0, term;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (mantissa[i] == 0) continue;
    term = static_cast<long>(mantissa[i]);
    mpz_mul_2exp(term.get_mpz_t(), term.get_mpz_t(), static_cast<mp_bitcnt_t>(exponent[i] - least));
    term *= factor[i];
    sum += term;
  }
  return sgn(sum) == 0;
}

}  // namespace

void require_supported(const MshElementType& t) {
  if (t.order > kMaxCertifyDegree)
    throw std::invalid_argument("Gmsh element type " + std::to_string(t.gmsh_type) + " (" + t.name +
                                ") has order " + std::to_string(t.order) +
                                "; the certifier supports up to " +
                                std::to_string(kMaxCertifyDegree));
  if (static_cast<std::size_t>(t.num_nodes) != simplex3_count(t.order))
    throw std::invalid_argument(
        "Gmsh element type " + std::to_string(t.gmsh_type) + " (" + t.name +
        ") is an incomplete (serendipity) tetrahedron; only complete Lagrange "
        "tetrahedra are supported");
}

std::unique_ptr<LagrangeToBernstein> lagrange_conversion(const MshElementType& t) {
  require_supported(t);
  try {
    return std::make_unique<LagrangeToBernstein>(t.order, t.local_coords);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("Gmsh element type " + std::to_string(t.gmsh_type) + " (" + t.name +
                                "): " + e.what());
  }
}

SharedConversions lagrange_conversions(const MshFile& mesh) {
  SharedConversions out;
  for (const MshTetrahedra& block : mesh.tetrahedra) out.push_back(lagrange_conversion(block.type));
  return out;
}

NetsView::NetsView(const std::vector<ElementNet>& nets, const std::vector<std::size_t>& tags,
                   const std::vector<bool>& pairwise)
    : nets_(nets), tags_(tags), pairwise_(pairwise) {
  // Equal rationals have equal doubles: bucket by the doubles, compare exactly in a bucket.
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> buckets;
  std::vector<const RawPoint*> representative;
  for (const ElementNet& e : nets) {
    offsets_.push_back(ids_.size());
    for (const RawPoint& p : e.points) {
      auto& bucket = buckets[key_of(p[0].get_d(), p[1].get_d(), p[2].get_d())];
      std::uint32_t id = static_cast<std::uint32_t>(representative.size());
      for (std::uint32_t candidate : bucket)
        if (*representative[candidate] == p) id = candidate;
      if (id == representative.size()) {
        bucket.push_back(id);
        representative.push_back(&p);
      }
      ids_.push_back(id);
    }
  }
}

bool NetsView::bounded(std::size_t e, std::span<BoundedPoint> out) const {
  const std::vector<RawPoint>& points = nets_[e].points;
  for (std::size_t r = 0; r < points.size(); ++r)
    for (std::size_t k = 0; k < 3; ++k) {
      const auto x = bounded_input(points[r][k]);
      if (!x) return false;
      out[r][k] = *x;
    }
  return true;
}

MshView::MshView(const MshFile& mesh, unsigned threads) : mesh_(mesh) {
  Workers workers(threads);
  build(workers);
}

MshView::MshView(const MshFile& mesh, Workers& workers, SharedConversions conversions)
    : mesh_(mesh), conversions_(std::move(conversions)) {
  build(workers);
}

namespace {
// The used nodes whose id (position) an earlier used node has.
std::size_t count_nodes_sharing_a_position(const MshFile& mesh,
                                           const std::vector<std::uint32_t>& node_id) {
  std::vector<char> used(mesh.coordinates.size(), 0);
  for (const MshTetrahedra& block : mesh.tetrahedra)
    for (std::size_t node : block.nodes) used[node] = 1;
  std::vector<char> id_seen(mesh.coordinates.size(), 0);  // ids are below the node count
  std::size_t shared = 0;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i] != 0) shared += std::exchange(id_seen[node_id[i]], 1);
  return shared;
}
}  // namespace

void MshView::build(Workers& workers) {
  const MshFile& mesh = mesh_;
  // Node coordinates are exact doubles: equal doubles, equal points.
  const std::vector<std::uint32_t> node_id = canonical_ids(mesh.coordinates);
  if (conversions_.empty()) conversions_ = lagrange_conversions(mesh);
  for (std::size_t b = 0; b < mesh.tetrahedra.size(); ++b) {
    const MshTetrahedra& block = mesh.tetrahedra[b];
    const LagrangeToBernstein& conversion = *conversions_[b];
    const int n = conversion.order();
    const std::size_t count = conversion.num_nodes();
    std::vector<std::size_t> position(count);  // node k -> its control point's storage index
    for (std::size_t k = 0; k < count; ++k) position[k] = simplex3_index(n, conversion.lattice(k));
    const std::size_t m = block.tags.size(), first_element = elements_.size(), first_id = ids_.size();
    elements_.resize(first_element + m);
    offsets_.resize(first_element + m);
    ids_.resize(first_id + m * count);
    parallel_map<char>(m, workers, [&](std::size_t e) -> char {
      elements_[first_element + e] = Element{b, e};
      offsets_[first_element + e] = first_id + e * count;
      std::uint32_t* out = &ids_[first_id + e * count];
      const std::size_t* nodes = &block.nodes[e * count];
      for (std::size_t k = 0; k < count; ++k) out[position[k]] = node_id[nodes[k]];
      return 0;
    });
  }
  straight_ = parallel_map<char>(elements_.size(), workers,
                                 [&](std::size_t e) -> char { return straight(e) ? 1 : 0; });
  nodes_sharing_a_position_ = count_nodes_sharing_a_position(mesh, node_id);
}

int MshView::degree(std::size_t e) const {
  return conversions_[elements_[e].block]->order();
}

std::size_t MshView::tag(std::size_t e) const {
  return mesh_.tetrahedra[elements_[e].block].tags[elements_[e].index];
}

const std::size_t* MshView::nodes(std::size_t e) const {
  const MshTetrahedra& block = mesh_.tetrahedra[elements_[e].block];
  return &block.nodes[elements_[e].index * static_cast<std::size_t>(block.type.num_nodes)];
}

ElementNet MshView::exact(std::size_t e) const {
  const LagrangeToBernstein& conversion = *conversions_[elements_[e].block];
  const std::size_t* ids = nodes(e);
  std::vector<RawPoint> points;
  points.reserve(conversion.num_nodes());
  for (std::size_t k = 0; k < conversion.num_nodes(); ++k) points.push_back(mesh_.point(ids[k]));
  return conversion.convert(points);
}

bool MshView::bounded(std::size_t e, std::span<BoundedPoint> out) const {
  const LagrangeToBernstein& conversion = *conversions_[elements_[e].block];
  const std::size_t* ids = nodes(e);
  return conversion.convert_bounded_into(
      [&](std::size_t k) -> const std::array<double, 3>& { return mesh_.coordinates[ids[k]]; },
      out.data());
}

// Node k at lattice a (storage convention: a[3] = n - a[0] - a[1] - a[2] weighs p_000) is at
// the affine lattice point iff n X_k = a3 c0 + a0 c1 + a1 c2 + a2 c3 for the corners c0 = p_000,
// c1 = p_n00, c2 = p_0n0, c3 = p_00n. The element is straight iff that holds for every node: then
// the Lagrange interpolant is the affine map (both interpolate the same values), whose control
// points are the affine lattice (is_straight in overlaps.h).
// Exactly, with no filter in front: the 128-bit sum (is_zero_combination) costs less than the
// bounded-double filter did, which could not decide Gmsh's interior elements (nodes at their
// lattice points up to rounding) and so ran before the exact test on nearly every element.
// The first coordinate off the lattice ends it (for a curved element, usually the first
// non-corner node's).
bool MshView::straight(std::size_t e) const {
  const LagrangeToBernstein& conversion = *conversions_[elements_[e].block];
  const int n = conversion.order();
  const std::size_t* ids = nodes(e);
  std::array<std::size_t, 4> corner{};
  for (std::size_t k = 0; k < conversion.num_nodes(); ++k) {
    const Index4& a = conversion.lattice(k);
    for (std::size_t c = 0; c < 4; ++c)
      if (a[(c + 3) % 4] == n) corner[c] = ids[k];
  }
  for (std::size_t k = 0; k < conversion.num_nodes(); ++k) {
    const Index4& a = conversion.lattice(k);
    const std::array<long, 4> w{a[3], a[0], a[1], a[2]};
    if (std::count(w.begin(), w.end(), 0L) == 3) continue;  // a corner: holds trivially
    for (std::size_t d = 0; d < 3; ++d) {
      std::array<double, 5> v{mesh_.coordinates[ids[k]][d]};
      std::array<long, 5> factor{n};
      for (std::size_t c = 0; c < 4; ++c) {
        v[c + 1] = mesh_.coordinates[corner[c]][d];
        factor[c + 1] = -w[c];
      }
      if (!is_zero_combination(v, factor)) return false;
    }
  }
  return true;
}

}  // namespace bzg::certify
