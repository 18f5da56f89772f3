// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/param_domain.h"

#include <ostream>

namespace bzg {

std::array<Scalar, 3> barycentric(const ParamPoint& p) {
  return {1 - p.u - p.v, p.u, p.v};
}

ParamTriangle unit_param_triangle() {
  return {ParamPoint{0, 0}, ParamPoint{1, 0}, ParamPoint{0, 1}};
}

Scalar signed_area(const ParamTriangle& t) {
  Scalar ax = t[1].u - t[0].u, ay = t[1].v - t[0].v;
  Scalar bx = t[2].u - t[0].u, by = t[2].v - t[0].v;
  return (ax * by - ay * bx) / 2;
}

ParamPoint map_to(const ParamTriangle& t, const ParamPoint& p) {
  const auto b = barycentric(p);
  return {b[0] * t[0].u + b[1] * t[1].u + b[2] * t[2].u,
          b[0] * t[0].v + b[1] * t[1].v + b[2] * t[2].v};
}

ParamPoint local_coordinates(const ParamTriangle& t, const ParamPoint& p) {
  const Scalar total = signed_area(t);
  return {signed_area({t[0], p, t[2]}) / total, signed_area({t[0], t[1], p}) / total};
}

ParamTriangle compose(const ParamTriangle& outer, const ParamTriangle& t) {
  return {map_to(outer, t[0]), map_to(outer, t[1]), map_to(outer, t[2])};
}

ParamPoint midpoint(const ParamPoint& a, const ParamPoint& b) {
  return {(a.u + b.u) / 2, (a.v + b.v) / 2};
}

bool on_unit_edge(const ParamPoint& p, int e) {
  if (e == 0) return p.v == 0;
  if (e == 1) return p.u + p.v == 1;
  return p.u == 0;
}

ParamPoint unit_edge_point(int e, const Scalar& w) {
  if (e == 0) return ParamPoint{w, 0};
  if (e == 1) return ParamPoint{1 - w, w};
  return ParamPoint{0, 1 - w};
}

bool contains(const ParamTriangle& t, const ParamPoint& p) {
  const Scalar total = signed_area(t);
  const Scalar a0 = signed_area({p, t[1], t[2]});
  const Scalar a1 = signed_area({t[0], p, t[2]});
  const Scalar a2 = signed_area({t[0], t[1], p});
  if (total > 0) return a0 >= 0 && a1 >= 0 && a2 >= 0;
  return a0 <= 0 && a1 <= 0 && a2 <= 0;
}

std::ostream& operator<<(std::ostream& os, const ParamPoint& p) {
  return os << '(' << p.u << ", " << p.v << ')';
}

std::ostream& operator<<(std::ostream& os, const ParamTriangle& t) {
  return os << '[' << t[0] << ' ' << t[1] << ' ' << t[2] << ']';
}

}  // namespace bzg
