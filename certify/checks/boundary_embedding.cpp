// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/boundary_embedding.h"

#include <array>
#include <cmath>
#include <optional>

#include "certify/bernstein/simplex.h"
#include "certify/checks/direction_search.h"
#include "certify/checks/overlaps.h"

namespace bzg::certify {

namespace {

using Bary = std::array<mpq_class, 3>;  // barycentric coordinates in the original facet
using Vec = direction::V3;
using direction::add;
using direction::cross;
using direction::dot;
using direction::sub;
using direction::finite_nonzero;
using direction::positive_direction;
using direction::scale;

struct Piece {
  std::vector<RawPoint> net;
  std::array<Bary, 3> corners;  // the piece's corners in the original facet
};

using Contact = FacetContact;

std::size_t corner_index(int n, int c) {
  return c == 0   ? simplex2_index(n, 0, 0)
         : c == 1 ? simplex2_index(n, n, 0)
                  : simplex2_index(n, 0, n);
}

// Position of the point with exponents (x0, x1, x2) on corners (0, 1, 2).
std::size_t at(int n, int x1, int x2) {
  (void)n;
  return simplex2_index(n, x1, x2);
}

std::vector<RawPoint> edge_points(const std::vector<RawPoint>& net, int n, int from, int to) {
  std::vector<RawPoint> out;
  for (int s = 0; s <= n; ++s) {
    std::array<int, 3> x{0, 0, 0};
    x[static_cast<std::size_t>(from)] = n - s;
    x[static_cast<std::size_t>(to)] = s;
    out.push_back(net[at(n, x[1], x[2])]);
  }
  return out;
}

// The net with corners (old perm[0], old perm[1], old perm[2]).
std::vector<RawPoint> permuted(const std::vector<RawPoint>& net, int n,
                               const std::array<int, 3>& perm) {
  std::vector<RawPoint> out(net.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      const std::array<int, 3> y{n - i - j, i, j};
      std::array<int, 3> x{};
      for (std::size_t m = 0; m < 3; ++m) x[static_cast<std::size_t>(perm[m])] = y[m];
      out[at(n, i, j)] = net[at(n, x[1], x[2])];
    }
  return out;
}

// Blossom of the net at the points args (barycentric in the net's own corners), by de
// Casteljau steps with a different point each step; args.size() == n gives one point.
RawPoint blossom(std::vector<RawPoint> p, int n, const std::vector<const Bary*>& args) {
  int m = n;
  for (const Bary* u : args) {
    std::vector<RawPoint> q(simplex2_count(m - 1));
    for (int j = 0; j + 1 <= m; ++j)
      for (int i = 0; i + j + 1 <= m; ++i) {
        RawPoint r{0, 0, 0};
        const RawPoint* src[3] = {&p[at(m, i, j)], &p[at(m, i + 1, j)], &p[at(m, i, j + 1)]};
        for (std::size_t w = 0; w < 3; ++w) {
          if ((*u)[w] == 0) continue;
          for (std::size_t c = 0; c < 3; ++c) r[c] += (*u)[w] * (*src[w])[c];
        }
        q[at(m - 1, i, j)] = r;
      }
    p = std::move(q);
    --m;
  }
  return p[0];
}

// The net of the sub-triangle with corners `local` (barycentric in the piece's corners).
std::vector<RawPoint> sub_net(const std::vector<RawPoint>& net, int n,
                              const std::array<Bary, 3>& local) {
  std::vector<RawPoint> out(net.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) {
      std::vector<const Bary*> args;
      for (int r = 0; r < n - i - j; ++r) args.push_back(&local[0]);
      for (int r = 0; r < i; ++r) args.push_back(&local[1]);
      for (int r = 0; r < j; ++r) args.push_back(&local[2]);
      out[at(n, i, j)] = blossom(net, n, args);
    }
  return out;
}

Bary mid(const Bary& a, const Bary& b) {
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
}

// Midpoint 4-split: three corner children and the middle one.
std::array<Piece, 4> split(const Piece& p, int n) {
  const Bary e0{1, 0, 0}, e1{0, 1, 0}, e2{0, 0, 1};
  const std::array<std::array<Bary, 3>, 4> local{{{e0, mid(e0, e1), mid(e2, e0)},
                                                  {mid(e0, e1), e1, mid(e1, e2)},
                                                  {mid(e2, e0), mid(e1, e2), e2},
                                                  {mid(e1, e2), mid(e2, e0), mid(e0, e1)}}};
  std::array<Piece, 4> out;
  for (std::size_t c = 0; c < 4; ++c) {
    out[c].net = sub_net(p.net, n, local[c]);
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t d = 0; d < 3; ++d)
        out[c].corners[k][d] = local[c][k][0] * p.corners[0][d] + local[c][k][1] * p.corners[1][d] +
                               local[c][k][2] * p.corners[2][d];
  }
  return out;
}

Vec to_vec(const RawPoint& p) {
  return {p[0].get_d(), p[1].get_d(), p[2].get_d()};
}
RawPoint exact(const Vec& v) {
  return {mpq_class(v[0]), mpq_class(v[1]), mpq_class(v[2])};
}
mpq_class dot(const RawPoint& m, const RawPoint& p) {
  return m[0] * p[0] + m[1] * p[1] + m[2] * p[2];
}
RawPoint sub(const RawPoint& a, const RawPoint& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// Every m.x has the strict sign `sign` (exactly).
bool all_signed(const RawPoint& m, const std::vector<RawPoint>& xs, int sign) {
  for (const RawPoint& x : xs)
    if (sgn(dot(m, x)) != sign) return false;
  return true;
}

// No contact: a plane strictly between the control nets.
bool separated(const Piece& a, const Piece& b, int n) {
  std::vector<Vec> pa, pb;
  for (const RawPoint& p : a.net) pa.push_back(to_vec(p));
  for (const RawPoint& p : b.net) pb.push_back(to_vec(p));
  const auto corner_edges = [&](const std::vector<Vec>& p) {
    const Vec c0 = p[corner_index(n, 0)], c1 = p[corner_index(n, 1)], c2 = p[corner_index(n, 2)];
    return std::array<Vec, 3>{sub(c1, c0), sub(c2, c1), sub(c0, c2)};
  };
  const auto ea = corner_edges(pa), eb = corner_edges(pb);
  Vec ca{0, 0, 0}, cb{0, 0, 0};
  for (const Vec& p : pa) ca = add(ca, p);
  for (const Vec& p : pb) cb = add(cb, p);
  std::vector<Vec> candidates{{1, 0, 0},
                              {0, 1, 0},
                              {0, 0, 1},
                              cross(ea[0], ea[1]),
                              cross(eb[0], eb[1]),
                              sub(scale(cb, 1.0 / static_cast<double>(pb.size())),
                                  scale(ca, 1.0 / static_cast<double>(pa.size())))};
  for (const Vec& x : ea)
    for (const Vec& y : eb) candidates.push_back(cross(x, y));
  for (const Vec& c : candidates) {
    if (!finite_nonzero(c)) continue;
    // The double test first: only a candidate that separates in doubles is verified exactly.
    double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
    for (const Vec& p : pa) amin = std::min(amin, dot(c, p)), amax = std::max(amax, dot(c, p));
    for (const Vec& p : pb) bmin = std::min(bmin, dot(c, p)), bmax = std::max(bmax, dot(c, p));
    if (!(amax < bmin) && !(bmax < amin)) continue;
    const RawPoint m = exact(c);
    mpq_class xamin = dot(m, a.net[0]), xamax = xamin, xbmin = dot(m, b.net[0]), xbmax = xbmin;
    for (const RawPoint& p : a.net) {
      const mpq_class d = dot(m, p);
      if (d < xamin) xamin = d;
      if (d > xamax) xamax = d;
    }
    for (const RawPoint& p : b.net) {
      const mpq_class d = dot(m, p);
      if (d < xbmin) xbmin = d;
      if (d > xbmax) xbmax = d;
    }
    if (xamax < xbmin || xbmax < xamin) return true;
  }
  std::vector<Vec> differences;  // m.(q - p) > 0 for all p of a and q of b: m separates
  for (const Vec& p : pa)
    for (const Vec& q : pb) differences.push_back(sub(q, p));
  const auto c = positive_direction(differences, false);  // O(n^8) extreme rays: subdivide instead
  if (!c || !finite_nonzero(*c)) return false;
  const RawPoint m = exact(*c);
  mpq_class amax = dot(m, a.net[0]), bmin = dot(m, b.net[0]);
  for (const RawPoint& p : a.net) amax = std::max(amax, dot(m, p));
  for (const RawPoint& q : b.net) bmin = std::min(bmin, dot(m, q));
  return amax < bmin;
}

// Differences of every control point but the corner `corner` from that corner.
std::vector<RawPoint> spokes(const Piece& p, int n, int corner) {
  const RawPoint& v = p.net[corner_index(n, corner)];
  std::vector<RawPoint> out;
  for (std::size_t k = 0; k < p.net.size(); ++k)
    if (k != corner_index(n, corner)) out.push_back(sub(p.net[k], v));
  return out;
}

std::vector<Vec> to_vecs(const std::vector<RawPoint>& xs) {
  std::vector<Vec> out;
  for (const RawPoint& x : xs) out.push_back(to_vec(x));
  return out;
}

// One shared point, corner ka of a and kb of b: a plane through it with a's other control
// points strictly on one side and b's strictly on the other. A point of a on that plane has
// zero weight on every control point but the corner, so it is the corner itself.
bool touch_only_at_corner(const Piece& a, int ka, const Piece& b, int kb, int n) {
  const std::vector<RawPoint> sa = spokes(a, n, ka), sb = spokes(b, n, kb);
  std::vector<Vec> xs = to_vecs(sa);
  for (const RawPoint& x : sb) xs.push_back(scale(to_vec(x), -1));
  const auto c = positive_direction(xs);
  if (!c || !finite_nonzero(*c)) return false;
  const RawPoint m = exact(*c);
  return all_signed(m, sa, 1) && all_signed(m, sb, -1);
}

// Degree elevation of a Bezier curve to degree n.
std::vector<RawPoint> elevated(std::vector<RawPoint> c, int n) {
  while (static_cast<int>(c.size()) - 1 < n) {
    const int m = static_cast<int>(c.size()) - 1;
    std::vector<RawPoint> d(c.size() + 1);
    for (int k = 0; k <= m + 1; ++k)
      for (std::size_t x = 0; x < 3; ++x) {
        mpq_class v = 0;
        // (k * c_(k-1) + (m + 1 - k) * c_k) / (m + 1): integer factors, one exact division
        if (k > 0) v += k * c[static_cast<std::size_t>(k - 1)][x];
        if (k <= m) v += (m + 1 - k) * c[static_cast<std::size_t>(k)][x];
        v /= m + 1;
        d[static_cast<std::size_t>(k)][x] = v;
      }
    c = std::move(d);
  }
  return c;
}

// Rows F_j(t) of the collapsed-square form A(s, t) = sum_j b_j^n(s) F_j(t) of a net whose
// corners 0 -> 1 are the shared edge (row 0), each elevated to degree n in t; returns the
// coefficients of DA (F_j - F_0, j >= 1; positive factors dropped, they do not change signs).
std::vector<RawPoint> away_from_edge(const std::vector<RawPoint>& q, int n,
                                     std::vector<RawPoint>& row0) {
  std::vector<std::vector<RawPoint>> rows;
  for (int j = 0; j <= n; ++j) {
    std::vector<RawPoint> r;
    for (int i = 0; i + j <= n; ++i) r.push_back(q[at(n, i, j)]);
    rows.push_back(elevated(r, n));
  }
  row0 = rows[0];
  std::vector<RawPoint> out;
  for (int j = 1; j <= n; ++j)
    for (int k = 0; k <= n; ++k)
      out.push_back(sub(rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)],
                        rows[0][static_cast<std::size_t>(k)]));
  return out;
}

// A shared edge segment: corners (a0 -> a1) of a are (b0 -> b1) of b, same parameter.
bool meet_only_on_edge(const Piece& a, int a0, int a1, const Piece& b, int b0, int b1, int n) {
  const std::vector<RawPoint> qa = permuted(a.net, n, {a0, a1, 3 - a0 - a1});
  const std::vector<RawPoint> qb = permuted(b.net, n, {b0, b1, 3 - b0 - b1});
  std::vector<RawPoint> ea, eb;
  const std::vector<RawPoint> da = away_from_edge(qa, n, ea), db = away_from_edge(qb, n, eb);
  for (int i = 0; i <= n; ++i)
    if (qa[at(n, i, 0)] != qb[at(n, i, 0)]) return false;  // not the same edge curve
  std::vector<RawPoint> g;
  for (int i = 0; i < n; ++i) g.push_back(sub(qa[at(n, i + 1, 0)], qa[at(n, i, 0)]));
  const auto find = [&](int sign) {
    std::vector<Vec> xs = to_vecs(da);
    for (const RawPoint& x : db) xs.push_back(scale(to_vec(x), -1));
    for (const RawPoint& x : g) xs.push_back(scale(to_vec(x), sign));
    const auto c = positive_direction(xs);
    if (!c || !finite_nonzero(*c)) return false;
    const RawPoint m = exact(*c);
    return all_signed(m, da, 1) && all_signed(m, db, -1) && all_signed(m, g, sign);
  };
  return find(1) && find(-1);
}

int original_corner(const Bary& b) {
  for (int c = 0; c < 3; ++c)
    if (b[static_cast<std::size_t>(c)] == 1) return c;
  return -1;
}

// What the two pieces share by construction: corner pairs at one point, and whether two of
// those pairs span a common segment of the shared edge.
struct PieceContact {
  std::vector<std::array<int, 2>> points;
  std::optional<std::array<int, 4>> segment;  // a0, a1, b0, b1 with the same edge parameters
};

PieceContact piece_contact(const Piece& a, const Piece& b, const Contact& c) {
  PieceContact out;
  const auto add_point = [&](int ka, int kb) {
    for (const auto& p : out.points)
      if (p[0] == ka) return;
    out.points.push_back({ka, kb});
  };
  for (const auto& [va, vb] : c.vertices)
    for (int ka = 0; ka < 3; ++ka)
      for (int kb = 0; kb < 3; ++kb)
        if (original_corner(a.corners[static_cast<std::size_t>(ka)]) == va &&
            original_corner(b.corners[static_cast<std::size_t>(kb)]) == vb)
          add_point(ka, kb);
  if (c.edge) {
    const auto [a1, a2, b1, b2] = *c.edge;
    const auto oa = static_cast<std::size_t>(3 - a1 - a2),
               ob = static_cast<std::size_t>(3 - b1 - b2);
    std::vector<std::array<int, 2>> on_edge;
    for (int ka = 0; ka < 3; ++ka)
      for (int kb = 0; kb < 3; ++kb) {
        const Bary& x = a.corners[static_cast<std::size_t>(ka)];
        const Bary& y = b.corners[static_cast<std::size_t>(kb)];
        if (x[oa] == 0 && y[ob] == 0 &&
            x[static_cast<std::size_t>(a2)] == y[static_cast<std::size_t>(b2)]) {
          add_point(ka, kb);
          on_edge.push_back({ka, kb});
        }
      }
    if (on_edge.size() == 2) {
      auto p = on_edge[0], q = on_edge[1];
      if (a.corners[static_cast<std::size_t>(p[0])][static_cast<std::size_t>(a2)] >
          a.corners[static_cast<std::size_t>(q[0])][static_cast<std::size_t>(a2)])
        std::swap(p, q);
      out.segment = std::array<int, 4>{p[0], q[0], p[1], q[1]};
    }
  }
  return out;
}

// One of the three tests, chosen by the contact; false when it cannot decide at this level.
bool decided(const Piece& a, const Piece& b, const Contact& c, int n) {
  const PieceContact pc = piece_contact(a, b, c);
  if (pc.segment && pc.points.size() == 2)
    return meet_only_on_edge(a, (*pc.segment)[0], (*pc.segment)[1], b, (*pc.segment)[2],
                             (*pc.segment)[3], n);
  if (pc.points.size() == 1) return touch_only_at_corner(a, pc.points[0][0], b, pc.points[0][1], n);
  if (pc.points.empty()) return separated(a, b, n);
  return false;
}

}  // namespace

FacetContact facet_contact(const TrianglePatch& a, const TrianglePatch& b) {
  const int n = a.degree;
  Contact c;
  for (int ka = 0; ka < 3; ++ka)
    for (int kb = 0; kb < 3; ++kb)
      if (a.net[corner_index(n, ka)] == b.net[corner_index(n, kb)]) c.vertices.push_back({ka, kb});
  for (std::size_t p = 0; p < c.vertices.size() && !c.edge; ++p)
    for (std::size_t q = 0; q < c.vertices.size() && !c.edge; ++q) {
      const auto [a1, b1] = c.vertices[p];
      const auto [a2, b2] = c.vertices[q];
      if (a1 == a2 || b1 == b2) continue;
      if (edge_points(a.net, n, a1, a2) == edge_points(b.net, n, b1, b2))
        c.edge = std::array<int, 4>{a1, a2, b1, b2};
    }
  return c;
}

namespace {

Tri corner_triangle(const TrianglePatch& t) {
  return {t.net[corner_index(t.degree, 0)], t.net[corner_index(t.degree, 1)],
          t.net[corner_index(t.degree, 2)]};
}

}  // namespace

bool is_flat(const TrianglePatch& t) {
  const int n = t.degree;
  const Tri c = corner_triangle(t);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i)
      for (std::size_t k = 0; k < 3; ++k)
        if (((n - i - j) * c[0][k] + i * c[1][k] + j * c[2][k]) / n != t.net[at(n, i, j)][k])
          return false;
  return true;
}

PairEmbedding check_facet_pair(const TrianglePatch& a, const TrianglePatch& b,
                               const EmbeddingOptions& options) {
  PairEmbedding out;
  if (is_flat(a) && is_flat(b)) {  // exact clipping decides both ways
    out.pairs = 1;
    out.verdict = meet_only_in_shared_corners(corner_triangle(a), corner_triangle(b))
                      ? EmbeddingVerdict::Separate
                      : EmbeddingVerdict::Crossing;
    return out;
  }
  const int n = a.degree;
  const Contact contact = facet_contact(a, b);
  const Bary e0{1, 0, 0}, e1{0, 1, 0}, e2{0, 0, 1};
  struct Job {
    Piece a, b;
    int depth;
  };
  std::vector<Job> stack{Job{Piece{a.net, {e0, e1, e2}}, Piece{b.net, {e0, e1, e2}}, 0}};
  while (!stack.empty()) {
    Job job = std::move(stack.back());
    stack.pop_back();
    ++out.pairs;
    out.depth = std::max(out.depth, job.depth);
    if (decided(job.a, job.b, contact, n)) continue;
    if (job.depth >= options.max_depth || out.pairs >= options.max_pairs) {
      out.verdict = EmbeddingVerdict::Undecided;
      return out;
    }
    const auto ca = split(job.a, n), cb = split(job.b, n);
    for (const Piece& x : ca)
      for (const Piece& y : cb) stack.push_back(Job{x, y, job.depth + 1});
  }
  out.verdict = EmbeddingVerdict::Separate;
  return out;
}

}  // namespace bzg::certify
