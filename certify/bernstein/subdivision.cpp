// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/bernstein/subdivision.h"

#include <vector>

namespace bzg::certify {

namespace {

std::vector<std::vector<Integer>> binomials(int n) {
  std::vector<std::vector<Integer>> c(static_cast<std::size_t>(n + 1));
  for (int i = 0; i <= n; ++i) {
    c[static_cast<std::size_t>(i)].resize(static_cast<std::size_t>(i + 1), Integer(1));
    for (int k = 1; k < i; ++k)
      c[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
          c[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(k - 1)] +
          c[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(k)];
  }
  return c;
}

Integer power_of_two(int e) {
  Integer out(1);
  for (int i = 0; i < e; ++i) out *= Integer(2);
  return out;
}

// The half that keeps corner `keep` and moves corner `moved` to the edge midpoint.
TetPoly<Integer> half(const TetPoly<Integer>& c, int keep, int moved,
                      const std::vector<std::vector<Integer>>& binom, const std::vector<Integer>& pow2) {
  const int n = c.degree;
  TetPoly<Integer> out = TetPoly<Integer>::zeros(n);
  const auto kp = static_cast<std::size_t>(keep), mv = static_cast<std::size_t>(moved);
  for_each_index4(n, [&](const Index4& g) {
    Integer sum;
    for (int s = 0; s <= g[mv]; ++s) {
      Index4 src = g;
      src[kp] = g[kp] + g[mv] - s;
      src[mv] = s;
      sum.add_product(binom[static_cast<std::size_t>(g[mv])][static_cast<std::size_t>(s)], c.at(src));
    }
    sum *= pow2[static_cast<std::size_t>(n - g[mv])];
    out.at(g) = std::move(sum);
  });
  return out;
}

}  // namespace

SubDomain reference_domain() {
  SubDomain d;
  for (std::size_t p = 0; p < 4; ++p)
    for (std::size_t c = 0; c < 4; ++c) d[p][c] = (p == c) ? 1 : 0;
  return d;
}

std::pair<TetPoly<Integer>, TetPoly<Integer>> bisect(const TetPoly<Integer>& c, int p, int q) {
  const auto binom = binomials(c.degree);
  std::vector<Integer> pow2;
  for (int e = 0; e <= c.degree; ++e) pow2.push_back(power_of_two(e));
  return {half(c, p, q, binom, pow2), half(c, q, p, binom, pow2)};
}

std::pair<SubDomain, SubDomain> bisect(const SubDomain& domain, int p, int q) {
  Barycentric m;
  for (std::size_t c = 0; c < 4; ++c)
    m[c] = (domain[static_cast<std::size_t>(p)][c] + domain[static_cast<std::size_t>(q)][c]) / 2;
  SubDomain first = domain, second = domain;
  first[static_cast<std::size_t>(q)] = m;
  second[static_cast<std::size_t>(p)] = m;
  return {first, second};
}

std::pair<int, int> longest_edge(const SubDomain& domain) {
  std::pair<int, int> best{0, 1};
  mpq_class best_length = -1;
  for (int p = 0; p < 4; ++p) {
    for (int q = p + 1; q < 4; ++q) {
      mpq_class length = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const mpq_class d = domain[static_cast<std::size_t>(p)][c] - domain[static_cast<std::size_t>(q)][c];
        length += d * d;
      }
      if (length > best_length) {
        best_length = length;
        best = {p, q};
      }
    }
  }
  return best;
}

}  // namespace bzg::certify
