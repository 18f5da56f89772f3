// SPDX-License-Identifier: AGPL-3.0-or-later
// Facet conformity of a curved tetrahedral mesh: every facet is shared by at most two
// elements; a shared facet has exactly the same control points on both sides (C0) and the two
// elements induce opposite orientations on it (they lie on opposite sides). Facets of one
// element are the Bezier triangles of certify/io/exact_mesh.h's table.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "certify/checks/element.h"

namespace bzg::certify {

// Facet f (0..3) of an element as a triangle net of the same degree (j outer, i inner):
// f = 0: T(a,b) = p_0ab; f = 1: p_a0b; f = 2: p_ab0; f = 3: p_(n-a-b)ab.
std::vector<RawPoint> element_facet(const ElementNet& e, int f);

// +1 if facet f's corner order is outward for a positively oriented element, -1 if inward.
int outward_sign(int f);

struct FacetFailure {
  std::size_t element = 0;  // tags
  std::size_t other = 0;
  int facet = 0;
  std::string what;
};

struct BoundaryFacet {
  std::size_t element_index = 0;
  int facet = 0;
};

struct FacetCheck {
  std::size_t interior = 0;
  std::vector<BoundaryFacet> boundary;
  std::vector<FacetFailure> failures;
};

// The exact version on control points, kept for comparison tests.
FacetCheck check_facets(const std::vector<ElementNet>& elements, const std::vector<std::size_t>& tags);

class MeshView;
class Workers;
// The same check on point ids (mesh_view.h): facets grouped by their corner ids and matched
// by their ids under the six re-indexings, which decides exactly what comparing the control
// points decides, without converting a single element.
// On `threads` threads; the result does not depend on their number.
FacetCheck check_facets(const MeshView& mesh, unsigned threads = 1);
FacetCheck check_facets(const MeshView& mesh, Workers& workers);  // on the team's threads

// Storage index (simplex.h) of point (a, b) of facet f of a degree-n element, as element_facet.
std::size_t facet_point(int n, int f, int a, int b);
// facet_point of every point of facet f in triangle storage order, for degrees 1 to
// kMaxCertifyDegree (std::invalid_argument otherwise); a table built once.
const std::vector<std::uint32_t>& facet_points(int n, int f);

// The ids of facet f of element e in element_facet's order (resized to the facet's size).
void facet_ids(const MeshView& mesh, std::size_t e, int f, std::vector<std::uint32_t>& out);

// Re-indexings of a triangle net: rotation (q_ij = p_(n-i-j)i, even) and reversal (q_ij = p_ji,
// odd), as used to match two facets.
std::vector<RawPoint> rotate_triangle(const std::vector<RawPoint>& t, int n);
std::vector<RawPoint> reverse_triangle(const std::vector<RawPoint>& t, int n);

bool point_less(const RawPoint& a, const RawPoint& b);

}  // namespace bzg::certify
