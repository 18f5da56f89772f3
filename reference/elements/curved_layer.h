// SPDX-License-Identifier: AGPL-3.0-or-later
// The curved layer of a patch mesh as it stands, without subdivision (Algorithm 1's element
// steps, Sec. 4.2-4.3, for inputs that need none; the loop that subdivides is separate):
// face elements on both sides of every strongly guardable patch, then for every edge whose
// incident patches all have them, the edge elements of every sector (Algorithm 3) or of the
// boundary edge (Algorithm 4), kept only if the linear versions of the whole fan R_e (the
// incident patches' face elements and the edge's elements) are pairwise interior-disjoint.
// What cannot be built is listed with the reason. Overlaps between the fans of different
// edges are not tested here (Algorithm 1's disjointness pass).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "reference/elements/boundary_edge.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

struct UncoveredEdge {
  std::size_t edge = 0;  // index into PatchMesh::edges
  std::string reason;
};

struct CurvedLayer {
  // Both sides of each strongly guardable patch, Positive first; patch order.
  std::vector<FaceElement> face_elements;
  std::vector<EdgeElement> edge_elements;
  std::vector<std::size_t> not_strongly_guardable;  // patches without face elements
  std::vector<UncoveredEdge> uncovered;
};

// The endpoint constraints of Algorithm 4's angles at vertex v for boundary edge `edge` of
// patch `patch`: the corner wedges (chords to the other two corners) of the other patches at
// v, and the chords from v of every patch edge at v except `edge` itself.
// With `parent` (the input patch of each triangle), cap wedges come only from other input
// patches' boundary edges, and with other_inputs_only so do all constraints.
EndpointConstraints endpoint_constraints(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                                         std::size_t patch, int edge, std::size_t v,
                                         const std::vector<std::size_t>* parent = nullptr,
                                         bool other_inputs_only = false);

// The L of FaceElementOptions for an input: the 1-norm of its bounding-box diagonal (1 if that
// is 0), so that the layer does not depend on the unit of length.
Scalar input_length_unit(const std::vector<BezierTriangle>& patches);

// Algorithm 1's "for both sides construct a face element" for one triangle (input patch
// `patch`, parameter triangle `domain`, exact net): both strong face elements, or nothing when
// the triangle is not strongly guardable.
struct FacePair {
  FaceElement positive, negative;
  const FaceElement& on(Side s) const { return s == Side::Positive ? positive : negative; }
};
std::optional<FacePair> face_pair(std::size_t patch, const ParamTriangle& domain, const BezierTriangle& net,
                                  const FaceElementOptions& options);

// The face element on side s of triangle t (an index into the nets of the patch mesh).
using FaceLookup = std::function<const FaceElement&(std::size_t, Side)>;

// On a refined mesh (Algorithm 1 subdivides), where the input edge of a boundary edge ends:
// the boundary edges at its two input vertices, each with that vertex (one edge twice when it
// is still the whole input edge).
struct EdgeEnd {
  std::size_t edge = 0, vertex = 0;  // indices into PatchMesh::edges and ::vertices
};

// What Algorithm 4 needs to know of a refined mesh: the input patch of every triangle and, per
// edge, where its input edge ends (input_edge_ends; empty for inner edges). S's angles along an
// input edge are bounded by those at its ends that other input patches decide
// (EndpointConstraints::max_tan2), and only other input patches' boundary edges contribute cap
// wedges: sub-triangles of one input patch meet its neighbours along the paper's rule already.
struct Refinement {
  std::vector<std::size_t> parent;
  std::vector<std::vector<EdgeEnd>> input_ends;
};

// Algorithm 1's "if e is not coverable ... construct edge elements for e" for edge `edge` of
// mesh = build_patch_mesh(nets, ...): Algorithm 3 on every sector of an inner edge, Algorithm 4
// on a boundary edge, kept only if the linear versions of the whole fan R_e (the incident
// triangles' face elements on both sides and the new elements) are pairwise interior-disjoint.
// Precondition: faces(t, s) exists for every triangle t incident to the edge.
// With a refinement, a boundary edge's S keeps the angles of its input edge's ends.
SectorCover cover_edge(const std::vector<BezierTriangle>& nets, const PatchMesh& mesh, std::size_t edge,
                       const FaceLookup& faces, const FaceElementOptions& options,
                       const Refinement* refinement = nullptr);

// Precondition: mesh = build_patch_mesh(patches, ...). Edge elements for the edges listed in
// `edges` only, or for all edges when it is empty.
CurvedLayer build_curved_layer(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                               const FaceElementOptions& options = {},
                               const std::vector<std::size_t>& edges = {});

}  // namespace bzg
