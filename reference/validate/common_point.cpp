// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/common_point.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "reference/core/de_casteljau.h"
#include "reference/validate/approx_net.h"

namespace bzg {

namespace {

// An affine family of parameter points x(z) = base + sum_k z_k dirs[k] in a patch's unit
// domain: the interior (two directions), one edge (one) or one corner (none). Exact, so a
// rational z gives a rational point.
struct Family {
  ParamPoint base;
  std::vector<ParamPoint> dirs;
  double start[2] = {0, 0};
};

ParamPoint at(const Family& f, const std::vector<Scalar>& z, std::size_t first) {
  ParamPoint x = f.base;
  for (std::size_t k = 0; k < f.dirs.size(); ++k) {
    x.u += z[first + k] * f.dirs[k].u;
    x.v += z[first + k] * f.dirs[k].v;
  }
  return x;
}

std::array<double, 2> at_d(const Family& f, const std::vector<double>& z, std::size_t first) {
  std::array<double, 2> x{f.base.u.get_d(), f.base.v.get_d()};
  for (std::size_t k = 0; k < f.dirs.size(); ++k) {
    x[0] += z[first + k] * f.dirs[k].u.get_d();
    x[1] += z[first + k] * f.dirs[k].v.get_d();
  }
  return x;
}

// The families a piece reaches: always the interior; an edge of the unit triangle that one of
// the piece's corners lies on; a corner of the unit triangle that is one of the piece's.
std::vector<Family> families(const ParamTriangle& piece) {
  const ParamTriangle unit = unit_param_triangle();
  const ParamPoint c = map_to(piece, ParamPoint{rational(1, 3), rational(1, 3)});
  std::vector<Family> out;
  Family interior{ParamPoint{0, 0}, {ParamPoint{1, 0}, ParamPoint{0, 1}}};
  interior.start[0] = c.u.get_d();
  interior.start[1] = c.v.get_d();
  out.push_back(interior);
  for (int e = 0; e < 3; ++e) {
    bool reached = false;
    for (const ParamPoint& x : piece) reached = reached || on_unit_edge(x, e);
    if (!reached) continue;
    const ParamPoint& p = unit[static_cast<std::size_t>(e)];
    const ParamPoint& q = unit[static_cast<std::size_t>((e + 1) % 3)];
    const ParamPoint d{q.u - p.u, q.v - p.v};
    Family edge{p, {d}};
    // The projection of the piece's centre onto the edge, as the start.
    edge.start[0] =
        Scalar(((c.u - p.u) * d.u + (c.v - p.v) * d.v) / (d.u * d.u + d.v * d.v)).get_d();
    out.push_back(edge);
  }
  for (const ParamPoint& corner : unit)
    for (const ParamPoint& x : piece)
      if (x == corner) out.push_back(Family{corner, {}});
  return out;
}

D3 combine(const D3& p, double s, const D3& q, double t) {
  return {s * p[0] + t * q[0], s * p[1] + t * q[1], s * p[2] + t * q[2]};
}

// Solves the m x m system (m <= 4) by Gaussian elimination with partial pivoting.
bool solve(std::vector<std::vector<double>> m, std::vector<double> r, std::vector<double>& x) {
  const std::size_t n = r.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t i = c + 1; i < n; ++i)
      if (std::abs(m[i][c]) > std::abs(m[pivot][c])) pivot = i;
    if (!(std::abs(m[pivot][c]) > 0)) return false;
    std::swap(m[c], m[pivot]);
    std::swap(r[c], r[pivot]);
    for (std::size_t i = c + 1; i < n; ++i) {
      const double f = m[i][c] / m[c][c];
      for (std::size_t k = c; k < n; ++k) m[i][k] -= f * m[c][k];
      r[i] -= f * r[c];
    }
  }
  x.assign(n, 0);
  for (std::size_t c = n; c-- > 0;) {
    double s = r[c];
    for (std::size_t k = c + 1; k < n; ++k) s -= m[c][k] * x[k];
    x[c] = s / m[c][c];
  }
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

using Residual = std::function<std::vector<double>(const std::vector<double>&)>;

// Gauss-Newton (Newton for square systems) with a central-difference Jacobian: only a search,
// its result is verified exactly. Its thresholds (difference step, residual and step sizes)
// only steer where to look and when to give up; none of them decides anything (no epsilon in
// a verdict: a point is a witness only if the exact evaluation agrees).
std::optional<std::vector<double>> gauss_newton(const Residual& f, std::vector<double> z) {
  constexpr int kIterations = 60;
  constexpr int kPatience = 20;  // a zero-residual root converges fast from a nearby start
  constexpr double kStep = 1e-7;
  for (int it = 0; it < kIterations; ++it) {
    const std::vector<double> r = f(z);
    double size_r = 0;
    for (const double x : r) size_r = std::max(size_r, std::abs(x));
    if (it >= kPatience && size_r > 1e-8) return std::nullopt;  // no exact contact near here
    std::vector<std::vector<double>> jac(r.size(), std::vector<double>(z.size()));
    for (std::size_t k = 0; k < z.size(); ++k) {
      std::vector<double> zp = z, zm = z;
      zp[k] += kStep;
      zm[k] -= kStep;
      const std::vector<double> rp = f(zp), rm = f(zm);
      for (std::size_t i = 0; i < r.size(); ++i) jac[i][k] = (rp[i] - rm[i]) / (2 * kStep);
    }
    std::vector<std::vector<double>> normal(z.size(), std::vector<double>(z.size(), 0));
    std::vector<double> rhs(z.size(), 0);
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t k = 0; k < z.size(); ++k) {
        rhs[k] -= jac[i][k] * r[i];
        for (std::size_t l = 0; l < z.size(); ++l) normal[k][l] += jac[i][k] * jac[i][l];
      }
    std::vector<double> step;
    if (!solve(normal, rhs, step)) return std::nullopt;
    double size = 0;
    for (std::size_t k = 0; k < z.size(); ++k) {
      z[k] += step[k];
      size = std::max(size, std::abs(step[k]));
      if (std::abs(z[k]) > 4) return std::nullopt;  // left the domain for good
    }
    if (size < 1e-15) break;
  }
  return z;
}

class ContactSearch {
 public:
  ContactSearch(const BezierTriangle& a, const BezierTriangle& b)
      : a_(a),
        b_(b),
        da_{approximate(a), approximate(partial_u(a)), approximate(partial_v(a))},
        db_{approximate(b), approximate(partial_u(b)), approximate(partial_v(b))} {}

  // The contact equations for x in fa, y in fb: a(x) - b(y) = 0, and with tangency, the
  // derivatives along the one-dimensional side lie in the two-dimensional side's tangent plane.
  Residual equations(const Family& fa, const Family& fb, bool tangency) const {
    return [this, fa, fb, tangency](const std::vector<double>& z) {
      const auto x = at_d(fa, z, 0), y = at_d(fb, z, fa.dirs.size());
      const D3 pa = evaluate(da_[0], x[0], x[1]), pb = evaluate(db_[0], y[0], y[1]);
      std::vector<double> r{pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]};
      if (!tangency) return r;
      const D3 au = evaluate(da_[1], x[0], x[1]), av = evaluate(da_[2], x[0], x[1]);
      const D3 bs = evaluate(db_[1], y[0], y[1]), bt = evaluate(db_[2], y[0], y[1]);
      if (fa.dirs.size() == 2)
        for (const ParamPoint& d : fb.dirs)
          r.push_back(det3(au, av, combine(bs, d.u.get_d(), bt, d.v.get_d())));
      else
        for (const ParamPoint& d : fa.dirs)
          r.push_back(det3(bs, bt, combine(au, d.u.get_d(), av, d.v.get_d())));
      return r;
    };
  }

  // A root of the equations, rounded to rationals and checked exactly.
  std::optional<CommonPoint> solve_and_verify(const Family& fa, const Family& fb,
                                              bool tangency) const {
    std::vector<double> z(fa.start, fa.start + fa.dirs.size());
    z.insert(z.end(), fb.start, fb.start + fb.dirs.size());
    const auto root = gauss_newton(equations(fa, fb, tangency), z);
    if (!root) return std::nullopt;
    // Which rationals to try, simplest first; each is then checked exactly.
    for (const double tolerance : {1e-6, 1e-9, 1e-12}) {
      std::vector<Scalar> exact;
      for (const double v : *root) {
        const auto q = simplest_rational_near(v, tolerance, 1L << 40);
        if (!q) break;
        exact.push_back(*q);
      }
      if (exact.size() != root->size()) continue;
      const ParamPoint x = at(fa, exact, 0), y = at(fb, exact, fa.dirs.size());
      const ParamTriangle unit = unit_param_triangle();
      if (!contains(unit, x) || !contains(unit, y)) continue;
      const Vec3 p = evaluate(a_, x);
      if (p == evaluate(b_, y)) return CommonPoint{x, y, p};
    }
    return std::nullopt;
  }

 private:
  const BezierTriangle& a_;
  const BezierTriangle& b_;
  std::array<ApproxNet, 3> da_, db_;  // net, d/du, d/dv
};

}  // namespace

std::optional<Scalar> simplest_rational_near(double x, double tolerance, long max_denominator) {
  if (!std::isfinite(x) || std::abs(x) > 1e6) return std::nullopt;
  long h0 = 0, h1 = 1, k0 = 1, k1 = 0;  // convergents h/k
  double rest = x;
  for (int step = 0; step < 64; ++step) {
    const double a = std::floor(rest);
    const long ai = static_cast<long>(a);
    if (k1 != 0 && ai > (max_denominator - k0) / k1) return std::nullopt;
    const long h2 = ai * h1 + h0, k2 = ai * k1 + k0;
    h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    const Scalar q = rational(h1, k1);
    if (std::abs(x - q.get_d()) <= tolerance) return q;
    if (rest == a) return std::nullopt;
    rest = 1 / (rest - a);
  }
  return std::nullopt;
}

std::optional<CommonPoint> find_common_point(
    const BezierTriangle& a, const BezierTriangle& b, const PiecePairs& pieces,
    const std::function<bool(const CommonPoint&)>& is_witness) {
  const ContactSearch search(a, b);
  for (const auto& [pa, pb] : pieces) {
    for (const Family& fa : families(pa))
      for (const Family& fb : families(pb)) {
        const std::size_t m = fa.dirs.size() + fb.dirs.size();
        if (m == 0) continue;  // corner against corner: coincident corners are shared vertices
        // Two-dimensional contacts are tangential or not isolated; one edge against a patch
        // may cross it (square system) or rest on it tangentially.
        for (const bool tangency : {true, false}) {
          if ((tangency && m < 3) || (!tangency && m > 3)) continue;
          const auto c = search.solve_and_verify(fa, fb, tangency);
          if (c && is_witness(*c)) return c;
        }
      }
  }
  return std::nullopt;
}

}  // namespace bzg
