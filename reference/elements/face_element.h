// SPDX-License-Identifier: AGPL-3.0-or-later
// Face elements (Sec. 4.2, Algorithm 2): a Bezier tetrahedron on one side of a Bezier
// triangle P whose base is P exactly and which is regular by construction (Lemma 2). One
// function per step of Algorithm 2; face_element runs them in order. Exact rationals.
//
// Side: the element lies on the side of the base normal n = (p_n0 - p_00) x (p_0n - p_00);
// the element on the other side is the face element of reverse(P).
//
// Side facets (Lemma 3), one documented convention everywhere: side facet e of a tetrahedron
// with base corners (c0, c1, c2) and tip is the facet over base edge e (from c_e to
// c_(e+1)), as a Bezier triangle with corners (c_e, c_(e+1), tip). Its edge 0 is base edge e in
// the same direction, and its normal (c_(e+1) - c_e) x (tip - c_e) points out of the
// tetrahedron when det J > 0. This is a re-indexing (a rotation) of Lemma 3's (k, j) indexing
// {p_0jk}; guardability is looked up over all three rotations (facet_guard), so the choice
// does not change which facets count as guardable.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "reference/core/bezier_tet.h"
#include "reference/core/param_domain.h"
#include "reference/elements/element_kind.h"
#include "reference/guard/guard_region.h"

namespace bzg {

using Corners = std::array<Vec3, 3>;  // p_000, p_n00, p_0n0

// Which side of its patch a face element lies on: Positive along the patch's base normal,
// Negative along minus it (the face element of reverse(P)).
enum class Side { Positive, Negative };
const char* to_string(Side s);
Side opposite(Side s);

// Step "lowest point x of G_P": the vertex of G_P of least height over the base, if G_P has
// vertices and the height is bounded below on it (n in the cone of the region's normals);
// ties go to the first vertex in the order of the plane triples. Nothing otherwise (for
// instance a planar triangle, whose G_P is a half-space): then Algorithm 2 uses L_c.
std::optional<Vec3> lowest_point(const std::vector<HalfSpace>& region, const Vec3& n);

// Step "x in the interior of prism M", made stricter: x's barycentric coordinates over the
// base (its projection along n) are all at least kPrismCore = 1/6, i.e. x lies in the prism
// over the middle of the base, not merely inside M. The paper's Lemma 11 needs x to "converge
// to the interior of the sub-triangle" so that base angles vanish under subdivision; a lowest
// point that stays within O(h^2) of an edge of a piece of size h keeps a fixed base angle at
// that edge (measured: 43 degrees through 8 levels of 1:4 splits towards a vertex), and such
// face elements overlap their neighbours in sharp sectors forever. Outside the core, L_c is
// used, as the paper does outside M.
bool in_prism_core(const Corners& c, const Vec3& n, const Vec3& x);

// Step "x <- highest intersection of L_c with the extreme planes": L_c runs through the
// centroid of the corners along n. Precondition: every normal m of the region has m.n > 0.
Vec3 center_line_point(const std::vector<HalfSpace>& region, const Corners& c, const Vec3& n);

// Step "p_00n <- x + mu h_x n", with h_x n-hat = ((x - p_000).n / n.n) n (Sec. 4.7: no square
// root). When h_x = 0 (planar), h_x n-hat is replaced by n / (2 L), a height of area / L
// ("proportional to the base triangle area"), L = length_unit: a length of the whole input, so
// that the construction does not depend on the unit of length, while the height still shrinks
// like the area under subdivision (which Lemma 11 needs for planar triangles).
Vec3 tip_point(const Vec3& x, const Corners& c, const Vec3& n, const Scalar& mu,
               const Scalar& length_unit = 1);

// Step "p <- highest intersection of the side edges tip-p with the extreme planes", as the
// fraction s of the way from the tip down the side edges (all three edges reach the height
// of p at the same s). Precondition: the tip is inside the region. With the tip strictly
// inside, s > 0 and every point tip + t (c_i - tip), 0 <= t < s, is strictly inside.
Scalar highest_side_exit(const std::vector<HalfSpace>& region, const Vec3& tip, const Corners& c);

// Step "place layers k > 0 above q": layer 0 is P; layers k >= 1 are the uniform (affine)
// lattice of degree n - 1 of the tetrahedron (q0, q1, q2, tip), q_i = tip + s (c_i - tip),
// with layer 1 on the plane Q_1 and layer n the tip (Fig. 7).
BezierTet place_layers(const BezierTriangle& p, const Vec3& tip, const Scalar& s);

// What Algorithm 2 computed, for tests and teaching.
struct FaceElementSteps {
  Vec3 normal;
  std::vector<HalfSpace> region;
  std::optional<Vec3> lowest;
  bool used_center_line = false;
  Vec3 x, tip;
  Scalar exit_fraction;   // s of highest_side_exit: the paper's Q_1 passes through tip + s (c - tip)
  Scalar layer_fraction;  // what the net uses: layer 1 is q_i = tip + layer_fraction (c_i - tip)
};

// A side facet with what Algorithm 3 needs of it (Sec. 4.3.1): its guard region G_T in the
// first index rotation r in which it is guardable (Def. 3), rotated(facet, r)'s tangent
// planes through the facet's extreme control points. No rotation: not guardable.
struct FacetGuard {
  BezierTriangle facet;
  std::optional<int> rotation;
  std::vector<HalfSpace> region;
  bool guardable() const { return rotation.has_value(); }
};
FacetGuard facet_guard(const BezierTriangle& facet);

struct FaceElement {
  BezierTet net;
  ElementKind kind = ElementKind::Face;
  std::vector<int> rotations;  // index rotations whose tangent planes bound the guard region
  FaceElementSteps steps;
  std::array<FacetGuard, 3> facets;  // side facet e over base edge e (convention above)
  // Provenance, set by patch_face_element: the input patch, the parameter triangle of the
  // patch this element stands on, and the side. The base is that sub-patch for Positive and
  // its reverse for Negative, whose base edge e lies on the sub-patch's edge 2 - e.
  std::size_t patch = 0;
  ParamTriangle domain = unit_param_triangle();
  Side side = Side::Positive;
  const Vec3& tip() const { return steps.tip; }
};

struct FaceElementOptions {
  Scalar mu = 1;           // tip height over x, relative to h_x (Fig. 20); must be > 0
  Scalar length_unit = 1;  // L of the planar fallback heights (tip_point); must be > 0
};

// Algorithm 2 with the guard region of the given rotations: {0} (Lemma 2; P must be
// orthogonally guardable) or two rotations in which P is orthogonally guardable (Lemma 4).
// Nothing if the list is empty (no guard region at all: an "element" over it would be
// vacuously guarded and can be irregular), a rotation has no tangent planes, or a tangent
// plane does not support n (then P is not orthogonally guardable in that rotation).
// Throws std::invalid_argument if options.mu <= 0 or options.length_unit <= 0.
std::optional<FaceElement> face_element(const BezierTriangle& p, const std::vector<int>& rotations,
                                        const FaceElementOptions& options = {});

// The face element for Algorithm 1: two orientations when P is strongly guardable (the first
// two orthogonally guardable rotations), so that all three side facets are guardable.
std::optional<FaceElement> strong_face_element(const BezierTriangle& p,
                                               const FaceElementOptions& options = {});

// The strong face element of a sub-patch on one side, with its provenance (Algorithm 1, "for
// both sides construct a face element").
std::optional<FaceElement> patch_face_element(std::size_t patch, const ParamTriangle& domain,
                                              const BezierTriangle& net, Side side,
                                              const FaceElementOptions& options = {});

// The base edge of a face element on `side` that lies on local edge e of its patch.
int element_edge(Side side, int patch_edge);

// Side facet e of a tetrahedron (convention above), and all three indexed by base edge.
BezierTriangle side_facet(const BezierTet& h, int e);
std::array<BezierTriangle, 3> side_facets(const BezierTet& h);

}  // namespace bzg
