// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/edge_element.h"

#include <stdexcept>

#include "reference/elements/planar_facet.h"
#include "reference/elements/tet_disjoint.h"
#include "reference/guard/guardability.h"

namespace bzg {

namespace {

EdgeElement make(BezierTet net, EdgeElementRole role) {
  require_exposed_facets_planar(net);
  return EdgeElement{std::move(net), ElementKind::InnerEdge, role, 0, 0};
}

}  // namespace

void require_exposed_facets_planar(const BezierTet& net) {
  for (int e : {1, 2})
    if (!is_planar_with_straight_edges(side_facet(net, e)))
      throw std::logic_error("edge element with a curved exposed facet (Lemma 6 violated)");
}

const char* to_string(EdgeElementRole r) {
  switch (r) {
    case EdgeElementRole::SingleOnFirst: return "single on T";
    case EdgeElementRole::SingleOnSecond: return "single on T'";
    case EdgeElementRole::Coupled: return "coupled";
    case EdgeElementRole::Auxiliary: return "auxiliary";
  }
  return "?";
}

bool strictly_inside(const std::vector<HalfSpace>& region, const Vec3& x) {
  for (const HalfSpace& h : region)
    if (dot(h.normal, x) <= h.offset) return false;
  return true;
}

std::optional<BezierTet> single_edge_element(const SectorWall& base, const SectorWall& other) {
  const FacetGuard& g = base.guard();
  if (!g.guardable()) return std::nullopt;
  const Vec3& tip = other.element->tip();
  if (!strictly_inside(g.region, tip)) return std::nullopt;
  const Scalar& s = other.element->steps.layer_fraction;
  if (s <= 0 || s >= highest_side_exit(g.region, tip, g.facet.corners())) return std::nullopt;
  return place_layers(g.facet, tip, s);
}

Scalar approximate_norm(const Vec3& v) {
  constexpr unsigned kBits = 32;
  const Scalar q = dot(v, v);
  // sqrt(a / b) = sqrt(a b) / b, scaled by 2^kBits before the integer root.
  mpz_class radicand = q.get_num() * q.get_den();
  radicand <<= 2 * kBits;
  mpz_class den = q.get_den();
  den <<= kBits;
  Scalar r{sqrt(radicand), den};
  r.canonicalize();
  return r;
}

SectorCover coupled_edge_elements(const SectorWall& first, const SectorWall& second,
                                  const FaceElementOptions& options) {
  const FacetGuard& g1 = first.guard();
  const FacetGuard& g2 = second.guard();
  if (!g1.guardable() || !g2.guardable()) return {{}, "a side facet over the edge is not guardable"};
  const Vec3 n1 = base_normal(g1.facet), n2 = base_normal(g2.facet);
  if (n1 == Vec3{} || n2 == Vec3{}) return {{}, "a side facet is degenerate"};
  const Vec3 n_mid = (1 / approximate_norm(n1)) * n1 + (1 / approximate_norm(n2)) * n2;
  std::vector<HalfSpace> planes = g1.region;
  planes.insert(planes.end(), g2.region.begin(), g2.region.end());
  for (const HalfSpace& h : planes)
    if (dot(h.normal, n_mid) <= 0)
      return {{}, "L_mid does not cross both guard regions once (n_e . n_mid <= 0 for an extreme plane)"};
  const auto c = g1.facet.corners();
  const Vec3 p_mid = rational(1, 2) * (c[0] + c[1]);
  Scalar t_star = 0;
  for (const HalfSpace& h : planes) {
    const Scalar t = (h.offset - dot(h.normal, p_mid)) / dot(h.normal, n_mid);
    if (t > t_star) t_star = t;
  }
  const Vec3 x = p_mid + t_star * n_mid;
  const Scalar chord = norm_1(c[1] - c[0]);
  const Scalar height = t_star > 0 ? t_star : chord * chord / (2 * options.length_unit * norm_1(n_mid));
  const Vec3 tip = x + (options.mu * height) * n_mid;
  const Scalar s1 = highest_side_exit(g1.region, tip, g1.facet.corners());
  const Scalar s2 = highest_side_exit(g2.region, tip, g2.facet.corners());
  const Scalar s = (s1 < s2 ? s1 : s2) / 2;
  SectorCover out;
  out.elements.push_back(make(place_layers(g1.facet, tip, s), EdgeElementRole::Coupled));
  out.elements.push_back(make(place_layers(g2.facet, tip, s), EdgeElementRole::Coupled));
  return out;
}

std::optional<std::array<std::size_t, 2>> first_overlap(const std::vector<const BezierTet*>& nets) {
  std::vector<StraightTet> linear;
  for (const BezierTet* h : nets) linear.push_back(linear_version(*h));
  for (std::size_t a = 0; a < linear.size(); ++a)
    for (std::size_t b = a + 1; b < linear.size(); ++b)
      if (!interiors_disjoint(linear[a], linear[b])) return std::array<std::size_t, 2>{a, b};
  return std::nullopt;
}

SectorCover cover_sector(const SectorWall& first, const SectorWall& second, const FaceElementOptions& options) {
  if (options.mu <= 0 || options.length_unit <= 0)
    throw std::invalid_argument("cover_sector: mu and length_unit must be positive");
  if (first_overlap({&first.element->net, &second.element->net}))
    return {{}, "the two face elements of the sector overlap (Sec. 4.6)"};
  // Each construction is kept only if its elements are interior-disjoint from both walls and
  // from each other (Sec. 4.6 on linear versions): the single element K on T, for instance,
  // crosses H' when T's tip lies inside H', which "p_tip in G_T" does not exclude.
  // The walls were just found disjoint, so only pairs with a new element are tested.
  const StraightTet walls[2] = {linear_version(first.element->net), linear_version(second.element->net)};
  const auto disjoint = [&](const SectorCover& c) {
    std::vector<StraightTet> made;
    for (const EdgeElement& e : c.elements) made.push_back(linear_version(e.net));
    for (std::size_t i = 0; i < made.size(); ++i) {
      for (const StraightTet& w : walls)
        if (!interiors_disjoint(w, made[i])) return false;
      for (std::size_t j = 0; j < i; ++j)
        if (!interiors_disjoint(made[j], made[i])) return false;
    }
    return true;
  };
  if (auto k = single_edge_element(first, second)) {
    SectorCover c{{make(std::move(*k), EdgeElementRole::SingleOnFirst)}, ""};
    if (disjoint(c)) return c;
  }
  if (auto k = single_edge_element(second, first)) {
    SectorCover c{{make(std::move(*k), EdgeElementRole::SingleOnSecond)}, ""};
    if (disjoint(c)) return c;
  }
  SectorCover c = coupled_edge_elements(first, second, options);
  if (c.covered() && !disjoint(c)) return {{}, "the coupled edge elements overlap the face elements (Sec. 4.6)"};
  return c;
}

SectorCover cover_fan(const EdgeFan& fan, const std::function<SectorWall(std::size_t, Side)>& wall,
                      const FaceElementOptions& options) {
  SectorCover out;
  for (std::size_t i = 0; i < fan.sectors.size(); ++i) {
    const Sector& s = fan.sectors[i];
    SectorCover c = cover_sector(wall(s.first, s.first_side), wall(s.second, s.second_side), options);
    if (!c.covered()) return {{}, "sector " + std::to_string(i) + ": " + c.uncoverable};
    for (EdgeElement& el : c.elements) {
      el.sector = i;
      out.elements.push_back(std::move(el));
    }
  }
  return out;
}

}  // namespace bzg
