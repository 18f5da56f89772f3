// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/checks/lagrange_filter.h"

#include <cmath>
#include <stdexcept>

#include "certify/bernstein/jacobian.h"

namespace bzg::certify {

namespace {
// Largest sizes, at degree kMaxCertifyDegree: control points, derivative nets (degree n - 1),
// their cross products (2(n - 1)) and det J (3(n - 1)).
constexpr std::size_t kMaxPoints = simplex3_count(kMaxCertifyDegree);
constexpr std::size_t kMaxDerivative = simplex3_count(kMaxCertifyDegree - 1);
constexpr std::size_t kMaxCross = simplex3_count(2 * (kMaxCertifyDegree - 1));
constexpr double kUnitRoundoff = 0x1p-53;
// bounded_double.h's threshold applies while depth * u <= 1/100.
constexpr double kMaxDepthTimesU = 0.01;

// Values and magnitudes side by side.
struct VM {
  double v, m;
};
using VM3 = std::array<VM, 3>;

// acc += a * b, acc -= c * d, as BoundedDouble's add_product and operator-= round them.
inline void add_product(VM& acc, const VM& a, const VM& b) {
  acc.v += a.v * b.v;
  acc.m += a.m * b.m;
}
inline void sub_product(VM& acc, const VM& a, const VM& b) {
  acc.v -= a.v * b.v;
  acc.m += a.m * b.m;
}
}  // namespace

LagrangeJacobianFilter::LagrangeJacobianFilter(const LagrangeToBernstein& conversion)
    : order_(conversion.order()), points_(conversion.num_nodes()) {
  // Node-major, so that each node is range-checked once; every node k >= 1 has a term (M^-1
  // is invertible, no column is zero), as convert_bounded_translated checks every node.
  for (std::size_t k = 1; k < points_; ++k)  // node 0 is the origin of the translation
    for (std::size_t r : conversion.nonzero_rows(k)) {
      const BoundedDouble& e = conversion.inverse_entry(r, k);
      node_terms_.push_back({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(r), e.value, e.magnitude});
    }
  const int m = order_ - 1;
  for (int axis = 0; axis < 3; ++axis)
    for_each_index4(m, [&](const Index4& a) {
      Index4 next = a;
      next[static_cast<std::size_t>(axis)] += 1;
      derivative_[static_cast<std::size_t>(axis)].push_back(
          {static_cast<std::uint32_t>(simplex3_index(order_, next)),
           static_cast<std::uint32_t>(simplex3_index(order_, a)),
           static_cast<double>(multinomial4(a))});
    });
  // D_gamma from the BoundedDouble computation itself, on nodes whose differences from node 0
  // are all nonzero (so no term is skipped): node k at (k, k, k).
  const auto generic = conversion.convert_bounded_translated([](std::size_t k) {
    const auto x = static_cast<double>(k);
    return std::array<double, 3>{x, x, x};
  });
  if (!generic) throw std::logic_error("LagrangeJacobianFilter: generic nodes out of range");
  const TetPoly<BoundedDouble> s = jacobian_scaled(*generic, order_);
  for (const BoundedDouble& c : s.coeffs) {
    depths_.push_back(c.depth);
    thresholds_.push_back(1.25 * c.depth * kUnitRoundoff);
  }
}

bool LagrangeJacobianFilter::evaluate(const std::array<double, 3>* const* nodes, double* values,
                                      double* magnitudes) const {
  // Control points minus node 0 (convert_bounded_translated).
  std::array<VM3, kMaxPoints> p;
  for (std::size_t r = 0; r < points_; ++r) p[r] = {VM{0, 0}, VM{0, 0}, VM{0, 0}};
  const std::array<double, 3>& origin = *nodes[0];
  std::uint32_t node = 0;
  // Each difference as rounded_input makes it there: its value and magnitude (a tiny one is
  // near_zero, value 0, at depth 2 as a rounded one, so D_gamma still bounds the depth).
  std::array<double, 3> diff{}, term_value{}, term_magnitude{};
  for (const NodeTerm& t : node_terms_) {
    if (t.node != node) {
      node = t.node;
      const std::array<double, 3>& x = *nodes[node];
      for (std::size_t d = 0; d < 3; ++d) {
        if (!(std::fabs(x[d]) <= kMaxTranslatedInput)) return false;
        diff[d] = x[d] - origin[d];
        if (diff[d] == 0) continue;
        const auto term = rounded_input(diff[d]);
        if (!term) return false;
        term_value[d] = term->value;
        term_magnitude[d] = term->magnitude;
      }
    }
    for (std::size_t d = 0; d < 3; ++d) {
      if (diff[d] == 0) continue;  // skipped, as there
      p[t.row][d].v += t.value * term_value[d];
      p[t.row][d].m += t.magnitude * term_magnitude[d];
    }
  }
  // Scaled derivative nets (jacobian.h, detail::scaled_derivative).
  std::array<std::array<VM3, kMaxDerivative>, 3> der;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const auto& table = derivative_[axis];
    for (std::size_t i = 0; i < table.size(); ++i) {
      const DerivativeTerm& t = table[i];
      for (std::size_t c = 0; c < 3; ++c) {
        der[axis][i][c].v = (p[t.hi][c].v - p[t.lo][c].v) * t.weight;
        der[axis][i][c].m = (p[t.hi][c].m + p[t.lo][c].m) * t.weight;
      }
    }
  }
  // cross = dv x dw, then S = du . cross (jacobian_scaled, same tables, same order).
  const int m = order_ - 1;
  std::array<VM3, kMaxCross> cross;
  const std::size_t cross_size = simplex3_count(2 * m);
  for (std::size_t i = 0; i < cross_size; ++i) cross[i] = {VM{0, 0}, VM{0, 0}, VM{0, 0}};
  for (const auto& [b, d, out] : detail::product_table(m, false)) {
    const VM3& a = der[1][b];
    const VM3& e = der[2][d];
    VM3& acc = cross[out];
    add_product(acc[0], a[1], e[2]);
    sub_product(acc[0], a[2], e[1]);
    add_product(acc[1], a[2], e[0]);
    sub_product(acc[1], a[0], e[2]);
    add_product(acc[2], a[0], e[1]);
    sub_product(acc[2], a[1], e[0]);
  }
  const std::size_t n = thresholds_.size();
  for (std::size_t g = 0; g < n; ++g) values[g] = magnitudes[g] = 0;
  for (const auto& [a, e, out] : detail::product_table(m, true))
    for (std::size_t c = 0; c < 3; ++c) {
      values[out] += der[0][a][c].v * cross[e][c].v;
      magnitudes[out] += der[0][a][c].m * cross[e][c].m;
    }
  return true;
}

bool LagrangeJacobianFilter::proves_regular(const std::array<double, 3>* const* nodes) const {
  constexpr std::size_t kMaxCoefficients = simplex3_count(3 * (kMaxCertifyDegree - 1));
  std::array<double, kMaxCoefficients> values, magnitudes;
  if (!evaluate(nodes, values.data(), magnitudes.data())) return false;
  for (std::size_t g = 0; g < thresholds_.size(); ++g) {
    // sign_if_certain() == +1 with depth D_gamma (bounded_double.h).
    if (!std::isfinite(values[g]) || !std::isfinite(magnitudes[g]) ||
        depths_[g] * kUnitRoundoff > kMaxDepthTimesU || !(values[g] > thresholds_[g] * magnitudes[g]))
      return false;
  }
  return true;
}

}  // namespace bzg::certify
