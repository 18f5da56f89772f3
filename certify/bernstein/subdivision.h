// SPDX-License-Identifier: AGPL-3.0-or-later
// Bisection of a Bernstein polynomial on a tetrahedron at the midpoint of one edge (de
// Casteljau subdivision, paper Appendix A; Prautzsch et al. 2013, 10.4), in exact integers.
#pragma once

#include <array>
#include <utility>

#include <gmpxx.h>

#include "certify/bernstein/integer.h"
#include "certify/bernstein/tet_poly.h"

namespace bzg::certify {

// The corners of a sub-tetrahedron of the reference tetrahedron, each as barycentric
// coordinates (u, v, w, 1 - u - v - w) (simplex.h ordering). Corner p of the sub-domain is
// where the sub-polynomial's barycentric coordinate p is 1.
using Barycentric = std::array<mpq_class, 4>;
using SubDomain = std::array<Barycentric, 4>;

SubDomain reference_domain();

// The two halves of `c` (coefficients over `domain`) at the midpoint m of the edge between
// corners p and q: first keeps corner p (corner q becomes m), second keeps q. Coefficients
// come back multiplied by 2^N, a positive factor, so they stay integers with the same signs:
//   c'_gamma = 2^(N - gamma_q) sum_{s=0}^{gamma_q} C(gamma_q, s) c_{gamma with (p, q) ->
//              (gamma_p + gamma_q - s, s)}.
std::pair<TetPoly<Integer>, TetPoly<Integer>> bisect(const TetPoly<Integer>& c, int p, int q);
std::pair<SubDomain, SubDomain> bisect(const SubDomain& domain, int p, int q);

// The edge (p, q), p < q, of greatest Euclidean length in (u, v, w); ties go to the first
// in the order (0,1), (0,2), (0,3), (1,2), (1,3), (2,3). Longest-edge bisection keeps the
// sub-tetrahedra's shapes bounded (Rivara), so their size goes to zero.
std::pair<int, int> longest_edge(const SubDomain& domain);

}  // namespace bzg::certify
