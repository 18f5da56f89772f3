// SPDX-License-Identifier: AGPL-3.0-or-later
// The free boundary of the curved layer (Sec. 4.4): the facets of face and edge elements that
// no other layer element shares. By Lemma 6 they are planar triangles with straight edges, so
// the space left to mesh is a polyhedral domain; their control points are what the straight
// elements must adopt where they touch them (Algorithm 5). Exact.
//
// Points on the faces of straight tetrahedra are named by their lattice position: the corners
// with positive barycentric weight and those weights (degree n), sorted by corner. A point of a
// free facet and the control point of a straight tetrahedron at the same position get the same
// name, whatever the element's corner order.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "reference/core/bezier_tet.h"

namespace bzg {

struct LatticeKey {
  std::vector<std::pair<Vec3, int>> terms;  // (corner, weight > 0), sorted by lex_less of corner
  friend bool operator<(const LatticeKey& a, const LatticeKey& b);
};

// The name of the lattice point with barycentric weights w (summing to n) over `corners`.
LatticeKey lattice_key(const std::array<Vec3, 4>& corners, const std::array<int, 4>& w);

// Three corners sorted by lex_less: a facet's name regardless of orientation.
using FacetKey = std::array<Vec3, 3>;
FacetKey facet_key(std::array<Vec3, 3> corners);
struct FacetKeyLess {
  bool operator()(const FacetKey& a, const FacetKey& b) const;
};
using FacetSet = std::set<FacetKey, FacetKeyLess>;

struct FreeFacet {
  std::array<Vec3, 3> corners;  // (c1 - c0) x (c2 - c0) points away from the layer element
  std::size_t element = 0;      // index into the layer elements given
};

struct Vec3Less {
  bool operator()(const Vec3& a, const Vec3& b) const;
};

struct FreeBoundary {
  int degree = 1;
  std::vector<FreeFacet> facets;
  FacetSet keys;                        // of the facets
  std::set<Vec3, Vec3Less> vertices;    // the facets' corners: a prescribed point's key holds only these
  std::map<LatticeKey, Vec3> prescribed;    // control points on free facets, edges and corners included
  std::size_t not_flat = 0;                 // facets not planar with straight edges (Lemma 6: 0)
};

// Which of a tetrahedron's corners are vertices of the free boundary. A lattice point can be
// prescribed only if every corner with a positive weight is one (prescribed keys are made of
// free facets' corners), which saves the map lookups of points inside the domain.
std::array<bool, 4> free_corners(const std::array<Vec3, 4>& corners, const FreeBoundary& free);
bool may_be_prescribed(const std::array<bool, 4>& free_corner, const std::array<int, 4>& w);

// Facet m of a tetrahedron's corners (the one opposite corner m), oriented outward for a
// positively oriented tetrahedron (Sec. 3.1's corner order p_000, p_n00, p_0n0, p_00n).
std::array<Vec3, 3> outward_facet(const std::array<Vec3, 4>& corners, int m);

// Precondition: the elements are positively oriented, of one degree, and pairwise share whole
// facets with identical control points (C0), as the curved layer's elements do.
FreeBoundary free_boundary(const std::vector<const BezierTet*>& elements);

}  // namespace bzg
