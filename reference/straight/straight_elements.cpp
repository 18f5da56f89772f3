// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/straight/straight_elements.h"

#include <algorithm>
#include <map>
#include <optional>

#include "reference/elements/planar_facet.h"
#include "reference/guard/guardability.h"

namespace bzg {

namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// The affine lattice point sum_a w_a c_a / n, exactly (the restriction tests compare with it).
Vec3 affine_point(const StraightTet& c, const std::array<int, 4>& w, int n) {
  Vec3 p;
  for (std::size_t a = 0; a < 4; ++a) p = p + Scalar(w[a]) * c[a];
  return rational(1, n) * p;
}

// The same points on integers: coordinate k of corner a times D_k (the lcm of the corners'
// denominators in k), so a lattice point is one integer combination and one canonical
// rational per coordinate instead of a gcd after every operation.
class AffineLattice {
 public:
  AffineLattice(const StraightTet& c, int n) {
    for (std::size_t k = 0; k < 3; ++k) {
      den_[k] = 1;
      for (const Vec3& p : c) mpz_lcm(den_[k].get_mpz_t(), den_[k].get_mpz_t(), coord(p, k).get_den_mpz_t());
      for (std::size_t a = 0; a < 4; ++a) num_[a][k] = coord(c[a], k).get_num() * (den_[k] / coord(c[a], k).get_den());
      den_[k] *= n;
    }
  }
  Vec3 at(const std::array<int, 4>& w) const {
    std::array<Scalar, 3> out;
    for (std::size_t k = 0; k < 3; ++k) {
      mpz_class sum;
      for (std::size_t a = 0; a < 4; ++a)
        if (w[a] > 0) mpz_addmul_ui(sum.get_mpz_t(), num_[a][k].get_mpz_t(), static_cast<unsigned long>(w[a]));
      out[k] = Scalar(sum, den_[k]);
      out[k].canonicalize();
    }
    return Vec3(out[0], out[1], out[2]);
  }

 private:
  static const Scalar& coord(const Vec3& p, std::size_t k) { return k == 0 ? p.x : k == 1 ? p.y : p.z; }
  std::array<std::array<mpz_class, 3>, 4> num_;
  std::array<mpz_class, 3> den_;
};

// Does the free boundary prescribe, between corners a and b, a point off the affine lattice?
bool restricted_edge(const StraightTet& c, int a, int b, const FreeBoundary& free,
                     const std::array<bool, 4>& free_corner) {
  const int n = free.degree;
  if (!free_corner[static_cast<std::size_t>(a)] || !free_corner[static_cast<std::size_t>(b)]) return false;
  for (int t = 1; t < n; ++t) {
    std::array<int, 4> w{};
    w[static_cast<std::size_t>(a)] = n - t;
    w[static_cast<std::size_t>(b)] = t;
    auto it = free.prescribed.find(lattice_key(c, w));
    if (it != free.prescribed.end() && !(it->second == affine_point(c, w, n))) return true;
  }
  return false;
}

// Facet m (opposite corner m) is a free facet with a point off the affine lattice.
bool restricted_facet(const StraightTet& c, int m, const FreeBoundary& free, const std::array<bool, 4>& free_corner) {
  for (int a = 0; a < 4; ++a)
    if (a != m && !free_corner[static_cast<std::size_t>(a)]) return false;
  if (!free.keys.count(facet_key(outward_facet(c, m)))) return false;
  const int n = free.degree;
  bool off = false;
  for_each_tet_index(n, [&](int i, int j, int k) {
    const std::array<int, 4> w{n - i - j - k, i, j, k};
    if (w[static_cast<std::size_t>(m)] != 0 || off) return;
    auto it = free.prescribed.find(lattice_key(c, w));
    if (it != free.prescribed.end() && !(it->second == affine_point(c, w, n))) off = true;
  });
  return off;
}

struct Restrictions {
  std::array<bool, 6> edges{};
  std::array<bool, 4> facets{};
};

Restrictions restrictions(const StraightTet& c, const FreeBoundary& free) {
  Restrictions r;
  const std::array<bool, 4> fc = free_corners(c, free);
  for (std::size_t e = 0; e < 6; ++e) r.edges[e] = restricted_edge(c, kEdges[e][0], kEdges[e][1], free, fc);
  for (int m = 0; m < 4; ++m) r.facets[static_cast<std::size_t>(m)] = restricted_facet(c, m, free, fc);
  return r;
}

bool edge_in_facet(std::size_t e, int m) { return kEdges[e][0] != m && kEdges[e][1] != m; }

int restricted_edges_of_facet(const Restrictions& r, int m) {
  int count = 0;
  for (std::size_t e = 0; e < 6; ++e) count += r.edges[e] && edge_in_facet(e, m);
  return count;
}

// Lemma 7's admissible case: all restrictions on one facet (that facet restricted or not);
// that facet, the element's base in the lemma's argument.
std::optional<int> base_facet(const Restrictions& r) {
  int facets = 0;
  for (bool f : r.facets) facets += f;
  if (facets > 1) return std::nullopt;
  for (int m = 0; m < 4; ++m) {
    if (facets == 1 && !r.facets[static_cast<std::size_t>(m)]) continue;
    bool all = true;
    for (std::size_t e = 0; e < 6; ++e) all = all && (!r.edges[e] || edge_in_facet(e, m));
    if (all) return m;
  }
  return std::nullopt;
}

bool admissible(const Restrictions& r) { return base_facet(r).has_value(); }

// Facet m of h as a Bezier triangle whose normal points into the element: corners
// outward_facet reversed, point (a, b) with weights (n - a - b, a, b) on them.
BezierTriangle inward_facet_net(const StraightTet& c, const BezierTet& h, int m) {
  const auto out = outward_facet(c, m);
  const std::array<Vec3, 3> corners{out[0], out[2], out[1]};
  std::array<int, 3> index{};  // corner of h at each facet corner
  for (std::size_t q = 0; q < 3; ++q)
    for (int a = 0; a < 4; ++a)
      if (c[static_cast<std::size_t>(a)] == corners[q]) index[q] = a;
  const int n = h.degree();
  auto t = BezierTriangle::filled(n, Vec3{});
  for_each_triangle_index(n, [&](int a, int b) {
    std::array<int, 4> w{};
    w[static_cast<std::size_t>(index[0])] = n - a - b;
    w[static_cast<std::size_t>(index[1])] = a;
    w[static_cast<std::size_t>(index[2])] = b;
    t.at(a, b) = h.at(w[1], w[2], w[3]);
  });
  return t;
}

// Lemma 7's premises where the element is made: its base (the facet holding every
// restriction) is a planar triangle, guardable in some index rotation (Lemma 6, Fig. 10), and
// every other control point is on the affine lattice (layers k > 0 uniform), with the
// element's fourth corner strictly above the base (positive volume).
bool lemma7_premises(const StraightTet& c, const BezierTet& h, int m) {
  const BezierTriangle base = inward_facet_net(c, h, m);
  // Orthogonal guardability implies guardability (its witness is one); for a planar base,
  // whose blue and red vectors lie in the base plane, the two are the same predicate, and the
  // orthogonal one is a 2D test (Sec. 4.1.1) where the general one searches in 3D.
  for (int r = 0; r < 3; ++r)
    if (is_orthogonally_guardable(rotated(base, r))) return true;
  if (is_planar(base)) return false;
  for (int r = 0; r < 3; ++r)
    if (is_guardable(rotated(base, r))) return true;
  return false;
}

// The first facet of t that lies between straight elements (not free) with two or more
// restricted edges: Algorithm 5's 2:6 split.
std::optional<int> facet_to_split(const StraightTet& t, const FreeBoundary& free) {
  const Restrictions r = restrictions(t, free);
  for (int m = 0; m < 4; ++m)
    if (!free.keys.count(facet_key(outward_facet(t, m))) && restricted_edges_of_facet(r, m) >= 2) return m;
  return std::nullopt;
}

// The pieces of t with point p put in place of each corner in `corners`: same orientation.
std::vector<StraightTet> cone_split(const StraightTet& t, const Vec3& p, const std::vector<int>& corners) {
  std::vector<StraightTet> out;
  for (int c : corners) {
    StraightTet piece = t;
    piece[static_cast<std::size_t>(c)] = p;
    out.push_back(piece);
  }
  return out;
}

std::vector<int> others(int m) {
  std::vector<int> out;
  for (int c = 0; c < 4; ++c)
    if (c != m) out.push_back(c);
  return out;
}

BezierTet control_net(const StraightTet& c, const FreeBoundary& free) {
  const int n = free.degree;
  auto h = BezierTet::filled(n, Vec3{});
  const std::array<bool, 4> fc = free_corners(c, free);
  const AffineLattice lattice(c, n);
  for_each_tet_index(n, [&](int i, int j, int k) {
    const std::array<int, 4> w{n - i - j - k, i, j, k};
    if (may_be_prescribed(fc, w))
      if (auto it = free.prescribed.find(lattice_key(c, w)); it != free.prescribed.end()) {
        h.at(i, j, k) = it->second;
        return;
      }
    h.at(i, j, k) = lattice.at(w);
  });
  return h;
}

}  // namespace

StraightElements straight_elements(std::vector<StraightTet> tets, const FreeBoundary& free, unsigned threads,
                                    const Progress& progress) {
  StraightElements out;
  // 2:6 splits, until no facet between straight elements has two restricted edges. Both
  // elements on such a facet are split at the same exact centroid, so they stay conforming.
  for (bool again = true; again;) {
    again = false;
    std::vector<StraightTet> next;
    for (const StraightTet& t : tets) {
      const auto m = facet_to_split(t, free);
      if (!m) {
        next.push_back(t);
        continue;
      }
      const auto f = others(*m);
      const Vec3 centroid = rational(1, 3) * (t[static_cast<std::size_t>(f[0])] + t[static_cast<std::size_t>(f[1])] +
                                            t[static_cast<std::size_t>(f[2])]);
      for (const StraightTet& piece : cone_split(t, centroid, f)) next.push_back(piece);
      ++out.facet_splits;
      again = true;
    }
    tets = std::move(next);
  }
  // 1:4 splits where the restrictions are not on one facet.
  std::vector<StraightTet> pieces;
  for (const StraightTet& t : tets) {
    if (admissible(restrictions(t, free))) {
      pieces.push_back(t);
      continue;
    }
    const Vec3 centroid = rational(1, 4) * (t[0] + t[1] + t[2] + t[3]);
    for (const StraightTet& piece : cone_split(t, centroid, {0, 1, 2, 3})) pieces.push_back(piece);
    ++out.element_splits;
  }
  // Control points and Lemma 7's check, per piece independently (threads write only their own
  // slots, so the result does not depend on the number of threads).
  struct Made {
    BezierTet net;
    bool restricted = false, base_missing = false, lemma7_fails = false;
  };
  std::vector<Made> made(pieces.size());
  parallel_for(pieces.size(), threads, progress, [&](std::size_t i) {
    const StraightTet& t = pieces[i];
    const Restrictions r = restrictions(t, free);
    const auto base = base_facet(r);
    Made& m = made[i];
    m.base_missing = !base;
    m.net = control_net(t, free);
    for (bool e : r.edges) m.restricted = m.restricted || e;
    for (bool f : r.facets) m.restricted = m.restricted || f;
    m.lemma7_fails = m.restricted && base && !lemma7_premises(t, m.net, *base);
  });
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    Made& m = made[i];
    const StraightTet& t = pieces[i];
    if (m.base_missing) out.problems.push_back("a piece of a 1:4 split is still restricted on more than one facet");
    out.restricted += m.restricted;
    if (m.lemma7_fails) {
      ++out.lemma7_unproven;
      out.problems.push_back("Lemma 7: the base of a restricted straight element at (" + std::to_string(t[0].x.get_d()) +
                             ", " + std::to_string(t[0].y.get_d()) + ", " + std::to_string(t[0].z.get_d()) +
                             ") is not guardable");
    }
    out.nets.push_back(std::move(m.net));
  }
  return out;
}

}  // namespace bzg
