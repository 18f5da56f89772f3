// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/face_element.h"

#include <stdexcept>

#include "reference/guard/guardability.h"

namespace bzg {

namespace {

// n in the cone of the normals, i.e. n = sum lambda_T m_T with lambda >= 0 (Caratheodory:
// one, two or three of them suffice). By LP duality, exactly then is the height n.x bounded
// below on {x : m_T . x >= c_T}.
bool in_cone(const Vec3& n, const std::vector<Vec3>& m) {
  for (const Vec3& a : m)
    if (cross(a, n) == Vec3{} && dot(a, n) > 0) return true;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = i + 1; j < m.size(); ++j) {
      const Vec3 ab = cross(m[i], m[j]);
      if (ab == Vec3{} || dot(ab, n) != 0) continue;
      if (dot(cross(n, m[j]), ab) >= 0 && dot(cross(m[i], n), ab) >= 0) return true;
    }
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = i + 1; j < m.size(); ++j)
      for (std::size_t k = j + 1; k < m.size(); ++k) {
        const Scalar d = det(m[i], m[j], m[k]);
        if (d == 0) continue;
        if (det(n, m[j], m[k]) / d >= 0 && det(m[i], n, m[k]) / d >= 0 && det(m[i], m[j], n) / d >= 0)
          return true;
      }
  return false;
}

// The point on the three planes m.x = c (Cramer), if they are independent.
std::optional<Vec3> meet(const HalfSpace& a, const HalfSpace& b, const HalfSpace& c) {
  const Scalar d = det(a.normal, b.normal, c.normal);
  if (d == 0) return std::nullopt;
  Vec3 x = a.offset * cross(b.normal, c.normal);
  x += b.offset * cross(c.normal, a.normal);
  x += c.offset * cross(a.normal, b.normal);
  return (1 / d) * x;
}

}  // namespace

std::optional<Vec3> lowest_point(const std::vector<HalfSpace>& region, const Vec3& n) {
  std::vector<Vec3> normals;
  for (const HalfSpace& h : region) normals.push_back(h.normal);
  if (!in_cone(n, normals)) return std::nullopt;
  std::optional<Vec3> best;
  for (std::size_t i = 0; i < region.size(); ++i)
    for (std::size_t j = i + 1; j < region.size(); ++j)
      for (std::size_t k = j + 1; k < region.size(); ++k) {
        const auto x = meet(region[i], region[j], region[k]);
        if (!x || !in_region(region, *x)) continue;
        if (!best || dot(*x, n) < dot(*best, n)) best = x;
      }
  return best;
}

bool in_prism_core(const Corners& c, const Vec3& n, const Vec3& x) {
  const Scalar core = rational(1, 6);
  for (std::size_t e = 0; e < 3; ++e) {
    const Vec3& a = c[e];
    const Vec3& b = c[(e + 1) % 3];
    // The barycentric coordinate of x's projection at the corner opposite edge e.
    const Scalar lambda = det(b - a, x - a, n) / det(b - a, c[(e + 2) % 3] - a, n);
    if (lambda < core) return false;
  }
  return true;
}

Vec3 center_line_point(const std::vector<HalfSpace>& region, const Corners& c, const Vec3& n) {
  const Vec3 centroid = rational(1, 3) * (c[0] + c[1] + c[2]);
  std::optional<Scalar> t;
  for (const HalfSpace& h : region) {
    const Scalar ti = (h.offset - dot(h.normal, centroid)) / dot(h.normal, n);
    if (!t || ti > *t) t = ti;
  }
  return centroid + t.value_or(0) * n;
}

Vec3 tip_point(const Vec3& x, const Corners& c, const Vec3& n, const Scalar& mu, const Scalar& length_unit) {
  const Scalar h = dot(x - c[0], n) / dot(n, n);  // h_x / |n|
  if (h == 0) return x + (mu / (2 * length_unit)) * n;
  return x + (mu * h) * n;
}

Scalar highest_side_exit(const std::vector<HalfSpace>& region, const Vec3& tip, const Corners& c) {
  Scalar s_min = 1;
  for (const Vec3& corner : c) {
    const Vec3 d = corner - tip;
    for (const HalfSpace& h : region) {
      const Scalar md = dot(h.normal, d);
      if (md >= 0) continue;  // moving down this edge never leaves this half-space
      const Scalar s = (h.offset - dot(h.normal, tip)) / md;
      if (s < s_min) s_min = s;
    }
  }
  return s_min;
}

BezierTet place_layers(const BezierTriangle& p, const Vec3& tip, const Scalar& s) {
  const int n = p.degree();
  const Corners c = p.corners();
  auto h = BezierTet::filled(n, Vec3{});
  for_each_triangle_index(n, [&](int i, int j) { h.at(i, j, 0) = p.at(i, j); });
  if (n == 1) {
    h.at(0, 0, 1) = tip;
    return h;
  }
  std::array<Vec3, 3> q;
  for (std::size_t i = 0; i < 3; ++i) q[i] = tip + s * (c[i] - tip);
  for_each_tet_index(n, [&](int i, int j, int k) {
    if (k == 0) return;
    h.at(i, j, k) = q[0] + rational(i, n - 1) * (q[1] - q[0]) + rational(j, n - 1) * (q[2] - q[0]) +
                    rational(k - 1, n - 1) * (tip - q[0]);
  });
  return h;
}

const char* to_string(Side s) { return s == Side::Positive ? "+n" : "-n"; }

Side opposite(Side s) { return s == Side::Positive ? Side::Negative : Side::Positive; }

FacetGuard facet_guard(const BezierTriangle& facet) {
  FacetGuard g{facet, std::nullopt, {}};
  for (int r = 0; r < 3; ++r) {
    if (!is_guardable(rotated(facet, r))) continue;
    auto region = guard_region(facet, {r});
    if (!region) continue;
    g.rotation = r;
    g.region = std::move(*region);
    break;
  }
  return g;
}

std::optional<FaceElement> face_element(const BezierTriangle& p, const std::vector<int>& rotations,
                                        const FaceElementOptions& options) {
  if (options.mu <= 0) throw std::invalid_argument("face_element: mu must be positive");
  if (options.length_unit <= 0) throw std::invalid_argument("face_element: length_unit must be positive");
  if (rotations.empty()) return std::nullopt;
  FaceElementSteps steps;
  steps.normal = base_normal(p);
  const Vec3& n = steps.normal;
  if (n == Vec3{}) return std::nullopt;
  auto region = guard_region(p, rotations);
  if (!region) return std::nullopt;
  for (const HalfSpace& h : *region)
    if (dot(h.normal, n) <= 0) return std::nullopt;  // Lemma 1's premise fails
  steps.region = *region;
  const Corners c = p.corners();
  steps.lowest = lowest_point(steps.region, n);
  steps.used_center_line = !steps.lowest || !in_prism_core(c, n, *steps.lowest);
  steps.x = steps.used_center_line ? center_line_point(steps.region, c, n) : *steps.lowest;
  steps.tip = tip_point(steps.x, c, n, options.mu, options.length_unit);
  // Layer 1 halfway between the tip and the highest exit p of the side edges: strictly
  // inside G_P. Through p itself (the paper's Q_1) a layer-1 point can lie on an extreme
  // plane whose maximizing control point is its base point, and det J vanishes there.
  steps.exit_fraction = highest_side_exit(steps.region, steps.tip, c);
  steps.layer_fraction = steps.exit_fraction / 2;
  FaceElement out{place_layers(p, steps.tip, steps.layer_fraction), ElementKind::Face, rotations,
                  steps, {}};
  for (int e = 0; e < 3; ++e)
    out.facets[static_cast<std::size_t>(e)] = facet_guard(side_facet(out.net, e));
  return out;
}

std::optional<FaceElement> strong_face_element(const BezierTriangle& p,
                                               const FaceElementOptions& options) {
  const auto ok = orthogonally_guardable_rotations(p);
  std::vector<int> rotations;
  for (int r = 0; r < 3; ++r)
    if (ok[static_cast<std::size_t>(r)] && rotations.size() < 2) rotations.push_back(r);
  if (rotations.size() < 2) return std::nullopt;
  return face_element(p, rotations, options);
}

std::optional<FaceElement> patch_face_element(std::size_t patch, const ParamTriangle& domain,
                                              const BezierTriangle& net, Side side,
                                              const FaceElementOptions& options) {
  auto h = strong_face_element(side == Side::Positive ? net : reverse(net), options);
  if (!h) return std::nullopt;
  h->patch = patch;
  h->domain = domain;
  h->side = side;
  return h;
}

int element_edge(Side side, int patch_edge) {
  // reverse(P) has corners (c0, c2, c1): its edge e runs along P's edge 2 - e, backwards.
  return side == Side::Positive ? patch_edge : 2 - patch_edge;
}

BezierTriangle side_facet(const BezierTet& h, int e) {
  if (e < 0 || e > 2) throw std::invalid_argument("side_facet: edge must be 0, 1 or 2");
  const int n = h.degree();
  auto out = BezierTriangle::filled(n, Vec3{});
  // Corners (c_e, c_(e+1), tip) with weights (n - a - b, a, b) on them.
  for_each_triangle_index(n, [&](int a, int b) {
    const int rest = n - a - b;
    if (e == 0) out.at(a, b) = h.at(a, 0, b);
    if (e == 1) out.at(a, b) = h.at(rest, a, b);
    if (e == 2) out.at(a, b) = h.at(0, rest, b);
  });
  return out;
}

std::array<BezierTriangle, 3> side_facets(const BezierTet& h) {
  return {side_facet(h, 0), side_facet(h, 1), side_facet(h, 2)};
}

}  // namespace bzg
