// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/guard/guard_region.h"

#include <algorithm>

#include "reference/guard/guardability.h"
#include "reference/guard/primitive_direction.h"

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

// The first vector of each ray among vs, zero vectors dropped, in index order: appended to
// `vectors` and (as primitive integer directions) to `dirs`.
void add_rays(const std::vector<Vec3>& vs, std::vector<Vec3>& vectors,
              std::vector<PrimitiveDirection>& dirs) {
  const std::size_t first = dirs.size();
  for (const Vec3& v : vs) {
    PrimitiveDirection d = primitive_direction(v);
    if (d == PrimitiveDirection{}) continue;
    if (std::find(dirs.begin() + static_cast<std::ptrdiff_t>(first), dirs.end(), d) != dirs.end())
      continue;
    vectors.push_back(v);
    dirs.push_back(std::move(d));
  }
}

}  // namespace

std::optional<TangentPlanes> tangent_planes_all_pairs(const BezierTriangle& p) {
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

std::optional<TangentPlanes> tangent_planes(const BezierTriangle& p) {
  // Same search as tangent_planes_all_pairs, with the same first pair per kind: a vector on
  // the ray of an earlier one (or zero) spans only planes already tried with the same
  // oriented normal up to a positive factor, and the side tests use primitive integer
  // directions (positive multiples, the same signs). Blue rays are [0, nb), red [nb, end).
  std::vector<Vec3> vectors;
  std::vector<PrimitiveDirection> dirs;
  add_rays(blue_vectors(p).points(), vectors, dirs);
  const std::size_t nb = dirs.size();
  add_rays(red_vectors(p).points(), vectors, dirs);
  const std::size_t end = dirs.size();
  const DirectionSet set(std::move(dirs));
  std::optional<Vec3> pp, mm, mp, pm;
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t r = nb; r < end; ++r) {
      if (pp && mm && mp && pm) return TangentPlanes{*pp, *mm, *mp, *pm};
      if (set.parallel(b, r)) continue;
      const DirectionSides sb = set.sides(b, r, 0, nb);
      if (!((sb.positive && (!pp || !pm)) || (sb.negative && (!mm || !mp)))) continue;
      const DirectionSides sr = set.sides(b, r, nb, end);
      const auto m = [&] { return cross(vectors[b], vectors[r]); };
      if (!pp && sb.positive && sr.positive) pp = m();
      if (!mm && sb.negative && sr.negative) mm = m();
      if (!mp && sb.negative && sr.positive) mp = m();
      if (!pm && sb.positive && sr.negative) pm = m();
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
