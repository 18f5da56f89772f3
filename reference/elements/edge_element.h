// SPDX-License-Identifier: AGPL-3.0-or-later
// Inner edge elements (Sec. 4.3.1, Algorithm 3): the one or two Bezier tetrahedra that fill
// the gap sector between two adjacent face elements H, H' at a curved edge e, conforming to
// both side facets T (of H) and T' (of H') over e. Exact rationals.
//
// Every edge element here has the same shape: its base is a side facet (or, for Algorithm 4,
// an auxiliary triangle) whose edge 0 lies on e; its layers k > 0 are the uniform lattice of
// the straight tetrahedron (tip + s (c_i - tip), tip) of place_layers. So its side facet 0
// (over e) is the one it shares with its neighbour in the fan, and side facets 1 and 2 stand
// on straight edges and are planar: those are its exposed facets (Lemma 6).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reference/elements/edge_sectors.h"
#include "reference/elements/face_element.h"

namespace bzg {

// How an edge element was made: the single element K of Algorithm 3 (on T or on T'), one
// of the coupled pair K, K' with the shared tip on L_mid, or a face element of the auxiliary
// triangle S of Algorithm 4 (the purple elements of Fig. 9).
enum class EdgeElementRole { SingleOnFirst, SingleOnSecond, Coupled, Auxiliary };
const char* to_string(EdgeElementRole r);

struct EdgeElement {
  BezierTet net;  // base edge 0 on e; side facets 1 and 2 exposed
  ElementKind kind = ElementKind::InnerEdge;
  EdgeElementRole role = EdgeElementRole::Coupled;
  // Provenance, set by whoever knows it (the curved layer): the patch-mesh edge and the
  // sector around it.
  std::size_t edge = 0;
  std::size_t sector = 0;
};

// One side of a sector: a face element (or an auxiliary element) and its base edge on e.
struct SectorWall {
  const FaceElement* element = nullptr;
  int edge = 0;
  const FacetGuard& guard() const { return element->facets[static_cast<std::size_t>(edge)]; }
};

// Algorithm 3's result for one sector: the elements, or why the sector is not coverable.
struct SectorCover {
  std::vector<EdgeElement> elements;
  std::string uncoverable;  // empty when covered
  bool covered() const { return uncoverable.empty(); }
};

// Lemma 6 as an invariant where elements are made: side facets 1 and 2 planar with straight
// edges, exactly; throws std::logic_error otherwise (a bug, not a property of the input).
void require_exposed_facets_planar(const BezierTet& net);

// Points strictly inside every half-space (the interior of G).
bool strictly_inside(const std::vector<HalfSpace>& region, const Vec3& x);

// Step "if p_tip in G_S and q' is higher than q" for base S = first's facet and the other
// element's tip and layer fraction s': the tip strictly inside G_S, and 0 < s' below the
// highest exit fraction of the edges from the tip to S's corners, so that the layer-1 points
// tip + s' (c - tip), which must be the other element's own layer-1 points for the shared
// facet to conform, are strictly inside G_S (the paper's "q' above q", with q on Q_1).
// Then the single element K; nothing otherwise.
std::optional<BezierTet> single_edge_element(const SectorWall& base, const SectorWall& other);

// |v| rounded down to a relative 2^-32 by an exact integer square root: the unit normals of
// L_mid's direction without irrational numbers. Only a direction is built from it; every
// test on that direction is exact.
Scalar approximate_norm(const Vec3& v);

// Steps "compute line L_mid", "n_e . n_mid > 0 for all extreme planes", "x <- highest
// intersection", "p_tip <- x + mu h_x n_mid", "q points", "layers": the coupled pair K, K'
// with one tip, or the reason it cannot be built. n_mid = n_T / |n_T| + n_T' / |n_T'|
// (approximate_norm), p_mid the midpoint of e's chord, h_x n_mid-hat = t* n_mid since x =
// p_mid + t* n_mid (Sec. 4.7: no square root); t* = 0 (everything planar) takes the height
// |e|_1^2 / (2 L) along n_mid / |n_mid|_1, L = options.length_unit, as tip_point does for
// planar face elements. One layer fraction, half the smaller exit fraction of the two, so that
// the facet K and K' share over e conforms.
SectorCover coupled_edge_elements(const SectorWall& first, const SectorWall& second,
                                  const FaceElementOptions& options);

// The first pair (a, b), a < b, of tetrahedra whose linear versions' interiors intersect.
std::optional<std::array<std::size_t, 2>> first_overlap(const std::vector<const BezierTet*>& nets);

// Algorithm 3 for one sector: the single element on T, else on T', else the coupled pair,
// else 'uncoverable' with the reason. A construction whose elements' linear versions overlap
// the walls or each other is not taken (the paper's "disjoint by construction" holds only
// when the two face elements leave a gap; Algorithm 1 then subdivides, Sec. 4.6 and Lemma 12).
// Precondition: both walls stand on e (their base edges' control points are e's, in either
// direction).
SectorCover cover_sector(const SectorWall& first, const SectorWall& second, const FaceElementOptions& options);

// Algorithm 3 on every sector of an edge's fan, "for all sectors ... to attempt to create the
// edge elements of e": wall(surface, side) is the element standing on that side of that
// surface. The elements carry their sector index; the first uncoverable sector makes the
// whole edge uncoverable, with the sector named in the reason.
SectorCover cover_fan(const EdgeFan& fan, const std::function<SectorWall(std::size_t, Side)>& wall,
                      const FaceElementOptions& options);

}  // namespace bzg
