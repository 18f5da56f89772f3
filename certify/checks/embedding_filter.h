// SPDX-License-Identifier: AGPL-3.0-or-later
// The floating-point filter in front of boundary_embedding.h (issue 14, speed): the same three
// tests on the facets' control points as check_facet_pair applies to a whole pair of facets
// before it subdivides, computed in bounded doubles (bounded_double.h) instead of mpq. A test
// passes only when every sign it needs is certain under the written-down error bound, so a
// pass proves what the exact test proves; anything else goes to the exact check_facet_pair.
// Proof and tests: proofs_notes/boundary_embedding.md (the filter).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "certify/bernstein/bounded_double.h"
#include "certify/checks/boundary_embedding.h"

namespace bzg::certify {

using BoundedPoint = std::array<BoundedDouble, 3>;

// Proven by the filter: the facets (nets of degree n, simplex2_index order, in filter range)
// meet only in what `contact` says they share, as EmbeddingVerdict::Separate. False: the
// filter cannot tell (no claim either way). `contact` must be the pair's exact contact
// (equal corners, an equal edge net), as check_facet_pair computes it.
bool separate_by_filter(const std::vector<BoundedPoint>& a, const std::vector<BoundedPoint>& b,
                        int n, const FacetContact& contact);

// False when the net is certainly not the affine lattice of its corners (a curved facet);
// nothing when the filter cannot tell (the exact is_flat decides).
std::optional<bool> flat_by_filter(const std::vector<BoundedPoint>& net, int n);

// A box that contains every exact point: each bounded coordinate's enclosure.
std::array<std::array<double, 3>, 2> enclosing_box(std::span<const BoundedPoint> net);

}  // namespace bzg::certify
