// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/normal_net.h"

#include <vector>

#include "reference/core/subdivision.h"
#include "reference/guard/half_space.h"

namespace bzg {

namespace {

Scalar factorial(int n) {
  mpz_class f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return Scalar(f);
}

Scalar trinomial(int m, int i, int j) {
  return factorial(m) / (factorial(i) * factorial(j) * factorial(m - i - j));
}

// All coefficient vectors parallel to one w (N = f w): returns w, else nothing.
std::optional<Vec3> common_line(const std::vector<Vec3>& vs) {
  std::optional<Vec3> w;
  for (const Vec3& v : vs) {
    if (v == Vec3{}) continue;
    if (!w)
      w = v;
    else if (!(cross(*w, v) == Vec3{}))
      return std::nullopt;
  }
  return w;
}

}  // namespace

const char* to_string(Validity v) {
  switch (v) {
    case Validity::Valid:
      return "valid";
    case Validity::Invalid:
      return "invalid";
    case Validity::Inconclusive:
      return "inconclusive";
  }
  return "?";
}

TriangleNet<Vec3> normal_net(const BezierTriangle& p) {
  const int n = p.degree(), m = n - 1;
  const auto blue = blue_vectors(p), red = red_vectors(p);
  auto out = TriangleNet<Vec3>::filled(2 * m, Vec3{});
  for_each_triangle_index(m, [&](int ai, int aj) {
    for_each_triangle_index(m, [&](int bi, int bj) {
      const int gi = ai + bi, gj = aj + bj;
      const Scalar w = trinomial(m, ai, aj) * trinomial(m, bi, bj) / trinomial(2 * m, gi, gj);
      out.at(gi, gj) += w * cross(blue.at(ai, aj), red.at(bi, bj));
    });
  });
  const Scalar n2(n * n);
  for_each_triangle_index(2 * m, [&](int i, int j) { out.at(i, j) *= n2; });
  return out;
}

PatchRegularity check_patch_regularity(const BezierTriangle& p, int max_depth) {
  struct Piece {
    TriangleNet<Vec3> normals;
    ParamTriangle domain;
    int depth;
  };
  std::vector<Piece> stack{Piece{normal_net(p), unit_param_triangle(), 0}};
  PatchRegularity result;
  result.verdict = Validity::Valid;
  while (!stack.empty()) {
    Piece piece = std::move(stack.back());
    stack.pop_back();
    result.depth = std::max(result.depth, piece.depth);
    const auto corners = piece.normals.corners();
    for (std::size_t c = 0; c < 3; ++c) {
      if (corners[c] == Vec3{}) {
        result.verdict = Validity::Invalid;
        result.zero_at = piece.domain[c];
        return result;
      }
    }
    if (find_half_space_normal(piece.normals.points())) continue;  // N != 0 on this piece
    if (const auto w = common_line(piece.normals.points())) {
      // N = f w on this piece; f takes both signs at two corners: N vanishes between them.
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b)
          if (dot(corners[a], *w) * dot(corners[b], *w) < 0) {
            result.verdict = Validity::Invalid;
            result.sign_change = std::array<ParamPoint, 2>{piece.domain[a], piece.domain[b]};
            return result;
          }
    }
    if (piece.depth >= max_depth) {
      result.verdict = Validity::Inconclusive;
      continue;
    }
    // The normal net is a net of vectors like a Bezier triangle, so the 1:4 split of
    // sub-patches (with its parameter triangles) applies as it is.
    for (const SubPatch& s : split_1to4(SubPatch{0, piece.domain, piece.normals}))
      stack.push_back(Piece{s.net, s.domain, piece.depth + 1});
  }
  return result;
}

}  // namespace bzg
