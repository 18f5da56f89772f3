// SPDX-License-Identifier: AGPL-3.0-or-later
// TriangleNet<T>: the control net of a triangular Bernstein-Bezier polynomial of degree n
// with coefficients of type T (Vec3 for a Bezier triangle, Def. 1; Scalar for a scalar
// polynomial such as a component of a normal). Storage order: see simplex_index.h.
//
// T needs T{} == 0, T + T, T - T, T += T and Scalar * T. Degree 0 (a constant) is allowed
// here because derivatives of linear nets are constants; input patches have degree >= 1.
#pragma once

#include <array>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/core/simplex_index.h"

namespace bzg {

template <class T>
class TriangleNet {
 public:
  TriangleNet() = default;
  // Precondition: degree >= 0 and points.size() == triangle_size(degree).
  TriangleNet(int degree, std::vector<T> points) : degree_(degree), points_(std::move(points)) {
    if (degree < 0 || points_.size() != triangle_size(degree))
      throw std::invalid_argument("TriangleNet: degree " + std::to_string(degree) + " needs " +
                                  std::to_string(triangle_size(degree)) + " control points, got " +
                                  std::to_string(points_.size()));
  }
  static TriangleNet filled(int degree, const T& value) {
    return TriangleNet(degree, std::vector<T>(triangle_size(degree), value));
  }

  int degree() const { return degree_; }
  const T& at(int i, int j) const { return points_[triangle_index(degree_, i, j)]; }
  T& at(int i, int j) { return points_[triangle_index(degree_, i, j)]; }
  // By value on temporaries, so `for (auto& p : blue_vectors(t).points())` cannot dangle.
  const std::vector<T>& points() const& { return points_; }
  std::vector<T> points() && { return std::move(points_); }

  // The three corner control points p_00, p_n0, p_0n (corners c0, c1, c2).
  std::array<T, 3> corners() const { return {at(0, 0), at(degree_, 0), at(0, degree_)}; }

  friend bool operator==(const TriangleNet& a, const TriangleNet& b) {
    return a.degree_ == b.degree_ && a.points_ == b.points_;
  }

 private:
  int degree_ = 0;
  std::vector<T> points_;
};

// Calls f(i, j) for every multi-index i + j <= n in storage order.
template <class F>
void for_each_triangle_index(int n, F&& f) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i + j <= n; ++i) f(i, j);
}

// The n + 1 control points of local edge e (from corner e to corner (e + 1) mod 3):
// edge 0 is v = 0 (p_00 .. p_n0), edge 1 is u + v = 1 (p_n0 .. p_0n), edge 2 is u = 0
// (p_0n .. p_00).
template <class T>
std::vector<T> edge_control_points(const TriangleNet<T>& net, int e) {
  const int n = net.degree();
  std::vector<T> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (int s = 0; s <= n; ++s) {
    if (e == 0) out.push_back(net.at(s, 0));
    if (e == 1) out.push_back(net.at(n - s, s));
    if (e == 2) out.push_back(net.at(0, n - s));
  }
  if (e < 0 || e > 2) throw std::invalid_argument("edge_control_points: edge must be 0, 1 or 2");
  return out;
}

// One rotation of the indexing (Def. 5 tests all three): q_ij = p_(n-i-j)i. The corner roles
// cycle (c1, c2, c0) -> (c0, c1, c2), so the orientation is kept and
// Q(u, v) = P(1 - u - v, u).
template <class T>
TriangleNet<T> rotate(const TriangleNet<T>& net) {
  const int n = net.degree();
  auto out = TriangleNet<T>::filled(n, T{});
  for_each_triangle_index(n, [&](int i, int j) { out.at(i, j) = net.at(n - i - j, i); });
  return out;
}

// Reversal of orientation (a face element is built on both sides): q_ij = p_ji, so
// Q(u, v) = P(v, u) and the normal is negated.
template <class T>
TriangleNet<T> reverse(const TriangleNet<T>& net) {
  auto out = TriangleNet<T>::filled(net.degree(), T{});
  for_each_triangle_index(net.degree(), [&](int i, int j) { out.at(i, j) = net.at(j, i); });
  return out;
}

// Forward differences along u (the blue vectors Gamma^0_ij = p_(i+1)j - p_ij, Def. 1) and
// along v (the red vectors Gamma^1_ij = p_i(j+1) - p_ij). Degree n - 1; precondition n >= 1.
template <class T>
TriangleNet<T> differences_u(const TriangleNet<T>& net) {
  auto out = TriangleNet<T>::filled(net.degree() - 1, T{});
  for_each_triangle_index(net.degree() - 1,
                          [&](int i, int j) { out.at(i, j) = net.at(i + 1, j) - net.at(i, j); });
  return out;
}

template <class T>
TriangleNet<T> differences_v(const TriangleNet<T>& net) {
  auto out = TriangleNet<T>::filled(net.degree() - 1, T{});
  for_each_triangle_index(net.degree() - 1,
                          [&](int i, int j) { out.at(i, j) = net.at(i, j + 1) - net.at(i, j); });
  return out;
}

template <class T>
std::ostream& operator<<(std::ostream& os, const TriangleNet<T>& net) {
  os << "TriangleNet(degree " << net.degree() << ":";
  for (const T& p : net.points()) os << ' ' << p;
  return os << ')';
}

}  // namespace bzg
