// SPDX-License-Identifier: AGPL-3.0-or-later
// The regularity filter of a Lagrange element, fast: the same floating-point computation as
//     classify_filtered(jacobian_scaled(convert_bounded_translated(nodes))) == Regular
// (lagrange.h, jacobian.h, regularity.h), operation for operation and in the same order, so
// that every value and every magnitude is the same double; without its bookkeeping. The
// running depth of each BoundedDouble is replaced by D_gamma, the depth the computation gives
// coefficient gamma when no term is skipped, computed once per element type by running the
// BoundedDouble version itself. Skipping a term (a node difference that is exactly 0) only
// lowers a depth, and the threshold 1.25 depth u magnitude grows with the depth, so a
// coefficient this filter calls positive the BoundedDouble filter calls positive too: the
// error bound of bounded_double.h (proofs_notes/appendix_a_regularity.md) covers it. Storage is
// on the stack, tables are built once per element type: no heap allocation per element.
// tests/certify/test_lagrange.cpp compares the two, value for value.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "certify/checks/lagrange.h"

namespace bzg::certify {

class LagrangeJacobianFilter {
 public:
  explicit LagrangeJacobianFilter(const LagrangeToBernstein& conversion);

  // det J's scaled Bernstein coefficients S (jacobian.h) as values and magnitudes, in storage
  // order, from the nodes nodes[k] moved by -nodes[0]; false (outputs unspecified) when an
  // input is above the filter's range, as convert_bounded_translated's nullopt.
  bool evaluate(const std::array<double, 3>* const* nodes, double* values, double* magnitudes) const;
  // True when every coefficient is certainly positive: det J > 0 on the whole element.
  bool proves_regular(const std::array<double, 3>* const* nodes) const;

  std::size_t coefficients() const { return thresholds_.size(); }
  // D_gamma: the depth bound used for coefficient gamma.
  int depth(std::size_t gamma) const { return depths_[gamma]; }

 private:
  struct NodeTerm {  // control point `row`, coordinate d, += entry * (node - node 0)[d]
    std::uint32_t node, row;
    double value, magnitude;
  };
  struct DerivativeTerm {  // derivative net entry = (p[hi] - p[lo]) * weight
    std::uint32_t hi, lo;
    double weight;
  };
  int order_;
  std::size_t points_;
  std::vector<NodeTerm> node_terms_;  // node-major, then rows in nonzero_rows order
  std::array<std::vector<DerivativeTerm>, 3> derivative_;
  std::vector<int> depths_;
  std::vector<double> thresholds_;  // 1.25 D_gamma u, exact
};

}  // namespace bzg::certify
