// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier as the oracle for a whole curved layer (issue 11's "the certifier is the
// oracle"): every element regular, facets conforming, no pair of linear versions with
// intersecting interiors, and every input patch exactly the union of the facets tagged with it.
// The free boundary's planarity and closedness are checked here with test code of its own on
// the certifier's list of boundary facets.
#pragma once

#include <map>
#include <ostream>
#include <utility>
#include <string>
#include <vector>

#include "certify/checks/conformance.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/io/exact_mesh.h"
#include "reference/core/bezier_triangle.h"

namespace bzg::test {

struct LayerCertificate {
  std::size_t elements = 0, regular = 0;
  std::size_t facet_failures = 0, overlaps = 0;
  std::string conformance;
  std::size_t boundary_facets = 0;
  std::size_t curved_boundary_facets = 0;  // not planar with straight edges (Lemma 6)
  std::size_t open_boundary_edges = 0;     // boundary-facet edges not shared by exactly two
  bool ok() const {
    return regular == elements && facet_failures == 0 && overlaps == 0 && conformance == "ok" &&
           curved_boundary_facets == 0 && open_boundary_edges == 0;
  }
};

inline std::ostream& operator<<(std::ostream& os, const LayerCertificate& c) {
  return os << "LayerCertificate(" << c.regular << "/" << c.elements << " regular, " << c.facet_failures
            << " facet failures, " << c.overlaps << " overlaps, conformance " << c.conformance << ", "
            << c.boundary_facets << " boundary facets, " << c.curved_boundary_facets << " curved, "
            << c.open_boundary_edges << " open edges)";
}

inline certify::TriangleNetRaw raw_triangle(const BezierTriangle& p) {
  certify::TriangleNetRaw t{p.degree(), {}};
  for (int j = 0; j <= p.degree(); ++j)
    for (int i = 0; i + j <= p.degree(); ++i) t.points.push_back(RawPoint{p.at(i, j).x, p.at(i, j).y, p.at(i, j).z});
  return t;
}

// Lemma 6's "planar with straight edges", exactly: every control point on the corners' plane,
// and the control points of each edge on the line through its corners. (Not the affine
// lattice: an edge element's exposed facet may be parameterized non-uniformly.)
inline bool is_flat_facet(const std::vector<RawPoint>& t, int n) {
  using V = std::array<mpq_class, 3>;
  const auto sub = [](const RawPoint& p, const RawPoint& q) { return V{p[0] - q[0], p[1] - q[1], p[2] - q[2]}; };
  const auto cross = [](const V& u, const V& v) {
    return V{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  };
  const auto dot = [](const V& u, const V& v) -> mpq_class { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const RawPoint c0 = t.front(), c1 = t[static_cast<std::size_t>(n)], c2 = t.back();
  const V normal = cross(sub(c1, c0), sub(c2, c0));
  const auto on_line = [&](const RawPoint& p, const RawPoint& a, const RawPoint& b) {
    return cross(sub(b, a), sub(p, a)) == V{0, 0, 0};
  };
  std::size_t at = 0;
  for (int b = 0; b <= n; ++b)
    for (int a = 0; a + b <= n; ++a, ++at) {
      const RawPoint& p = t[at];
      if (dot(normal, sub(p, c0)) != 0) return false;
      if (b == 0 && !on_line(p, c0, c1)) return false;
      if (a + b == n && !on_line(p, c1, c2)) return false;
      if (a == 0 && !on_line(p, c2, c0)) return false;
    }
  return true;
}

inline LayerCertificate certify_layer(const ExactMesh& m, const std::vector<BezierTriangle>& input) {
  std::vector<certify::ElementNet> nets;
  std::vector<std::size_t> tags;
  for (const ExactElement& e : m.elements) {
    nets.push_back(certify::ElementNet{m.degree, e.points});
    tags.push_back(e.tag);
  }
  LayerCertificate c;
  c.elements = nets.size();
  const auto reg = certify::certify_nets(nets, tags, {});
  c.regular = reg.regular;
  const auto checks = certify::check_mesh(nets, tags, std::vector<bool>(nets.size(), true), c.regular == c.elements);
  c.facet_failures = checks.facets.failures.size();
  c.overlaps = checks.overlaps.size();
  std::vector<certify::TriangleNetRaw> patches;
  for (const BezierTriangle& p : input) patches.push_back(raw_triangle(p));
  c.conformance = certify::check_conformance(m, nets, patches).verdict;
  c.boundary_facets = checks.facets.boundary.size();
  std::map<std::pair<RawPoint, RawPoint>, int> edge_uses;  // by corners, in point_less order
  for (const certify::BoundaryFacet& b : checks.facets.boundary) {
    const auto t = certify::element_facet(nets[b.element_index], b.facet);
    const int n = m.degree;
    if (!is_flat_facet(t, n)) ++c.curved_boundary_facets;
    const std::array<RawPoint, 3> corner{t.front(), t[static_cast<std::size_t>(n)], t.back()};
    for (int e = 0; e < 3; ++e) {
      RawPoint a = corner[static_cast<std::size_t>(e)], b = corner[static_cast<std::size_t>((e + 1) % 3)];
      if (certify::point_less(b, a)) std::swap(a, b);
      ++edge_uses[{a, b}];
    }
  }
  for (const auto& [edge, uses] : edge_uses) c.open_boundary_edges += uses != 2;
  return c;
}

}  // namespace bzg::test
