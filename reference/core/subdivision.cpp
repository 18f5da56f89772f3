// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/core/subdivision.h"

#include <ostream>
#include <stdexcept>

namespace bzg {

SubPatch whole_patch(std::size_t parent, BezierTriangle net) {
  return SubPatch{parent, unit_param_triangle(), std::move(net)};
}

SubPatch restrict_to(const SubPatch& s, const ParamTriangle& local) {
  return SubPatch{s.parent, compose(s.domain, local), sub_triangle(s.net, local)};
}

std::array<SubPatch, 4> split_1to4(const SubPatch& s) {
  const ParamTriangle c = unit_param_triangle();
  const ParamPoint m01 = midpoint(c[0], c[1]);
  const ParamPoint m12 = midpoint(c[1], c[2]);
  const ParamPoint m20 = midpoint(c[2], c[0]);
  return {restrict_to(s, {c[0], m01, m20}), restrict_to(s, {m01, c[1], m12}),
          restrict_to(s, {m20, m12, c[2]}), restrict_to(s, {m12, m20, m01})};
}

std::array<SubPatch, 2> split_1to2(const SubPatch& s, int e) {
  if (e < 0 || e > 2) throw std::invalid_argument("split_1to2: edge must be 0, 1 or 2");
  const ParamTriangle c = unit_param_triangle();
  const ParamPoint& a = c[static_cast<std::size_t>(e)];
  const ParamPoint& b = c[static_cast<std::size_t>((e + 1) % 3)];
  const ParamPoint& opposite = c[static_cast<std::size_t>((e + 2) % 3)];
  const ParamPoint m = midpoint(a, b);
  return {restrict_to(s, {a, m, opposite}), restrict_to(s, {m, b, opposite})};
}

std::ostream& operator<<(std::ostream& os, const SubPatch& s) {
  return os << "SubPatch(parent " << s.parent << ", domain " << s.domain << ", " << s.net << ')';
}

}  // namespace bzg
