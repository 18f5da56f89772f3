// SPDX-License-Identifier: AGPL-3.0-or-later
// Overlaps (Sec. 4.6) and the global injectivity certificate of a mesh.
//
// (a) Exact pairwise test of straight tetrahedra (and of the linear versions of face and edge
//     elements, whose union equals the union of the elements, Sec. 4.6): interiors disjoint iff
//     a plane weakly separates them; by the separating axis theorem for convex polyhedra it can
//     be taken normal to a facet of either or to the cross product of an edge of each.
//     Candidate pairs come from an AABB tree of boxes that contain the exact corners
//     (aabb_tree.h, proofs_notes/overlap_filter.md).
// (b) Injectivity (proofs_notes/injectivity_certificate.md): all elements regular, facets
//     conforming with opposite orientations, and a boundary that is a closed embedded surface.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "certify/bernstein/bounded_double.h"
#include "certify/checks/boundary_check.h"
#include "certify/checks/element.h"
#include "certify/checks/facets.h"

namespace bzg::certify {

using Tet = std::array<RawPoint, 4>;
using Tri = std::array<RawPoint, 3>;

// The exact test, kept for comparison tests: axes in the order of separating_axis below.
bool interiors_disjoint(const Tet& a, const Tet& b);

// The separating-axis candidates of a pair, k = 0..kAxes-1: k < 4 the normal of a's facet
// opposite corner k, 4 <= k < 8 the same for b, then cross(edge ea of a, edge eb of b) with
// k = 8 + 6 ea + eb, edges (0,1) (0,2) (0,3) (1,2) (1,3) (2,3).
inline constexpr int kAxes = 44;
inline constexpr std::array<std::array<std::size_t, 2>, 6> kTetEdges{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
bool separated_on_axis(const Tet& a, const Tet& b, int k);  // exact

// A linear version for the floating-point filter: its corners rounded (bounded_double.h) and
// an id per corner (equal ids <=> equal exact points, mesh_view.h). usable is false when a
// coordinate is above the filter's range (bounded_input); then only the exact test runs.
struct FilterTet {
  std::array<std::array<BoundedDouble, 3>, 4> corners;
  std::array<std::uint32_t, 4> ids{};
  bool usable = false;
};
// Ids from exact equality among the eight corners (for tests and callers without a view).
std::pair<FilterTet, FilterTet> filter_tets(const Tet& a, const Tet& b);

enum class AxisVerdict { separates, does_not_separate, undecided };
// The filter on axis k (proofs_notes/disjointness_test.md, "The floating-point filter"):
// separates / does_not_separate only when separated_on_axis(a, b, k) says so exactly.
AxisVerdict filter_axis(const FilterTet& a, const FilterTet& b, int k);

struct OverlapStats {
  std::size_t pairs = 0;           // candidate pairs tested
  std::size_t filter_decided = 0;  // pairs decided without exact arithmetic
  std::size_t exact_axes = 0;      // axes the filter left to the exact test
  bool stopped = false;            // the witness limit was reached: no pair after it tested
};
// interiors_disjoint(a, b), decided by the filter where it can, exactly on the axes it leaves:
// disjoint_by_filter, then separated_on_axes when it says nothing.
bool interiors_disjoint(const Tet& a, const Tet& b, const FilterTet& fa, const FilterTet& fb,
                        OverlapStats* stats = nullptr);
// The filter's half: true or false when it decides the pair alone (some axis separates; every
// axis certainly does not); nothing when the axes it marks in `left` need the exact test.
std::optional<bool> disjoint_by_filter(const FilterTet& fa, const FilterTet& fb,
                                       std::array<bool, kAxes>& left, OverlapStats* stats);
// The exact half: some axis marked in `left` separates a and b (separated_on_axis).
bool separated_on_axes(const Tet& a, const Tet& b, const std::array<bool, kAxes>& left,
                       OverlapStats* stats);

// The corners of an element: p_000, p_N00, p_0N0, p_00N.
Tet linear_version(const ElementNet& e);
// The control points are exactly the affine lattice of the corners.
bool is_straight(const ElementNet& e);

struct OverlapPair {
  std::size_t first = 0, second = 0;  // tags
};

class MeshView;
class Workers;
// Element e's linear version for the filter: corners from mesh.bounded, ids from mesh.ids.
FilterTet filter_tet(const MeshView& mesh, std::size_t e);
// Pairs among the mesh's pairwise elements whose linear versions' interiors intersect, in the
// AABB tree's pair order (the same list on any number of threads), the first `limit` of them:
// one overlapping pair already makes the mesh NOT CERTIFIED, and N copies of one element have
// N (N - 1) / 2 (2,000 copies took 8.4 s and 20,000 copies 571 s and 7.4 GB before the
// limit). At the limit, stats->stopped is set and the testing stops. Candidates come from an
// AABB tree of the filter's boxes; exact corners are made only for the pairs the filter leaves.
inline constexpr std::size_t kOverlapWitnessLimit = 1000;
std::vector<OverlapPair> overlapping_pairs(const MeshView& mesh, Workers& workers,
                                           OverlapStats* stats = nullptr,
                                           std::size_t limit = kOverlapWitnessLimit);

// The set of points two triangles have in common lies within the simplex they share (their
// common corners: nothing, a vertex, or an edge). Exact, by clipping.
bool meet_only_in_shared_corners(const Tri& a, const Tri& b);

}  // namespace bzg::certify
