// SPDX-License-Identifier: AGPL-3.0-or-later
// TetNet<T>: the control net of a tetrahedral Bernstein-Bezier polynomial of degree n
// (Def. 2), p_ijk with i + j + k <= n, stored layer by layer (simplex_index.h). The same
// requirements on T as TriangleNet.
#pragma once

#include <array>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/core/scalar.h"
#include "reference/core/simplex_index.h"
#include "reference/core/triangle_net.h"

namespace bzg {

template <class T>
class TetNet {
 public:
  TetNet() = default;
  // Precondition: degree >= 0 and points.size() == tet_size(degree).
  TetNet(int degree, std::vector<T> points) : degree_(degree), points_(std::move(points)) {
    if (degree < 0 || points_.size() != tet_size(degree))
      throw std::invalid_argument("TetNet: degree " + std::to_string(degree) + " needs " +
                                  std::to_string(tet_size(degree)) + " control points, got " +
                                  std::to_string(points_.size()));
  }
  static TetNet filled(int degree, const T& value) {
    return TetNet(degree, std::vector<T>(tet_size(degree), value));
  }

  int degree() const { return degree_; }
  const T& at(int i, int j, int k) const { return points_[tet_index(degree_, i, j, k)]; }
  T& at(int i, int j, int k) { return points_[tet_index(degree_, i, j, k)]; }
  // By value on temporaries, so `for (auto& p : blue_vectors(t).points())` cannot dangle.
  const std::vector<T>& points() const& { return points_; }
  std::vector<T> points() && { return std::move(points_); }

  friend bool operator==(const TetNet& a, const TetNet& b) {
    return a.degree_ == b.degree_ && a.points_ == b.points_;
  }

 private:
  int degree_ = 0;
  std::vector<T> points_;
};

template <class F>
void for_each_tet_index(int n, F&& f) {
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j + k <= n; ++j)
      for (int i = 0; i + j + k <= n; ++i) f(i, j, k);
}

// Layer k of the net, p_ij(k) with i + j <= n - k, as a triangle net; layer 0 is the base.
template <class T>
TriangleNet<T> layer(const TetNet<T>& net, int k) {
  auto out = TriangleNet<T>::filled(net.degree() - k, T{});
  for_each_triangle_index(net.degree() - k, [&](int i, int j) { out.at(i, j) = net.at(i, j, k); });
  return out;
}

// Forward differences along axis 0 (u), 1 (v) or 2 (w): Delta^axis_ijk of Def. 2, degree n - 1.
template <class T>
TetNet<T> differences(const TetNet<T>& net, int axis) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("differences: axis must be 0, 1 or 2");
  auto out = TetNet<T>::filled(net.degree() - 1, T{});
  for_each_tet_index(net.degree() - 1, [&](int i, int j, int k) {
    out.at(i, j, k) = net.at(i + (axis == 0), j + (axis == 1), k + (axis == 2)) - net.at(i, j, k);
  });
  return out;
}

// One de Casteljau step at barycentric weights (b0, b1, b2, b3) on the corners
// (p_000, p_n00, p_0n0, p_00n). Degree n -> n - 1.
template <class T>
TetNet<T> casteljau_step(const TetNet<T>& net, const std::array<Scalar, 4>& b) {
  auto out = TetNet<T>::filled(net.degree() - 1, T{});
  for_each_tet_index(net.degree() - 1, [&](int i, int j, int k) {
    T q = b[0] * net.at(i, j, k);
    q += b[1] * net.at(i + 1, j, k);
    q += b[2] * net.at(i, j + 1, k);
    q += b[3] * net.at(i, j, k + 1);
    out.at(i, j, k) = std::move(q);
  });
  return out;
}

// H(u, v, w) by de Casteljau.
template <class T>
T evaluate(TetNet<T> net, const Scalar& u, const Scalar& v, const Scalar& w) {
  const std::array<Scalar, 4> b{1 - u - v - w, u, v, w};
  while (net.degree() > 0) net = casteljau_step(net, b);
  return net.at(0, 0, 0);
}

template <class T>
std::ostream& operator<<(std::ostream& os, const TetNet<T>& net) {
  os << "TetNet(degree " << net.degree() << ":";
  for (const T& p : net.points()) os << ' ' << p;
  return os << ')';
}

}  // namespace bzg
