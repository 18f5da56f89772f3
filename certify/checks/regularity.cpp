// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/regularity.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "certify/bernstein/bounded_double.h"
#include "certify/bernstein/evaluate.h"
#include "certify/bernstein/integer.h"
#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/subdivision.h"

namespace bzg::certify {

namespace {

void check_element(const ElementNet& e) {
  if (e.degree < 1 || e.degree > kMaxCertifyDegree)
    throw std::invalid_argument("element degree " + std::to_string(e.degree) +
                                " is outside the supported range 1.." +
                                std::to_string(kMaxCertifyDegree));
  if (e.points.size() != simplex3_count(e.degree))
    throw std::invalid_argument("element of degree " + std::to_string(e.degree) + " needs " +
                                std::to_string(simplex3_count(e.degree)) + " control points, got " +
                                std::to_string(e.points.size()));
}

// Coordinates times the least common denominator: same det J up to the factor L^3 > 0.
Coords<Integer> integer_coords(const ElementNet& e) {
  mpz_class lcm = 1;
  for (const RawPoint& p : e.points)
    for (const mpq_class& x : p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  Coords<Integer> out;
  for (const RawPoint& p : e.points)
    for (std::size_t c = 0; c < 3; ++c) out[c].push_back(Integer(mpz_class(p[c] * lcm)));
  return out;
}

Witness witness_at(const ElementNet& e, const Barycentric& b) {
  return Witness{{b[0], b[1], b[2]}, jacobian_determinant_at(e.points, e.degree, b)};
}

// Exact: max det J <= max coefficient, and the corner coefficients are values of det J.
Irregularity classify_irregular(const ElementNet& e) {
  const TetPoly<Integer> d = jacobian_bernstein(integer_coords(e), e.degree);
  bool all_negative = true;
  for (const Integer& c : d.coeffs) all_negative = all_negative && c.sign() < 0;
  if (all_negative) return Irregularity::Inverted;
  for (int corner = 0; corner < 4; ++corner)
    if (d.corner(corner).sign() > 0) return Irregularity::Tangled;
  return Irregularity::Unclassified;
}

RegularityResult irregular(const ElementNet& e, const Barycentric& b, bool by_filter) {
  RegularityResult r;
  r.verdict = Verdict::Irregular;
  r.kind = classify_irregular(e);
  r.witness = witness_at(e, b);
  r.by_filter = by_filter;
  return r;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Regular:
      return "regular";
    case Verdict::Irregular:
      return "irregular";
    case Verdict::Inconclusive:
      return "inconclusive";
  }
  return "?";
}

const char* to_string(Irregularity k) {
  switch (k) {
    case Irregularity::None:
      return "none";
    case Irregularity::Inverted:
      return "inverted";
    case Irregularity::Tangled:
      return "tangled";
    case Irregularity::Unclassified:
      return "irregular";
  }
  return "?";
}

FilterOutcome classify_filtered(const TetPoly<BoundedDouble>& s) {
  for (int corner = 0; corner < 4; ++corner)
    if (s.corner(corner).sign_if_certain() == std::optional<int>(-1))
      return FilterOutcome::NegativeCorner;
  for (const BoundedDouble& c : s.coeffs)
    if (c.sign_if_certain() != std::optional<int>(1)) return FilterOutcome::Undecided;
  return FilterOutcome::Regular;
}

std::optional<RegularityResult> filter_regularity(const ElementNet& e) {
  check_element(e);
  Coords<BoundedDouble> p;
  for (const RawPoint& q : e.points) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double x = q[c].get_d();
      if (!in_filter_range(x)) return std::nullopt;
      p[c].push_back(BoundedDouble::rounded(x));
    }
  }
  const TetPoly<BoundedDouble> s = jacobian_scaled(p, e.degree);
  switch (classify_filtered(s)) {
    case FilterOutcome::Regular: {
      RegularityResult r;
      r.verdict = Verdict::Regular;
      r.by_filter = true;
      return r;
    }
    case FilterOutcome::NegativeCorner:
      for (int corner = 0; corner < 4; ++corner) {
        if (s.corner(corner).sign_if_certain() != std::optional<int>(-1)) continue;
        RegularityResult r =
            irregular(e, reference_domain()[static_cast<std::size_t>(corner)], true);
        if (r.witness->det_j < 0) return r;  // the exact value confirms the filter's sign
      }
      return std::nullopt;
    case FilterOutcome::Undecided:
      return std::nullopt;
  }
  return std::nullopt;
}

RegularityResult exact_regularity(const ElementNet& e, const RegularityOptions& options) {
  check_element(e);
  struct Node {
    TetPoly<Integer> coeffs;
    SubDomain domain;
    int depth;
  };
  std::vector<Node> stack;
  stack.push_back(Node{jacobian_bernstein(integer_coords(e), e.degree), reference_domain(), 0});
  RegularityResult result;
  result.verdict = Verdict::Regular;
  while (!stack.empty()) {
    Node node = std::move(stack.back());
    stack.pop_back();
    ++result.subdomains;
    result.depth = std::max(result.depth, node.depth);
    for (int corner = 0; corner < 4; ++corner) {
      if (node.coeffs.corner(corner).sign() <= 0) {
        RegularityResult r = irregular(e, node.domain[static_cast<std::size_t>(corner)], false);
        r.subdomains = result.subdomains;
        r.depth = result.depth;
        return r;
      }
    }
    bool all_positive = true;
    for (const Integer& c : node.coeffs.coeffs) all_positive = all_positive && c.sign() > 0;
    if (all_positive) continue;
    if (node.depth >= options.max_depth || result.subdomains >= options.max_subdomains) {
      result.verdict = Verdict::Inconclusive;
      result.reason =
          node.depth >= options.max_depth
              ? "depth limit " + std::to_string(options.max_depth) + " reached"
              : "subdomain budget " + std::to_string(options.max_subdomains) + " reached";
      continue;  // an Irregular witness elsewhere still outranks Inconclusive
    }
    const auto [p, q] = longest_edge(node.domain);
    auto [c1, c2] = bisect(node.coeffs, p, q);
    auto [d1, d2] = bisect(node.domain, p, q);
    stack.push_back(Node{std::move(c2), d2, node.depth + 1});
    stack.push_back(Node{std::move(c1), d1, node.depth + 1});
  }
  return result;
}

RegularityResult certify_regularity(const ElementNet& e, const RegularityOptions& options) {
  if (options.use_filter)
    if (auto r = filter_regularity(e)) return *r;
  return exact_regularity(e, options);
}

}  // namespace bzg::certify
