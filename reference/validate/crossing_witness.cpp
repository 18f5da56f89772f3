// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/crossing_witness.h"

#include <array>
#include <cmath>
#include <vector>

#include "reference/core/de_casteljau.h"
#include "reference/validate/approx_net.h"

namespace bzg {

namespace {

struct Interval {
  Scalar lo, hi;
};

// Solves the 3x3 system m x = r in doubles (Cramer); false if singular.
bool solve3(const std::array<D3, 3>& col, const D3& r, D3& x) {
  const double d = det3(col[0], col[1], col[2]);
  if (!std::isfinite(d) || d == 0) return false;
  x = {det3(r, col[1], col[2]) / d, det3(col[0], r, col[2]) / d, det3(col[0], col[1], r) / d};
  return true;
}

// The hull of the Bernstein coefficients of net restricted to the parameter triangle t: an
// enclosure of its values there, per coordinate.
std::array<Interval, 3> enclose(const TriangleNet<Vec3>& net, const ParamTriangle& t) {
  const auto sub = sub_triangle(net, t);
  std::array<Interval, 3> out{Interval{sub.points()[0].x, sub.points()[0].x},
                              Interval{sub.points()[0].y, sub.points()[0].y},
                              Interval{sub.points()[0].z, sub.points()[0].z}};
  for (const Vec3& p : sub.points()) {
    const Scalar c[3] = {p.x, p.y, p.z};
    for (std::size_t k = 0; k < 3; ++k) {
      if (c[k] < out[k].lo) out[k].lo = c[k];
      if (c[k] > out[k].hi) out[k].hi = c[k];
    }
  }
  return out;
}

// Strictly inside the unit parameter triangle (in the patch's own coordinates).
bool strictly_inside(const ParamTriangle& t) {
  for (const ParamPoint& p : t)
    if (!(p.u > 0 && p.v > 0 && p.u + p.v < 1)) return false;
  return true;
}

Scalar magnitude(const Interval& i) {
  return std::max(abs(i.lo), abs(i.hi));
}

std::optional<CrossingWitness> try_line(const BezierTriangle& a, const ParamTriangle& a_domain,
                                        const BezierTriangle& b, const ParamTriangle& b_domain,
                                        const ParamPoint& dir) {
  const auto au = partial_u(a), av = partial_v(a), bs = partial_u(b), bt = partial_v(b);
  const double du = dir.u.get_d(), dv = dir.v.get_d();
  const ApproxNet da = approximate(a), db = approximate(b), dau = approximate(au),
                  dav = approximate(av), dbs = approximate(bs), dbt = approximate(bt);
  // Newton in doubles from the centres.
  D3 x{0, 1.0 / 3, 1.0 / 3};
  for (int it = 0; it < 40; ++it) {
    const double u = 1.0 / 3 + x[0] * du, v = 1.0 / 3 + x[0] * dv;
    const D3 pa = evaluate(da, u, v), pb = evaluate(db, x[1], x[2]);
    const D3 f{pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]};
    const D3 au_ = evaluate(dau, u, v), av_ = evaluate(dav, u, v), bs_ = evaluate(dbs, x[1], x[2]),
             bt_ = evaluate(dbt, x[1], x[2]);
    const std::array<D3, 3> col{
        D3{au_[0] * du + av_[0] * dv, au_[1] * du + av_[1] * dv, au_[2] * du + av_[2] * dv},
        D3{-bs_[0], -bs_[1], -bs_[2]}, D3{-bt_[0], -bt_[1], -bt_[2]}};
    D3 step;
    if (!solve3(col, D3{-f[0], -f[1], -f[2]}, step)) return std::nullopt;
    for (std::size_t k = 0; k < 3; ++k) x[k] += step[k];
    if (!std::isfinite(x[0]) || std::abs(x[0]) > 10) return std::nullopt;
  }
  // The exact test on X = x~ + [-r, r]^3.
  const Scalar r = Scalar(1) / (1 << 24);
  const Scalar tau(x[0]), s(x[1]), t(x[2]);
  const ParamPoint pa{rational(1, 3) + tau * dir.u, rational(1, 3) + tau * dir.v};
  const ParamPoint pb{s, t};
  const ParamTriangle seg_a{ParamPoint{pa.u - r * dir.u, pa.v - r * dir.v},
                            ParamPoint{pa.u + r * dir.u, pa.v + r * dir.v},
                            ParamPoint{pa.u + r * dir.u, pa.v + r * dir.v}};
  const ParamTriangle box_b{ParamPoint{s - r, t - r}, ParamPoint{s + 3 * r, t - r},
                            ParamPoint{s - r, t + 3 * r}};
  if (!strictly_inside(compose(a_domain, seg_a)) || !strictly_inside(compose(b_domain, box_b)))
    return std::nullopt;
  const Vec3 f = evaluate(a, pa) - evaluate(b, pb);
  const auto ea_u = enclose(au, seg_a), ea_v = enclose(av, seg_a), eb_s = enclose(bs, box_b),
             eb_t = enclose(bt, box_b);
  // J_X columns: (dir.u a_u + dir.v a_v, -b_s, -b_t) as interval vectors.
  std::array<std::array<Interval, 3>, 3> jx;  // jx[row][col]
  for (std::size_t k = 0; k < 3; ++k) {
    const auto scale = [](const Interval& i, const Scalar& c) {
      return c >= 0 ? Interval{c * i.lo, c * i.hi} : Interval{c * i.hi, c * i.lo};
    };
    const Interval p = scale(ea_u[k], dir.u), q = scale(ea_v[k], dir.v);
    jx[k][0] = Interval{p.lo + q.lo, p.hi + q.hi};
    jx[k][1] = Interval{-eb_s[k].hi, -eb_s[k].lo};
    jx[k][2] = Interval{-eb_t[k].hi, -eb_t[k].lo};
  }
  // C: the inverse of the midpoint Jacobian, in doubles, then exact.
  std::array<D3, 3> mid;
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < 3; ++k) mid[c][k] = Scalar((jx[k][c].lo + jx[k][c].hi) / 2).get_d();
  std::array<std::array<Scalar, 3>, 3> cinv;
  for (std::size_t e = 0; e < 3; ++e) {
    D3 unit{0, 0, 0}, colv;
    unit[e] = 1;
    if (!solve3(mid, unit, colv)) return std::nullopt;
    for (std::size_t k = 0; k < 3; ++k) cinv[k][e] = Scalar(colv[k]);
  }
  const Scalar fv[3] = {f.x, f.y, f.z};
  for (std::size_t i = 0; i < 3; ++i) {
    Scalar cf = 0;
    for (std::size_t k = 0; k < 3; ++k) cf += cinv[i][k] * fv[k];
    Scalar spread = 0;  // r * sum_j |I - C J_X|_ij
    for (std::size_t j = 0; j < 3; ++j) {
      Interval m{Scalar(i == j ? 1 : 0), Scalar(i == j ? 1 : 0)};
      for (std::size_t k = 0; k < 3; ++k) {
        const Scalar c = cinv[i][k];
        const Interval& jj = jx[k][j];
        const Interval cj =
            c >= 0 ? Interval{c * jj.lo, c * jj.hi} : Interval{c * jj.hi, c * jj.lo};
        m = Interval{m.lo - cj.hi, m.hi - cj.lo};
      }
      spread += r * magnitude(m);
    }
    if (!(abs(cf) + spread < r)) return std::nullopt;  // K(X) not inside X
  }
  return CrossingWitness{evaluate(a, pa), pa, pb, r};
}

}  // namespace

std::optional<CrossingWitness> prove_crossing(const BezierTriangle& a,
                                              const ParamTriangle& a_domain,
                                              const BezierTriangle& b,
                                              const ParamTriangle& b_domain) {
  for (const ParamPoint& dir : {ParamPoint{1, 0}, ParamPoint{0, 1}, ParamPoint{1, -1}})
    if (auto w = try_line(a, a_domain, b, b_domain, dir)) return w;
  return std::nullopt;
}

}  // namespace bzg
