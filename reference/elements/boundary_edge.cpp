// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/boundary_edge.h"

#include <optional>

#include "reference/elements/edge_sectors.h"
#include "reference/guard/guardability.h"

namespace bzg {

namespace {

// Coordinates in the plane frame (d, w) at an endpoint; only signs and cross products of them
// are used, so d and w need not be unit or of equal length.
struct PlaneFrame {
  Vec3 d, w;
  Scalar x(const Vec3& v) const { return dot(v, d); }
  Scalar y(const Vec3& v) const { return dot(v, w); }
  // a makes a smaller angle with d than b (both with y > 0).
  bool closer(const Vec3& a, const Vec3& b) const { return x(a) * y(b) - y(a) * x(b) > 0; }
};

// The constraint directions on the w side of d; false if one lies along d itself.
bool constraint_directions(const PlaneFrame& f, const Vec3& n, const EndpointConstraints& c,
                           std::vector<Vec3>& out) {
  const auto consider = [&](const Vec3& u) {
    if (f.y(u) > 0) out.push_back(u);
    return !(f.y(u) == 0 && f.x(u) > 0);
  };
  // The half-line in which the wedge (c1, c2) at p meets the base plane, if any; nothing when
  // the wedge lies in the base plane (its edges come in as chords).
  const auto trace = [&](const std::array<Vec3, 2>& wedge) -> std::optional<Vec3> {
    const auto& [c1, c2] = wedge;
    const Vec3 m = cross(c1, c2);  // the wedge's plane normal, oriented c1 -> c2
    const Vec3 u = cross(n, m);    // the intersection line's direction
    if (u == Vec3{}) return std::nullopt;
    for (const Vec3& half : {u, -u})
      if (dot(cross(c1, half), m) >= 0 && dot(cross(half, c2), m) >= 0) return half;
    return std::nullopt;
  };
  for (const auto& wedge : c.wedges)
    if (const auto half = trace(wedge); half && !consider(*half)) return false;
  for (const Vec3& chord : c.chords)
    if (dot(chord, n) == 0 && !consider(chord)) return false;
  const auto along_chord = [&](const Vec3& u) { return f.y(u) == 0 && f.x(u) > 0; };
  for (const auto& cap : c.caps) {
    if (const auto half = trace(cap); half && !along_chord(*half)) consider(*half);
    if (dot(cap[1], n) == 0 && !along_chord(cap[1])) consider(cap[1]);  // a cap in the base plane
  }
  return true;
}

// Edge `edge` of `patch` running from a to b, the patch's base normal n, and w = (b - a) x n:
// in the base plane, perpendicular to the chord, away from the patch's third corner.
struct EdgeFrame {
  std::vector<Vec3> points;  // e's control points, a first
  Vec3 a, b, n, w;
};

EdgeFrame edge_frame(const BezierTriangle& patch, int edge) {
  EdgeFrame f{edge_control_points(patch, edge), {}, {}, base_normal(patch), {}};
  f.a = f.points.front();
  f.b = f.points.back();
  f.w = cross(f.b - f.a, f.n);
  return f;
}

// S's direction at p1, and whether a constraint (not the pi / 3 cap alone) chose it.
struct Direction {
  Vec3 v;
  bool constrained = false;
};

std::optional<Direction> choose_direction(const Vec3& p1, const Vec3& p2, const Vec3& n, const Vec3& w,
                                          const EndpointConstraints& constraints) {
  const PlaneFrame f{p2 - p1, w};
  std::vector<Vec3> candidates;
  if (!constraint_directions(f, n, constraints, candidates)) return std::nullopt;
  const Vec3 d1 = (1 / norm_1(f.d)) * f.d;
  Direction best{d1 + (1 / (2 * norm_1(w))) * w};  // the pi / 3 cap
  if (!candidates.empty()) {
    Vec3 closest = candidates.front();
    for (const Vec3& u : candidates)
      if (f.closer(u, closest)) closest = u;
    const Vec3 half = 2 * d1 + (1 / norm_1(closest)) * closest;  // theta < phi / 2
    if (f.closer(half, best.v)) best = {half, true};
  }
  if (constraints.max_tan2 && tan_squared(best.v, f.d, w) > *constraints.max_tan2) {
    // tan = s |w| / |d| <= sqrt(max_tan2) for s <= sqrt(max_tan2 |d|^2 / |w|^2).
    best = {f.d + sqrt_lower(*constraints.max_tan2 * dot(f.d, f.d) / dot(w, w)) * w, true};
  }
  return best;
}

}  // namespace

std::optional<Vec3> auxiliary_direction(const Vec3& p1, const Vec3& p2, const Vec3& n, const Vec3& w,
                                        const EndpointConstraints& constraints) {
  const auto d = choose_direction(p1, p2, n, w, constraints);
  if (!d) return std::nullopt;
  return d->v;
}

Scalar tan_squared(const Vec3& v, const Vec3& d, const Vec3& w) {
  const Scalar vw = dot(v, w), vd = dot(v, d);
  return vw * vw * dot(d, d) / (vd * vd * dot(w, w));
}

std::optional<Scalar> auxiliary_tan2(const BezierTriangle& patch, int edge, bool at_first,
                                     const EndpointConstraints& constraints) {
  const EdgeFrame f = edge_frame(patch, edge);
  const Vec3& p1 = at_first ? f.a : f.b;
  const Vec3& p2 = at_first ? f.b : f.a;
  const auto d = choose_direction(p1, p2, f.n, f.w, constraints);
  if (!d || !d->constrained) return std::nullopt;
  return tan_squared(d->v, p2 - p1, f.w);
}

Vec3 auxiliary_cap(const BezierTriangle& patch, int edge, bool at_first) {
  const EdgeFrame f = edge_frame(patch, edge);
  const Vec3 d = at_first ? f.b - f.a : f.a - f.b;
  return (1 / norm_1(d)) * d + (1 / (2 * norm_1(f.w))) * f.w;
}

std::optional<BezierTriangle> auxiliary_triangle(const BezierTriangle& patch, int edge,
                                                 const std::array<EndpointConstraints, 2>& at_ends,
                                                 std::string* why) {
  const EdgeFrame f = edge_frame(patch, edge);
  const std::vector<Vec3>& e = f.points;
  const Vec3 &a = f.a, &b = f.b, &n = f.n, &w = f.w;
  const auto v1 = auxiliary_direction(a, b, n, w, at_ends[0]);
  const auto v2 = auxiliary_direction(b, a, n, w, at_ends[1]);
  if (!v1 || !v2) {
    if (why) *why = "a triangle or edge at an endpoint lies along the edge's chord (no angle for S)";
    return std::nullopt;
  }
  // a + alpha v1 = b + beta v2, solved in the plane.
  const Scalar alpha = dot(cross(b - a, *v2), n) / dot(cross(*v1, *v2), n);
  const Vec3 apex = a + alpha * *v1;
  const int deg = patch.degree();
  auto s = BezierTriangle::filled(deg, Vec3{});
  for_each_triangle_index(deg, [&](int i, int j) {
    if (j == 0) {
      s.at(i, 0) = e[static_cast<std::size_t>(deg - i)];
      return;
    }
    s.at(i, j) = rational(deg - i - j, deg) * b + rational(i, deg) * a + rational(j, deg) * apex;
  });
  return s;
}

BezierTriangle other_side(const BezierTriangle& s) { return rotated(reverse(s), 2); }

std::optional<FaceElement> auxiliary_face_element(const BezierTriangle& s, const FaceElementOptions& options) {
  if (auto h = strong_face_element(s, options); h && h->facets[0].guardable()) return h;
  const auto ok = orthogonally_guardable_rotations(s);
  for (int r : {0, 1}) {  // rotations whose origin corner, c0 or c1, is on edge 0
    if (!ok[static_cast<std::size_t>(r)]) continue;
    if (auto h = face_element(s, {r}, options); h && h->facets[0].guardable()) return h;
  }
  return std::nullopt;
}

SectorCover boundary_edge_elements(const BezierTriangle& patch, int edge, const FaceElement& positive,
                                   const FaceElement& negative,
                                   const std::array<EndpointConstraints, 2>& at_ends,
                                   const FaceElementOptions& options) {
  std::string why;
  const auto s = auxiliary_triangle(patch, edge, at_ends, &why);
  if (!s) return {{}, why};
  const auto k = auxiliary_face_element(*s, options);
  const auto k2 = auxiliary_face_element(other_side(*s), options);
  if (!k || !k2) return {{}, "the auxiliary triangle S is not orthogonally guardable"};
  const auto fan = edge_fan(edge_control_points(patch, edge),
                            {EdgeSurface{patch, edge, false}, EdgeSurface{*s, 0, true}}, &why);
  if (!fan) return {{}, why};
  SectorCover out;
  const auto wall = [&](std::size_t surface, Side side) {
    if (surface == 0) return SectorWall{side == Side::Positive ? &positive : &negative, element_edge(side, edge)};
    return SectorWall{side == Side::Positive ? &*k : &*k2, 0};
  };
  for (const FaceElement* aux : {&*k, &*k2}) {
    require_exposed_facets_planar(aux->net);
    out.elements.push_back(EdgeElement{aux->net, ElementKind::BoundaryEdge, EdgeElementRole::Auxiliary, 0, 0});
  }
  SectorCover red = cover_fan(*fan, wall, options);
  if (!red.covered()) return red;
  for (EdgeElement& el : red.elements) {
    el.kind = ElementKind::BoundaryEdge;
    out.elements.push_back(std::move(el));
  }
  return out;
}

}  // namespace bzg
