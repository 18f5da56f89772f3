// SPDX-License-Identifier: AGPL-3.0-or-later
// Lagrange nodes -> Bezier control points, exactly. A complete Lagrange tetrahedron of order n
// interpolates its nodes at the lattice points (i, j, k)/n of the reference element; its
// Bezier control points c solve M c = X with M[node][alpha] = B_alpha(node position), an exact
// rational matrix. We invert M once per element type, from the reference node coordinates the
// mesh generator reports (for Gmsh, getElementProperties), not from a manual's node order.
#pragma once

#include <gmpxx.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "certify/bernstein/bounded_double.h"
#include "certify/bernstein/jacobian.h"
#include "certify/bernstein/simplex.h"
#include "certify/checks/element.h"

namespace bzg::certify {

// The translated conversion uses only the differences of the nodes, each checked against the
// filter's range; a node itself need only be finite and at most this, so that no difference
// overflows (a node at 1e-32 beside one at 0.5 is fine).
constexpr double kMaxTranslatedInput = 0x1p60;

class LagrangeToBernstein {
 public:
  // local_coords: num_nodes by 3 reference coordinates (u, v, w) of the nodes, in the element's
  // node order. Each must be a lattice point (i, j, k)/order up to the rounding of its
  // computation (2^-50, lagrange.cpp), and every lattice point must occur exactly once, else
  // std::invalid_argument (an incomplete or unknown element type). The doubles are only used
  // to identify lattice points; the matrix is built from the exact lattice.
  LagrangeToBernstein(int order, const std::vector<double>& local_coords);
  LagrangeToBernstein(const LagrangeToBernstein&) = delete;
  LagrangeToBernstein& operator=(const LagrangeToBernstein&) = delete;

  int order() const { return order_; }
  std::size_t num_nodes() const { return lattice_.size(); }
  // The Bezier net of the element whose node k is at nodes[k] (exact).
  ElementNet convert(const std::vector<RawPoint>& nodes) const;
  // The filter's version: control points from the nodes' doubles (exact inputs) times the
  // inverse matrix rounded to doubles, with error bounds (bounded_double.h). Nothing when a
  // coordinate is above the filter's range (exact_input: one below it enters as near_zero).
  // node(k) returns local node k's coordinates.
  template <class NodeAt>
  std::optional<Coords<BoundedDouble>> convert_bounded(NodeAt&& node) const {
    std::vector<std::array<BoundedDouble, 3>> points(lattice_.size());
    if (!convert_bounded_into(node, points.data())) return std::nullopt;
    Coords<BoundedDouble> out = zero_coords();
    for (std::size_t r = 0; r < points.size(); ++r)
      for (std::size_t d = 0; d < 3; ++d) out[d][r] = points[r][d];
    return out;
  }
  // The same into out[0, num_nodes()), control point r's coordinate d at out[r][d], with no
  // allocation (the mesh checks convert each boundary facet's element); false where
  // convert_bounded gives nothing. The same operations in the same order, so the same doubles.
  template <class NodeAt>
  bool convert_bounded_into(NodeAt&& node, std::array<BoundedDouble, 3>* out) const {
    const std::size_t n = lattice_.size();
    for (std::size_t r = 0; r < n; ++r)
      out[r] = {BoundedDouble(0), BoundedDouble(0), BoundedDouble(0)};
    for (std::size_t k = 0; k < n; ++k) {
      const std::array<double, 3>& x = node(k);
      for (std::size_t d = 0; d < 3; ++d) {
        const auto input = exact_input(x[d]);
        if (!input) return false;
        for (std::size_t r : nonzero_rows_[k])
          out[r][d].add_product(inverse_approx_[r * n + k], *input);
      }
    }
    return true;
  }
  // convert_bounded of the nodes moved by -node(0): the control points minus node 0, with the
  // same det J (M^-1's rows sum to 1, so the translation commutes with the conversion). Each
  // difference is rounded once, as BoundedDouble::rounded allows (an error below one ulp), and
  // its magnitude is then the element's extent rather than its distance from the origin: the
  // bound, a multiple of the magnitudes, stops growing with |x| / size, which made the filter
  // undecided on most small elements of a rounded .msh (the teapot body: 6,379 of 53,664
  // decided untranslated). Nothing when a difference is above the filter's range, or a node
  // above kMaxTranslatedInput; a difference below the range enters as near_zero
  // (rounded_input).
  template <class NodeAt>
  std::optional<Coords<BoundedDouble>> convert_bounded_translated(NodeAt&& node) const {
    const std::array<double, 3> origin = node(0);
    Coords<BoundedDouble> out = zero_coords();
    for (std::size_t k = 1; k < lattice_.size(); ++k) {
      const std::array<double, 3>& x = node(k);
      for (std::size_t d = 0; d < 3; ++d) {
        if (!(std::fabs(x[d]) <= kMaxTranslatedInput)) return std::nullopt;
        const double difference = x[d] - origin[d];  // 0 only for equal doubles
        if (difference == 0) continue;  // an exact zero term: neither value nor magnitude
        const auto term = rounded_input(difference);  // tiny ones: near_zero
        if (!term) return std::nullopt;
        add_node_term(out[d], k, *term);
      }
    }
    return out;
  }
  // The lattice index (i, j, k, l) of local node k.
  const Index4& lattice(std::size_t node) const { return lattice_[node]; }
  // M^-1[row][node] rounded, as the filter multiplies it, and the rows where the exact entry of
  // column `node` is nonzero (for LagrangeJacobianFilter, lagrange_filter.h).
  const BoundedDouble& inverse_entry(std::size_t row, std::size_t node) const {
    return inverse_approx_[row * lattice_.size() + node];
  }
  const std::vector<std::size_t>& nonzero_rows(std::size_t node) const { return nonzero_rows_[node]; }
  // M^-1[row][node], exactly.
  mpq_class exact_inverse_entry(std::size_t row, std::size_t node) const;

 private:
  Coords<BoundedDouble> zero_coords() const {
    Coords<BoundedDouble> out;
    for (auto& c : out) c.assign(lattice_.size(), BoundedDouble(0));
    return out;
  }
  // coordinate[r] += M^-1[r][k] * x over the rows r whose exact entry is nonzero.
  void add_node_term(std::vector<BoundedDouble>& coordinate, std::size_t k, const BoundedDouble& x) const {
    const std::size_t n = lattice_.size();
    for (std::size_t r : nonzero_rows_[k]) coordinate[r].add_product(inverse_approx_[r * n + k], x);
  }

  int order_;
  std::vector<Index4> lattice_;
  // M^-1 = inverse_numerators_ / inverse_denominator_, numerators rows by cols.
  std::vector<mpz_class> inverse_numerators_;
  mpz_class inverse_denominator_;
  std::vector<BoundedDouble> inverse_approx_;  // rows by cols, each entry rounded once
  // Per node (column), the rows whose exact entry is nonzero: a zero term changes neither the
  // value nor the magnitude, so skipping it keeps the bound (and M^-1 is sparse: a control
  // point on an edge or a facet depends only on the nodes there).
  std::vector<std::vector<std::size_t>> nonzero_rows_;
};

// The conversions of a mesh's tetrahedron blocks, one per block, shared by the checks that need
// them (const: read by several threads at once; lagrange_conversions in mesh_view.h).
using SharedConversions = std::vector<std::shared_ptr<const LagrangeToBernstein>>;

}  // namespace bzg::certify
