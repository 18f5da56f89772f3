// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/guard_region.h"

#include "reference/guard/guardability.h"

namespace bzg {

namespace {

// +1: all v.m >= 0; -1: all <= 0; both when all are 0; as a pair of flags.
struct Sides {
  bool positive = true, negative = true;
};

Sides sides(const std::vector<Vec3>& vs, const Vec3& m) {
  Sides s;
  for (const Vec3& v : vs) {
    const Scalar d = dot(v, m);
    if (d < 0) s.positive = false;
    if (d > 0) s.negative = false;
  }
  return s;
}

}  // namespace

std::optional<TangentPlanes> tangent_planes(const BezierTriangle& p) {
  const std::vector<Vec3> blue = blue_vectors(p).points();
  const std::vector<Vec3> red = red_vectors(p).points();
  std::optional<Vec3> pp, mm, mp, pm;
  for (const Vec3& b : blue) {
    for (const Vec3& r : red) {
      const Vec3 m = cross(b, r);
      if (m == Vec3{}) continue;
      const Sides sb = sides(blue, m), sr = sides(red, m);
      if (!pp && sb.positive && sr.positive) pp = m;
      if (!mm && sb.negative && sr.negative) mm = m;
      if (!mp && sb.negative && sr.positive) mp = m;
      if (!pm && sb.positive && sr.negative) pm = m;
    }
  }
  if (!pp || !mm || !mp || !pm) return std::nullopt;
  return TangentPlanes{*pp, *mm, *mp, *pm};
}

HalfSpace extreme_plane(const BezierTriangle& p, const Vec3& m) {
  Scalar best = dot(m, p.points().front());
  for (const Vec3& q : p.points()) {
    const Scalar d = dot(m, q);
    if (d > best) best = d;
  }
  return HalfSpace{m, best};
}

std::optional<std::vector<HalfSpace>> guard_region(const BezierTriangle& p,
                                                   const std::vector<int>& rotations) {
  std::vector<HalfSpace> region;
  for (int r : rotations) {
    const auto planes = tangent_planes(rotated(p, r));
    if (!planes) return std::nullopt;
    for (const Vec3& m : planes->normals()) region.push_back(extreme_plane(p, m));
  }
  return region;
}

bool in_region(const std::vector<HalfSpace>& region, const Vec3& x) {
  for (const HalfSpace& h : region)
    if (!h.contains(x)) return false;
  return true;
}

}  // namespace bzg
