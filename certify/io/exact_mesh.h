// SPDX-License-Identifier: AGPL-3.0-or-later
// The exact mesh format (.bzg): rational control points, each element's kind, and the facets
// that conform to input patches with their exact parameter triangles. Text, one item per line:
//
//   bzg-exact-mesh 1
//   degree N
//   elements E
//   element TAG KIND            KIND: face | inner-edge | boundary-edge | straight
//   x y z                       simplex3_count(N) control points p_ijk, layer by layer (k = 0
//   ...                         first), each layer row-ascending as in .bv (j outer, i inner)
//   facets F
//   facet TAG FACET PATCH u0 v0 u1 v1 u2 v2
//
// Numbers are exact (p/q, or decimals read exactly). FACET f in 0..3 is the facet where the
// element's barycentric coordinate f is zero, with (u, v, w, 1-u-v-w) the coordinates of
// p_N00, p_0N0, p_00N and p_000; as a Bezier triangle it is indexed by its corners in this
// order: f = 0 {p_0jk}: (p_000, p_0N0, p_00N); f = 1 {p_i0k}: (p_000, p_N00, p_00N);
// f = 2 {p_ij0} (the base): (p_000, p_N00, p_0N0); f = 3 {p_(N-j-k)jk}: (p_N00, p_0N0, p_00N).
// (u_c, v_c) is the parameter point of input patch PATCH (0-based triangle index, as bzg
// counts them) at facet corner c: the facet equals the patch restricted to that triangle.
// Lines starting with '#' are comments.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "certify/io/patch_file.h"

namespace bzg {

struct ExactElement {
  std::size_t tag = 0;
  std::string kind;  // face, inner-edge, boundary-edge, straight
  std::vector<RawPoint> points;
};

struct PatchFacet {
  std::size_t element = 0;  // element tag
  int facet = 0;            // 0..3
  std::size_t patch = 0;
  std::array<std::array<mpq_class, 2>, 3> corners;  // (u, v) at the facet's corners
};

struct ExactMesh {
  std::string path;
  int degree = 1;
  std::vector<ExactElement> elements;
  std::vector<PatchFacet> facets;
};

ExactMesh read_exact_mesh(const std::string& path);  // throws InputError
ExactMesh parse_exact_mesh(std::string_view text, const std::string& path);
void write_exact_mesh(const std::string& path, const ExactMesh& mesh);  // throws std::runtime_error

}  // namespace bzg
