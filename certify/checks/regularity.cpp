// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/regularity.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>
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

// Exact: max det J <= max coefficient, and the corner coefficients are values of det J, as is
// the witness's (det J <= 0 there). Tangled only with a value < 0 and one > 0 (from review: a
// quadratic element with det J >= 0, zero at a vertex, was called "of both signs").
Irregularity classify_irregular(const ElementNet& e, const Witness& w) {
  const TetPoly<Integer> d = jacobian_bernstein(integer_coords(e), e.degree);
  bool all_negative = true;
  for (const Integer& c : d.coeffs) all_negative = all_negative && c.sign() < 0;
  if (all_negative) return Irregularity::Inverted;
  bool negative = w.det_j < 0, positive = false;
  for (int corner = 0; corner < 4; ++corner) {
    negative = negative || d.corner(corner).sign() < 0;
    positive = positive || d.corner(corner).sign() > 0;
  }
  if (negative && positive) return Irregularity::Tangled;
  return negative ? Irregularity::Negative : Irregularity::Degenerate;
}

// A point of the lattice (a, b, c, d) / kSampleLevel where det J < 0, if one is. For a witness
// with det J = 0: a negative value elsewhere makes a better witness and tells the kind (from
// review: det J = 0 at a piece corner, negative inside, was called degenerate).
constexpr int kSampleLevel = 8;  // 165 points
std::optional<Witness> negative_sample(const ElementNet& e) {
  std::optional<Witness> out;
  for_each_index4(kSampleLevel, [&](const Index4& a) {
    if (out) return;
    Barycentric x;
    for (std::size_t k = 0; k < x.size(); ++k) {
      x[k] = mpq_class(a[k], kSampleLevel);
      x[k].canonicalize();  // GMP's (num, den) constructor leaves 2/8 unreduced
    }
    Witness w = witness_at(e, x);
    if (w.det_j < 0) out = std::move(w);
  });
  return out;
}

RegularityResult irregular(const ElementNet& e, const Barycentric& b, bool by_filter) {
  RegularityResult r;
  r.verdict = Verdict::Irregular;
  r.witness = witness_at(e, b);
  if (r.witness->det_j == 0)
    if (auto below = negative_sample(e)) r.witness = std::move(below);
  r.kind = classify_irregular(e, *r.witness);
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
    case Irregularity::Degenerate:
      return "degenerate";
    case Irregularity::Negative:
      return "negative";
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
      const auto x = bounded_input(q[c]);
      if (!x) return std::nullopt;
      p[c].push_back(*x);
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

namespace {

// log2 of a nonzero integer's magnitude and its sign, as a double: Integer::mantissa does not
// overflow however many bits bisection adds.
double scaled_value(const Integer& c, long shift) {
  long exp = 0;
  const double m = c.mantissa(exp);
  return std::ldexp(m,
                    static_cast<int>(std::max<long>(-100000, std::min<long>(100000, exp - shift))));
}

struct Piece {
  TetPoly<Integer> coeffs;
  SubDomain domain;
  int depth;
  double lower;  // min coefficient / 2^(N depth): det J's lower bound up to the element's scale
};

struct WorstFirst {  // the piece with the smallest lower bound on top
  bool operator()(const Piece& a, const Piece& b) const { return a.lower > b.lower; }
};

Piece make_piece(TetPoly<Integer> c, SubDomain d, int depth) {
  const long shift = static_cast<long>(c.degree) * depth;  // bisect multiplies by 2^N
  double lower = INFINITY;
  for (const Integer& x : c.coeffs) lower = std::min(lower, scaled_value(x, shift));
  return Piece{std::move(c), d, depth, lower};
}

}  // namespace

// Best-first (issue 14): always refine the piece whose lower bound is smallest, so the budget
// goes where the minimum of det J is, not everywhere; corners are exact values of det J, so a
// corner <= 0 is a witness found as early as the bounds point to it.
RegularityResult exact_regularity(const ElementNet& e, const RegularityOptions& options) {
  check_element(e);
  mpz_class lcm = 1;
  for (const RawPoint& p : e.points)
    for (const mpq_class& x : p) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  // The true Bernstein coefficients of det J are the integers times n^3 / (N! L^3 2^(N depth)).
  const TetPoly<Integer> root = jacobian_bernstein(integer_coords(e), e.degree);
  const double scale = std::pow(static_cast<double>(e.degree), 3) /
                       (static_cast<double>(factorial(root.degree)) * std::pow(lcm.get_d(), 3));
  std::priority_queue<Piece, std::vector<Piece>, WorstFirst> queue;
  queue.push(make_piece(root, reference_domain(), 0));
  RegularityResult result;
  result.verdict = Verdict::Regular;
  double smallest_corner = INFINITY;
  while (!queue.empty()) {
    Piece piece = queue.top();
    queue.pop();
    ++result.subdomains;
    result.depth = std::max(result.depth, piece.depth);
    const long shift = static_cast<long>(piece.coeffs.degree) * piece.depth;
    for (int corner = 0; corner < 4; ++corner) {
      const Integer& c = piece.coeffs.corner(corner);
      if (c.sign() <= 0) {
        RegularityResult r = irregular(e, piece.domain[static_cast<std::size_t>(corner)], false);
        r.subdomains = result.subdomains;
        r.depth = result.depth;
        return r;
      }
      smallest_corner = std::min(smallest_corner, scaled_value(c, shift));
    }
    bool all_positive = true;  // exact signs decide; the doubles only order the queue
    for (const Integer& c : piece.coeffs.coeffs) all_positive = all_positive && c.sign() > 0;
    if (all_positive) continue;
    if (piece.depth >= options.max_depth || result.subdomains >= options.max_subdomains) {
      // The queue is worst-first: this piece has the smallest lower bound left.
      result.verdict = Verdict::Inconclusive;
      result.min_lower_bound = piece.lower * scale;
      result.min_upper_bound = smallest_corner * scale;
      result.reason =
          (piece.depth >= options.max_depth
               ? "depth limit " + std::to_string(options.max_depth) + " reached"
               : "subdomain budget " + std::to_string(options.max_subdomains) + " reached") +
          "; min det J is between " + std::to_string(result.min_lower_bound) + " and " +
          std::to_string(result.min_upper_bound);
      return result;
    }
    const auto [p, q] = longest_edge(piece.domain);
    auto [c1, c2] = bisect(piece.coeffs, p, q);
    auto [d1, d2] = bisect(piece.domain, p, q);
    queue.push(make_piece(std::move(c1), d1, piece.depth + 1));
    queue.push(make_piece(std::move(c2), d2, piece.depth + 1));
  }
  return result;
}

RegularityResult certify_regularity(const ElementNet& e, const RegularityOptions& options) {
  if (options.use_filter)
    if (auto r = filter_regularity(e)) return *r;
  return exact_regularity(e, options);
}

}  // namespace bzg::certify
