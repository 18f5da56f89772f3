// SPDX-License-Identifier: AGPL-3.0-or-later
// RapidCheck generators for red-green refinement (reference/patches/refinement.h): a curved
// sheet cut into a random conforming patch mesh, and random sequences of subdivide() calls.
//
// The sheet is one regular Bezier triangle S of degree 1 to 3 (the flat lattice (i/n, j/n, 0)
// moved by at most 1/(8n) per coordinate, so S is injective), its unit domain cut into 1 to 23
// triangles by random 1:3 splits at rational interior points (any shape, vertices of any
// valence), each piece the exact sub-patch of S over its triangle (shared edges have identical
// control points by construction), then re-indexed by a random rotation and, at random,
// reversed, so shared edges are any local edge, run either way.
#pragma once

#include <rapidcheck.h>

#include <cstddef>
#include <ostream>
#include <vector>

#include "reference/core/bezier_triangle.h"
#include "reference/core/param_domain.h"

namespace bzg::gen {

struct CurvedSheet {
  std::vector<BezierTriangle> patches;
  std::vector<ParamTriangle> pieces;  // each patch's triangle in S's domain, for the report
};

inline std::ostream& operator<<(std::ostream& os, const CurvedSheet& c) {
  os << "CurvedSheet(" << c.patches.size() << " patches)\n";
  for (std::size_t p = 0; p < c.patches.size(); ++p)
    os << "  " << c.pieces[p] << ' ' << c.patches[p] << '\n';
  return os;
}

inline CurvedSheet draw_curved_sheet() {
  const int n = *rc::gen::inRange(1, 4);
  auto s = BezierTriangle::filled(n, Vec3{});
  const auto bump = [n] { return rational(*rc::gen::inRange(-8, 9), 64 * n); };
  for_each_triangle_index(n, [&](int i, int j) {
    s.at(i, j) = Vec3(rational(i, n) + bump(), rational(j, n) + bump(), bump());
  });
  std::vector<ParamTriangle> pieces{unit_param_triangle()};
  const int splits = *rc::gen::inRange(0, 12);
  for (int k = 0; k < splits; ++k) {
    const auto at = static_cast<std::size_t>(*rc::gen::inRange(0, static_cast<int>(pieces.size())));
    const ParamTriangle t = pieces[at];
    const int a = *rc::gen::inRange(1, 6), b = *rc::gen::inRange(1, 6);
    const int c = *rc::gen::inRange(1, 6);
    const ParamPoint m = map_to(t, ParamPoint{rational(b, a + b + c), rational(c, a + b + c)});
    pieces[at] = {t[0], t[1], m};
    pieces.push_back({t[1], t[2], m});
    pieces.push_back({t[2], t[0], m});
  }
  CurvedSheet out;
  for (const ParamTriangle& t : pieces) {
    BezierTriangle p = sub_triangle(s, t);
    for (int r = *rc::gen::inRange(0, 3); r > 0; --r) p = rotate(p);
    if (*rc::gen::arbitrary<bool>()) p = reverse(p);
    out.patches.push_back(std::move(p));
    out.pieces.push_back(t);
  }
  return out;
}

// Drawn at full size: RapidCheck's inRange scales with size, which would keep most sheets uncut.
inline rc::Gen<CurvedSheet> curved_sheet() {
  return rc::gen::resize(100, rc::gen::exec([] { return draw_curved_sheet(); }));
}

// A script of subdivide() rounds. Each pick is resolved against the triangles of that round:
// Any picks among all triangles, Green among the green halves (to reach the green-parent
// branch), Finest among those of the highest level (refining one spot deeply, which makes the
// closure cascade); Green and Finest fall back to Any when there is no candidate. `index` is
// taken modulo the number of candidates.
enum class PickFrom { Any, Green, Finest };
struct RefinementPick {
  PickFrom from = PickFrom::Any;
  unsigned index = 0;
};
using RefinementScript = std::vector<std::vector<RefinementPick>>;

inline RefinementScript draw_refinement_script(int max_rounds, int max_picks) {
  RefinementScript script;
  const int rounds = *rc::gen::inRange(1, max_rounds + 1);
  for (int r = 0; r < rounds; ++r) {
    std::vector<RefinementPick> picks;
    const int count = *rc::gen::inRange(1, max_picks + 1);
    for (int k = 0; k < count; ++k) {
      const auto from = static_cast<PickFrom>(*rc::gen::inRange(0, 3));
      picks.push_back(RefinementPick{from, *rc::gen::arbitrary<unsigned>()});
    }
    script.push_back(std::move(picks));
  }
  return script;
}

// Full size, as above: long scripts and indices over the whole triangle list.
inline rc::Gen<RefinementScript> refinement_script(int max_rounds, int max_picks) {
  return rc::gen::resize(
      100, rc::gen::exec([=] { return draw_refinement_script(max_rounds, max_picks); }));
}

inline std::ostream& operator<<(std::ostream& os, const RefinementScript& s) {
  os << "RefinementScript(";
  for (const auto& round : s) {
    os << '[';
    for (const RefinementPick& p : round) os << "agf"[static_cast<int>(p.from)] << p.index << ' ';
    os << ']';
  }
  return os << ')';
}

}  // namespace bzg::gen
