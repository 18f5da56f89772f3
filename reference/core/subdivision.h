// SPDX-License-Identifier: AGPL-3.0-or-later
// Sub-patches with provenance, and the splits of red-green refinement (Sec. 4.5, Fig. 11):
// the regular 1:4 split (red) and the 1:2 split at an edge midpoint (green). Every sub-patch
// remembers the input patch it came from and its parameter triangle in that patch's domain,
// so later stages (conformance, the exact mesh format) can name it exactly.
#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>

#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"

namespace bzg {

struct SubPatch {
  std::size_t parent = 0;  // index of the input patch
  ParamTriangle domain;    // corners in the parent's parameter triangle, counter-clockwise
  BezierTriangle net;      // equals the parent restricted to `domain`, exactly
};

// The whole input patch `parent` as a sub-patch of itself.
SubPatch whole_patch(std::size_t parent, BezierTriangle net);

// The part of s over `local`, a triangle in s's own unit parameter triangle. The net is
// computed by blossoming s.net (de_casteljau.h); the domain is composed into the parent's.
SubPatch restrict_to(const SubPatch& s, const ParamTriangle& local);

// The four sub-triangles of the regular split at the edge midpoints m01, m12, m20:
// (c0, m01, m20), (m01, c1, m12), (m20, m12, c2), and the middle (m12, m20, m01), all with
// the orientation of s.
std::array<SubPatch, 4> split_1to4(const SubPatch& s);

// The two halves of the split at the midpoint m of local edge e (corner e to corner e + 1):
// (c_e, m, c_(e+2)) and (m, c_(e+1), c_(e+2)). Precondition: e in {0, 1, 2}.
std::array<SubPatch, 2> split_1to2(const SubPatch& s, int e);

std::ostream& operator<<(std::ostream& os, const SubPatch& s);

}  // namespace bzg
