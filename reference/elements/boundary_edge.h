// SPDX-License-Identifier: AGPL-3.0-or-later
// Boundary edge elements (Sec. 4.3.2, Algorithm 4, Fig. 9): at a boundary edge e of a patch T
// an auxiliary triangle S is built on T's base plane across e, face elements K, K' are built
// on both sides of S (purple), and Algorithm 3 fills the two gaps between T's face elements
// and K, K' (red). Exact rationals; the angles are chosen without trigonometry (Sec. 4.7).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reference/elements/edge_element.h"

namespace bzg {

// What limits the angle of S at one endpoint p of e (Sec. 4.3.2: "the closest intersection
// line of the base plane with the supporting plane of a triangle incident at p_i, or the
// closest edge incident at p_i contained in the base plane"): the corner wedges at p of the
// other triangles incident at p (their two chords from p), and the chords from p of the edges
// incident at p. Of an intersection line only the half-line inside the triangle's corner wedge
// constrains: the triangle's trace on the base plane near p. (The whole line would also forbid
// the half pointing away from the triangle, and a neighbour touching e's end from a plane
// through e's chord would then block S at every level of subdivision.)
// The widest direction S may take at an endpoint of boundary edge `edge` of `patch`: the
// pi / 3 cap d1 + w / (2 |w|_1) of auxiliary_direction, from the edge's first corner
// (at_first) or from its second. Other boundary edges at a vertex are kept off this wedge.
Vec3 auxiliary_cap(const BezierTriangle& patch, int edge, bool at_first);

struct EndpointConstraints {
  std::vector<std::array<Vec3, 2>> wedges;
  std::vector<Vec3> chords;
  // The pi / 3 cap wedges (chord, auxiliary_cap) of other boundary edges at p, in their
  // patches' base planes. S keeps off them as off a triangle's wedge, except where such a wedge
  // meets S's plane along e's own chord: that half-line lies in T, so the other edge's auxiliary
  // triangle keeps off it by T's wedge in its own constraints, and S may keep e.
  std::vector<std::array<Vec3, 2>> caps;
  // tan^2 of the widest angle S may take at p, if bounded: on a refined mesh, the angles S
  // takes at the two input vertices of the input boundary edge that e lies on. Near an input
  // vertex v that another patch touches, the gap between e and that patch shrinks in proportion
  // to the distance from v, so an S of fixed angle pi / 3 at a point of the input edge near v
  // would reach it at every level of subdivision (found by testing; Lemma 12's "S converges to
  // its defining edge" needs S's angle to be that at v). Carrying v's angle along the edge keeps
  // every S inside v's half-wedge of Fig. 9, and the angle stays bounded below (Lemma 10).
  std::optional<Scalar> max_tan2;
};

// tan^2 of the angle between d and v, for v in the plane spanned by d and w (w perpendicular
// to d, v . d > 0): ((v.w)^2 |d|^2) / ((v.d)^2 |w|^2), exact.
Scalar tan_squared(const Vec3& v, const Vec3& d, const Vec3& w);

// The direction from p1 of S's straight edge at p1, in the base plane (normal n) on the side
// w (in the plane, perpendicular to the chord, pointing away from T): an angle theta from the
// chord d = p2 - p1 with theta < phi / 2 for the smallest angle phi (measured from d towards
// w) to a constraint, via 2 d1 + d2 with d1, d2 normalised in the 1-norm (Sec. 4.7), and
// theta <= pi / 3 via the cap direction d1 + w / (2 |w|_1) (angle at most atan(sqrt(3) / 2)
// < pi / 3 whatever the 1-norm does to lengths), and tan^2 theta <= max_tan2 when that is set
// (d + s w with s a lower bound of the exact root, sqrt_lower). Nothing if a constraint lies
// along d (phi = 0).
std::optional<Vec3> auxiliary_direction(const Vec3& p1, const Vec3& p2, const Vec3& n, const Vec3& w,
                                        const EndpointConstraints& constraints);

// tan^2 of the angle S takes at the first (at_first) or second endpoint of boundary edge
// `edge` of `patch` under `constraints`, as auxiliary_triangle would choose it; nothing when
// the pi / 3 cap alone decides there (nothing to carry along the edge) or no angle can be
// chosen.
std::optional<Scalar> auxiliary_tan2(const BezierTriangle& patch, int edge, bool at_first,
                                     const EndpointConstraints& constraints);

// S for local edge `edge` of `patch`, which runs e from a to b: corners (b, a, apex), so S's
// edge 0 runs e backwards as a consistently oriented neighbour across e would, and S's base
// normal points the way the patch's does. The apex lies in the patch's base plane on the far
// side of e's chord. S is the degree-n lattice of the flat triangle with e's control points
// adopted on edge 0 (Fig. 9 bottom). Nothing (with `why`) if an angle cannot be chosen.
std::optional<BezierTriangle> auxiliary_triangle(const BezierTriangle& patch, int edge,
                                                 const std::array<EndpointConstraints, 2>& at_ends,
                                                 std::string* why = nullptr);

// A face element of S (or of S' = S seen from its other side, indexed so that e is again edge
// 0) whose side facet 0, over e, is guardable: the two-orientation element if S is strongly
// guardable, else one orthogonally guardable rotation whose origin corner is on e (Lemma 3).
std::optional<FaceElement> auxiliary_face_element(const BezierTriangle& s, const FaceElementOptions& options);

// S seen from its other side with e as edge 0, in the patch's direction: corners (a, b, apex).
BezierTriangle other_side(const BezierTriangle& s);

// Algorithm 4 for boundary edge `edge` of `patch`, given the patch's face elements on both
// sides: K, K' and the elements of both sectors, all of kind BoundaryEdge; or 'uncoverable'
// with the reason.
SectorCover boundary_edge_elements(const BezierTriangle& patch, int edge, const FaceElement& positive,
                                   const FaceElement& negative,
                                   const std::array<EndpointConstraints, 2>& at_ends,
                                   const FaceElementOptions& options);

}  // namespace bzg
