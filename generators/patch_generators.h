// SPDX-License-Identifier: AGPL-3.0-or-later
// Named RapidCheck generators of exact Bezier triangle inputs (header-only; installed as the
// CMake target bzg::generators, see examples/patch_generators). Every value prints exactly.
//
//   patchgen::patch_case(mode, lo, hi)  one triangle of a Mode (patch_shapes.h), degree lo..hi
//   patchgen::fan_gen(k_lo, k_hi, hi)   k patches on one curved edge (patch_meshes.h)
//   patchgen::closed_mesh_gen(hi)       a closed perturbed octahedron mesh, 8 or 32 patches
//   patchgen::invalid_gen(defect)       an input wrong for one reason (patch_invalid.h)
//   patchgen::rotation_gen()            an exact rational rotation (the Cayley transform)
//
// The constructions take their randomness from RapidCheck through RcSource, so failures
// shrink and replay from RapidCheck's printed seed; `bzg generate` runs the same
// constructions on SplitMix64 for files that are the same on every machine.
#pragma once

#include <rapidcheck.h>

#include "generators/bv_text.h"
#include "generators/patch_invalid.h"
#include "generators/patch_meshes.h"
#include "generators/patch_models.h"
#include "generators/patch_shapes.h"

namespace bzg::patchgen {

// in_range through rc::gen::inRange: usable only inside rc::gen::exec.
struct RcSource {
  long in_range(long lo, long hi) { return *rc::gen::inRange(lo, hi); }
};

inline rc::Gen<PatchCase> patch_case(Mode mode, int min_degree_, int max_degree_) {
  return rc::gen::exec([=] {
    RcSource s;
    const int lo = std::max(min_degree_, min_degree(mode));
    const int n = static_cast<int>(s.in_range(lo, std::max(lo, max_degree_) + 1));
    return patch(s, mode, n);
  });
}

inline rc::Gen<Fan> fan_gen(int min_k, int max_k, int max_degree_) {
  return rc::gen::exec([=] {
    RcSource s;
    const int k = static_cast<int>(s.in_range(min_k, max_k + 1));
    return fan(s, k, static_cast<int>(s.in_range(1, max_degree_ + 1)));
  });
}

struct ClosedMesh {
  std::vector<Triangle> patches;
  int subdivision = 1;  // m: 8 m^2 patches
  mpq_class move;       // per coordinate
};

inline std::ostream& operator<<(std::ostream& os, const ClosedMesh& c) {
  os << "ClosedMesh(m " << c.subdivision << ", move " << c.move << ")\n";
  for (const Triangle& t : c.patches) os << "  " << t << '\n';
  return os;
}

// m in {1, 2}, degree 1..max_degree, every control point moved by up to 1/(16 n m) per
// coordinate (well inside the 20%/n of Set D), then moved by a random similarity.
inline rc::Gen<ClosedMesh> closed_mesh_gen(int max_degree_) {
  return rc::gen::exec([=] {
    RcSource s;
    const int m = static_cast<int>(s.in_range(1, 3)),
              n = static_cast<int>(s.in_range(1, max_degree_ + 1));
    ClosedMesh c{closed_mesh(s, m, n, rational(1, 16 * n * m)), m, rational(1, 16 * n * m)};
    const Motion motion = random_motion(s, 4);
    for (Triangle& t : c.patches) t = motion.apply(t);
    return c;
  });
}

inline rc::Gen<InvalidCase> invalid_gen(Defect defect) {
  return rc::gen::exec([=] {
    RcSource s;
    return invalid_case(s, defect);
  });
}

inline rc::Gen<std::array<Point, 3>> rotation_gen() {
  return rc::gen::exec([] {
    RcSource s;
    return random_motion(s, 1).columns;
  });
}

}  // namespace bzg::patchgen

namespace rc {

// An arbitrary valid single patch: a regular triangle of degree 1..6.
template <>
struct Arbitrary<bzg::patchgen::PatchCase> {
  static Gen<bzg::patchgen::PatchCase> arbitrary() {
    return bzg::patchgen::patch_case(bzg::patchgen::Mode::Regular, 1, 6);
  }
};

}  // namespace rc
