// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/tet_contact.h"

#include <stdexcept>
#include <vector>

namespace bzg {

namespace {

constexpr std::array<std::array<int, 2>, 6> kEdges{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
constexpr std::array<std::array<int, 3>, 4> kFacets{{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

const Vec3& corner(const StraightTet& t, int i) {
  return t[static_cast<std::size_t>(i)];
}

Scalar orient(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  return det(p1 - p0, p2 - p0, p3 - p0);
}

// The sign of the volume; the precondition of both verdicts is that it is not zero.
int volume_sign(const StraightTet& t) {
  const int s = sgn(orient(t[0], t[1], t[2], t[3]));
  if (s == 0) throw std::invalid_argument("tet_contact: a tetrahedron has zero volume");
  return s;
}

// The shared corners: in_a[i] / in_b[j] mark corners of a / b equal to a corner of the other;
// shared lists them, a_only and b_only the others.
struct SharedCorners {
  std::array<bool, 4> in_a{}, in_b{};
  std::vector<Vec3> shared, a_only, b_only;
};

SharedCorners shared_corners(const StraightTet& a, const StraightTet& b) {
  SharedCorners s;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      if (a[i] == b[j]) {
        s.in_a[i] = s.in_b[j] = true;
        s.shared.push_back(a[i]);
      }
  for (std::size_t i = 0; i < 4; ++i) {
    if (!s.in_a[i]) s.a_only.push_back(a[i]);
    if (!s.in_b[i]) s.b_only.push_back(b[i]);
  }
  return s;
}

// ---- the slow reference -------------------------------------------------------------------

// Where x lies against t: inside the closed tetrahedron, and on which facet planes (on[i]:
// on the plane of the facet opposite corner i, i.e. barycentric coordinate i is zero).
struct Location {
  bool inside = true;
  std::array<bool, 4> on{};
};

Location locate(const StraightTet& t, int t_sign, const Vec3& x) {
  Location loc;
  for (std::size_t i = 0; i < 4; ++i) {
    StraightTet r = t;
    r[i] = x;
    const int s = sgn(orient(r[0], r[1], r[2], r[3]));
    loc.on[i] = s == 0;
    if (s != 0 && s != t_sign) loc.inside = false;
  }
  return loc;
}

// The corners of both, and each point where an edge of one crosses a facet plane of the
// other transversally, within the edge.
std::vector<Vec3> vertex_candidates(const StraightTet& a, const StraightTet& b) {
  std::vector<Vec3> out(a.begin(), a.end());
  out.insert(out.end(), b.begin(), b.end());
  for (const auto& [p, q] : {std::pair{&a, &b}, std::pair{&b, &a}})
    for (const auto& e : kEdges)
      for (const auto& f : kFacets) {
        const Vec3 &u = corner(*q, f[0]), &v = corner(*q, f[1]), &w = corner(*q, f[2]);
        const Vec3 &x0 = corner(*p, e[0]), &x1 = corner(*p, e[1]);
        const Scalar o0 = orient(u, v, w, x0), o1 = orient(u, v, w, x1);
        if (o0 == o1 || sgn(o0) * sgn(o1) > 0) continue;
        out.push_back(x0 + (o0 / (o0 - o1)) * (x1 - x0));
      }
  return out;
}

// ---- the fast path ------------------------------------------------------------------------

// How a plane through the shared corners proves A n B = conv(S), if it does.
enum class Separation { None, OneTouchesOnlyS, PlaneConesApart };

// w lies in the cone spanned by gens (one vector, or two independent ones), all in the plane
// with normal n: w = alpha g0 + beta g1 with alpha, beta >= 0, by Cramer's rule in the
// basis (g0, g1, n).
bool in_plane_cone(const Vec3& w, const std::vector<Vec3>& gens, const Vec3& n) {
  if (gens.size() == 1) return cross(w, gens[0]) == Vec3{} && dot(w, gens[0]) > 0;
  const int d = sgn(det(gens[0], gens[1], n));
  return sgn(det(w, gens[1], n)) * d >= 0 && sgn(det(gens[0], w, n)) * d >= 0;
}

// The plane through s with normal n has a on one closed side and b on the other, so that
// A n B lies in the faces Fa, Fb that a and b touch it in: the hulls of s and za, zb, the
// non-shared corners on the plane. Then A n B is conv(S) if za or zb is empty (the other's
// face is conv(S)); with `touching`, for the shared vertex S = {s}, also when the plane cones
// cone(za - s), cone(zb - s) meet only in 0, which holds iff no generator of one lies in the
// other cone (an extreme ray of their intersection is a boundary ray of one of them).
Separation separates_at(const Vec3& n, const Vec3& s, const SharedCorners& sc, bool touching) {
  if (n == Vec3{}) return Separation::None;
  std::vector<int> sa, sb;
  for (const Vec3& p : sc.a_only) sa.push_back(sgn(dot(n, p - s)));
  for (const Vec3& p : sc.b_only) sb.push_back(sgn(dot(n, p - s)));
  for (const int side : {1, -1}) {
    bool ok = true;
    std::vector<Vec3> za, zb;
    for (std::size_t i = 0; i < sa.size(); ++i) {
      ok = ok && sa[i] * side >= 0;
      if (sa[i] == 0) za.push_back(sc.a_only[i] - s);
    }
    for (std::size_t i = 0; i < sb.size(); ++i) {
      ok = ok && sb[i] * side <= 0;
      if (sb[i] == 0) zb.push_back(sc.b_only[i] - s);
    }
    if (!ok) continue;
    if (za.empty() || zb.empty()) return Separation::OneTouchesOnlyS;
    if (!touching) return Separation::None;
    for (const Vec3& w : za)
      if (in_plane_cone(w, zb, n)) return Separation::None;
    for (const Vec3& w : zb)
      if (in_plane_cone(w, za, n)) return Separation::None;
    return Separation::PlaneConesApart;
  }
  return Separation::None;
}

ContactDecision shared_facet(const SharedCorners& sc) {
  const Vec3 &p = sc.shared[0], &q = sc.shared[1], &r = sc.shared[2];
  if (sgn(orient(p, q, r, sc.a_only[0])) * sgn(orient(p, q, r, sc.b_only[0])) < 0)
    return {TetContact::SharedFace, ContactBranch::FacetOpposite};
  return {TetContact::Overlap, ContactBranch::FacetSameSide};
}

// Planes through the shared edge [s, t] with normal e x w (the wedge argument of the note).
ContactDecision shared_edge(const SharedCorners& sc) {
  const Vec3& s = sc.shared[0];
  const Vec3 e = sc.shared[1] - s;
  std::vector<Vec3> ws;
  for (const Vec3& p : sc.a_only) ws.push_back(p - s);
  for (const Vec3& p : sc.b_only) ws.push_back(p - s);
  ws.push_back(sc.a_only[0] - sc.a_only[1]);
  ws.push_back(sc.b_only[0] - sc.b_only[1]);
  for (const Vec3& w : ws)
    if (separates_at(cross(e, w), s, sc, false) != Separation::None)
      return {TetContact::SharedFace, ContactBranch::EdgeSeparated};
  return {TetContact::Overlap, ContactBranch::EdgeWedgesMeet};
}

// Planes through the shared vertex s spanned by two edges at s, of either tetrahedron: every
// facet of the cone K_a - K_b is one of them, so if A n B = {s} one of them passes.
ContactDecision shared_vertex(const SharedCorners& sc) {
  const Vec3& s = sc.shared[0];
  std::vector<Vec3> edges;
  for (const Vec3& p : sc.a_only) edges.push_back(p - s);
  for (const Vec3& p : sc.b_only) edges.push_back(p - s);
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Separation how = separates_at(cross(edges[i], edges[j]), s, sc, true);
      if (how == Separation::OneTouchesOnlyS)
        return {TetContact::SharedFace, ContactBranch::VertexSeparated};
      if (how == Separation::PlaneConesApart)
        return {TetContact::SharedFace, ContactBranch::VertexPlaneCones};
    }
  return {TetContact::Overlap, ContactBranch::VertexConesMeet};
}

// The projections onto m are strictly apart.
bool strictly_separates(const StraightTet& a, const StraightTet& b, const Vec3& m) {
  const Projections p = project(a, b, m);
  return p.a_max < p.b_min || p.b_max < p.a_min;
}

ContactDecision no_shared_corner(const StraightTet& a, const StraightTet& b) {
  for (const Vec3& m : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
    if (strictly_separates(a, b, m)) return {TetContact::Apart, ContactBranch::BoxesApart};
  std::vector<Vec3> axes;
  for (const StraightTet* t : {&a, &b})
    for (const auto& f : kFacets)
      axes.push_back(
          cross(corner(*t, f[1]) - corner(*t, f[0]), corner(*t, f[2]) - corner(*t, f[0])));
  for (const auto& ea : kEdges)
    for (const auto& eb : kEdges)
      axes.push_back(
          cross(corner(a, ea[1]) - corner(a, ea[0]), corner(b, eb[1]) - corner(b, eb[0])));
  for (const Vec3& m : axes)
    if (m != Vec3{} && strictly_separates(a, b, m))
      return {TetContact::Apart, ContactBranch::AxisApart};
  return {TetContact::Overlap, ContactBranch::NoSeparatingAxis};
}

}  // namespace

std::string to_string(TetContact c) {
  switch (c) {
    case TetContact::Apart:
      return "apart";
    case TetContact::SharedFace:
      return "shared-face";
    case TetContact::Overlap:
      return "overlap";
  }
  return "?";
}

std::string to_string(ContactBranch b) {
  switch (b) {
    case ContactBranch::Identical:
      return "identical";
    case ContactBranch::FacetOpposite:
      return "facet-opposite";
    case ContactBranch::FacetSameSide:
      return "facet-same-side";
    case ContactBranch::EdgeSeparated:
      return "edge-separated";
    case ContactBranch::EdgeWedgesMeet:
      return "edge-wedges-meet";
    case ContactBranch::VertexSeparated:
      return "vertex-separated";
    case ContactBranch::VertexPlaneCones:
      return "vertex-plane-cones";
    case ContactBranch::VertexConesMeet:
      return "vertex-cones-meet";
    case ContactBranch::BoxesApart:
      return "boxes-apart";
    case ContactBranch::AxisApart:
      return "axis-apart";
    case ContactBranch::NoSeparatingAxis:
      return "no-separating-axis";
  }
  return "?";
}

int shared_corner_count(const StraightTet& a, const StraightTet& b) {
  return static_cast<int>(shared_corners(a, b).shared.size());
}

TetContact tet_contact_slow(const StraightTet& a, const StraightTet& b) {
  const int a_sign = volume_sign(a), b_sign = volume_sign(b);
  const SharedCorners sc = shared_corners(a, b);
  if (sc.shared.size() == 4) return TetContact::Overlap;
  bool meet = false;
  for (const Vec3& x : vertex_candidates(a, b)) {
    const Location in_a = locate(a, a_sign, x);
    if (!in_a.inside || !locate(b, b_sign, x).inside) continue;
    meet = true;
    // x in conv(S) iff its barycentric coordinates in a vanish off S (S is a face of a).
    for (std::size_t i = 0; i < 4; ++i)
      if (!sc.in_a[i] && !in_a.on[i]) return TetContact::Overlap;
  }
  return meet ? TetContact::SharedFace : TetContact::Apart;
}

ContactDecision tet_contact_decision(const StraightTet& a, const StraightTet& b) {
  volume_sign(a);
  volume_sign(b);
  const SharedCorners sc = shared_corners(a, b);
  switch (sc.shared.size()) {
    case 4:
      return {TetContact::Overlap, ContactBranch::Identical};
    case 3:
      return shared_facet(sc);
    case 2:
      return shared_edge(sc);
    case 1:
      return shared_vertex(sc);
    default:
      return no_shared_corner(a, b);
  }
}

TetContact tet_contact(const StraightTet& a, const StraightTet& b) {
  return tet_contact_decision(a, b).contact;
}

}  // namespace bzg
