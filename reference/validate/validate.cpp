// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/validate/validate.h"

#include <algorithm>
#include <sstream>

#include "reference/validate/degeneracy.h"
#include "reference/validate/pair_check.h"
#include "reference/validate/parallel.h"
#include "reference/validate/self_check.h"

namespace bzg {

namespace {

struct Box {
  Vec3 lo, hi;
};

Box box_of(const BezierTriangle& t) {
  Box b{t.points().front(), t.points().front()};
  for (const Vec3& p : t.points()) {
    b.lo = Vec3(std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z));
    b.hi = Vec3(std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z));
  }
  return b;
}

bool boxes_meet(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y &&
         a.lo.z <= b.hi.z && b.lo.z <= a.hi.z;
}

// Pairs of patches whose control-point boxes meet (closed), by a sweep along x.
std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const std::vector<Box>& boxes) {
  std::vector<std::size_t> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && boxes[order[j]].lo.x <= boxes[order[i]].hi.x;
         ++j)
      if (boxes_meet(boxes[order[i]], boxes[order[j]]))
        out.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
  return out;
}

SharedBoundary shared_boundary(const PatchMesh& mesh, std::size_t p, std::size_t q) {
  SharedBoundary s;
  for (int ep = 0; ep < 3; ++ep) {
    const MeshEdge& e = mesh.edges[mesh.patch_edges[p][static_cast<std::size_t>(ep)]];
    for (const EdgeUse& use : e.uses)
      if (use.patch == q) s.edges.emplace_back(ep, use.local_edge);
  }
  for (int cp = 0; cp < 3; ++cp)
    for (int cq = 0; cq < 3; ++cq)
      if (mesh.patch_vertices[p][static_cast<std::size_t>(cp)] ==
          mesh.patch_vertices[q][static_cast<std::size_t>(cq)])
        s.corners.emplace_back(cp, cq);
  return s;
}

std::string point_text(const Vec3& x) {
  std::ostringstream os;
  os << '(' << x.x.get_d() << ", " << x.y.get_d() << ", " << x.z.get_d() << ')';
  return os.str();
}

std::string exact_text(const Vec3& x) {
  return "(" + x.x.get_str() + ", " + x.y.get_str() + ", " + x.z.get_str() + ")";
}

std::string approx_param_text(const ParamPoint& x) {
  std::ostringstream os;
  os << "(u, v) = (" << x.u.get_d() << ", " << x.v.get_d() << ')';
  return os.str();
}

std::string param_text(const ParamPoint& x) {
  std::ostringstream os;
  os << "(u, v) = (" << x.u << ", " << x.v << ')';
  return os.str();
}

std::string triangle_text(const ParamTriangle& t) {
  std::ostringstream os;
  os << '[' << t[0].u << ' ' << t[0].v << "; " << t[1].u << ' ' << t[1].v << "; " << t[2].u << ' '
     << t[2].v << ']';
  return os.str();
}

std::optional<InputProblem> regularity_problem(const BezierTriangle& t, std::size_t index,
                                               int depth) {
  const PatchRegularity r = check_patch_regularity(t, depth);
  if (r.verdict == Validity::Valid) return std::nullopt;
  InputProblem p{InputCheck::Irregularity, r.verdict, {index}, "", {}};
  if (r.zero_at) {
    p.witness.point = evaluate(t, *r.zero_at);
    p.witness.exact = true;
    p.witness.parameters = {*r.zero_at};
  }
  if (r.zero_at)
    p.location =
        "N = 0 at " + param_text(*r.zero_at) + ", the point " + point_text(evaluate(t, *r.zero_at));
  else if (r.sign_change)
    p.location = "N changes direction between " + param_text((*r.sign_change)[0]) + " and " +
                 param_text((*r.sign_change)[1]) + ", so it vanishes between them";
  else
    p.location = "N != 0 not proven at depth " + std::to_string(depth);
  return p;
}

// Why an unresolved piece pair at a shared corner may stay so: an edge of each leaves the
// corner in the same direction (common_tangent_at_corner). Empty if not.
std::string tangential_corner_hint(const BezierTriangle& p, const BezierTriangle& q,
                                   const SharedBoundary& s,
                                   const std::pair<ParamTriangle, ParamTriangle>& pieces) {
  const ParamTriangle unit = unit_param_triangle();
  const auto has = [](const ParamTriangle& t, const ParamPoint& x) {
    return t[0] == x || t[1] == x || t[2] == x;
  };
  for (const auto& [cp, cq] : s.corners) {
    // One piece at the corner suffices: the other may be its neighbour, the surfaces being
    // tangentially close all along the common direction.
    if (!has(pieces.first, unit[static_cast<std::size_t>(cp)]) &&
        !has(pieces.second, unit[static_cast<std::size_t>(cq)]))
      continue;
    if (const auto edges = common_tangent_at_corner(p, cp, q, cq))
      return "; at their shared corner " + point_text(p.corners()[static_cast<std::size_t>(cp)]) +
             ", edge " + std::to_string(edges->first) + " of the first and edge " +
             std::to_string(edges->second) +
             " of the second leave in the same direction (a tangential contact no certificate here "
             "separates)";
  }
  return "";
}

// The problem report of a pair that is not Valid: the witness check_pair found.
InputProblem intersection_problem(const PairCheck& c, const BezierTriangle& p,
                                  const BezierTriangle& q, const SharedBoundary& s, std::size_t i,
                                  std::size_t j, int depth) {
  InputProblem prob{InputCheck::Intersection, c.verdict, {i, j}, "", {}};
  ProblemWitness& w = prob.witness;
  w.point = c.intersection;
  w.exact = c.intersection && !c.bracketed;
  if (c.crossing_params) w.parameters = {c.crossing_params->first, c.crossing_params->second};
  if (c.verdict == Validity::Inconclusive) w.pieces = {c.unseparated->first, c.unseparated->second};
  const auto proven_near = [&] {
    return ": a common point is proven (Krawczyk test, exact) within 2^-24 of " +
           approx_param_text(c.crossing_params->first) + " on the first and " +
           approx_param_text(c.crossing_params->second) + " on the second";
  };
  if (c.intersection && c.bracketed && c.crossing_edges) {
    prob.location = "their edges " + std::to_string(c.crossing_edges->first) + " and " +
                    std::to_string(c.crossing_edges->second) + " lie in one plane and cross near " +
                    point_text(*c.intersection) + proven_near();
  } else if (c.intersection && c.bracketed) {
    prob.location = "the patches cross near " + point_text(*c.intersection) + proven_near();
  } else if (c.intersection && c.crossing_params) {
    prob.location = "the patches meet at " + point_text(*c.intersection) + " (exactly " +
                    exact_text(*c.intersection) + ", at " + param_text(c.crossing_params->first) +
                    " on the first and " + param_text(c.crossing_params->second) +
                    " on the second)";
  } else if (c.intersection) {
    prob.location = "the patches intersect at " + point_text(*c.intersection) + " (exactly " +
                    exact_text(*c.intersection) + "), inside the sub-patches over " +
                    triangle_text(c.unseparated->first) + " and " +
                    triangle_text(c.unseparated->second);
  } else {
    const ParamPoint centre =
        map_to(c.unseparated->first, ParamPoint{rational(1, 3), rational(1, 3)});
    prob.location = "sub-patches over " + triangle_text(c.unseparated->first) + " and " +
                    triangle_text(c.unseparated->second) + " could not be separated at depth " +
                    std::to_string(depth) + ", near " + point_text(evaluate(p, centre)) +
                    tangential_corner_hint(p, q, s, *c.unseparated);
  }
  return prob;
}

// The problem report of a patch that is not proven injective: check_self's witness, both
// parameter points and triangles in the patch's own domain.
InputProblem self_intersection_problem(const PairCheck& c, const BezierTriangle& p, std::size_t i,
                                       int depth) {
  InputProblem prob{InputCheck::Intersection, c.verdict, {i}, "", {}};
  ProblemWitness& w = prob.witness;
  w.point = c.intersection;
  w.exact = c.intersection && !c.bracketed;
  if (c.crossing_params) w.parameters = {c.crossing_params->first, c.crossing_params->second};
  if (c.verdict == Validity::Inconclusive) w.pieces = {c.unseparated->first, c.unseparated->second};
  if (c.intersection && c.crossing_params) {
    prob.location = "the patch passes through itself " +
                    (c.bracketed ? "near " + point_text(*c.intersection) +
                                       ": a common point is proven (Krawczyk test, exact) within "
                                       "2^-24 of " +
                                       approx_param_text(c.crossing_params->first) + " and " +
                                       approx_param_text(c.crossing_params->second)
                                 : "at " + point_text(*c.intersection) + " (exactly " +
                                       exact_text(*c.intersection) + ", at " +
                                       param_text(c.crossing_params->first) + " and " +
                                       param_text(c.crossing_params->second) + ")");
  } else if (c.intersection) {
    prob.location = "the patch passes through itself at " + exact_text(*c.intersection) +
                    ", in its parts over " + triangle_text(c.unseparated->first) + " and " +
                    triangle_text(c.unseparated->second);
  } else if (c.unseparated->first == c.unseparated->second) {
    prob.location = "its part over " + triangle_text(c.unseparated->first) +
                    " was not proven injective at depth " + std::to_string(depth);
  } else {
    const ParamPoint centre =
        map_to(c.unseparated->first, ParamPoint{rational(1, 3), rational(1, 3)});
    prob.location = "its parts over " + triangle_text(c.unseparated->first) + " and " +
                    triangle_text(c.unseparated->second) + " could not be separated at depth " +
                    std::to_string(depth) + ", near " + point_text(evaluate(p, centre));
  }
  return prob;
}

void check_degeneracy(const BezierTriangle& p, const BezierTriangle& q, std::size_t i,
                      std::size_t j, const SharedBoundary& s, int depth,
                      std::vector<InputProblem>& out) {
  for (const auto& [ep, eq] : s.edges) {
    const EdgeDegeneracy d = check_edge_degeneracy(p, ep, q, eq, depth);
    if (d.verdict == Validity::Valid) continue;
    InputProblem prob{InputCheck::Degeneracy, d.verdict, {i, j}, "", {}};
    const std::string way = d.same_direction ? " (both run the edge the same way)" : "";
    if (d.at) {
      prob.location =
          std::string(d.same_direction ? "normals the same direction" : "normals opposite") +
          " (zero angle) on their shared edge at t = " + d.at->get_str() + " along patch " +
          std::to_string(i) + "'s edge " + std::to_string(ep) + way;
    } else {
      prob.location = "a zero angle along their shared edge not excluded at depth " +
                      std::to_string(depth) + way;
    }
    out.push_back(prob);
  }
  for (const auto& [cp, cq] : s.corners) {
    bool on_shared_edge = false;  // already covered by the edge check
    for (const auto& [ep, eq] : s.edges)
      on_shared_edge = on_shared_edge || cp == ep || cp == (ep + 1) % 3;
    if (!on_shared_edge && zero_angle_at_corner(p, cp, q, cq)) {
      // A copy: corners() returns its array by value.
      const Vec3 corner = p.corners()[static_cast<std::size_t>(cp)];
      const ParamTriangle unit = unit_param_triangle();
      out.push_back(InputProblem{
          InputCheck::Degeneracy,
          Validity::Invalid,
          {i, j},
          "zero angle at their shared corner " + point_text(corner) +
              ": one tangent plane, and the patches leave the corner in a common direction",
          ProblemWitness{corner,
                         true,
                         {unit[static_cast<std::size_t>(cp)], unit[static_cast<std::size_t>(cq)]},
                         {}}});
    }
  }
}

}  // namespace

const char* to_string(InputCheck c) {
  switch (c) {
    case InputCheck::Irregularity:
      return "irregular";
    case InputCheck::Intersection:
      return "intersection";
    case InputCheck::Degeneracy:
      return "degenerate";
  }
  return "?";
}

Validation validate_patches(const std::vector<BezierTriangle>& patches, const PatchMesh& mesh,
                            const ValidationOptions& options) {
  Validation out;
  std::vector<std::optional<InputProblem>> regularity(patches.size());
  parallel_for(patches.size(), options.threads, nullptr, [&](std::size_t i) {
    regularity[i] = regularity_problem(patches[i], i, options.max_depth);
  });
  for (const auto& prob : regularity)
    if (prob) out.problems.push_back(*prob);
  // Each regular patch against itself (self_check.h); an irregular one is already an error.
  std::vector<std::optional<InputProblem>> self(patches.size());
  parallel_for(patches.size(), options.threads, nullptr, [&](std::size_t i) {
    if (regularity[i]) return;
    const PairCheck c = check_self(patches[i], PairCheckOptions{options.max_depth, 20000});
    if (c.verdict != Validity::Valid)
      self[i] = self_intersection_problem(c, patches[i], i, options.max_depth);
  });
  for (const auto& prob : self)
    if (prob) out.problems.push_back(*prob);
  out.patches_self_checked = patches.size() - static_cast<std::size_t>(std::count_if(
                                                  regularity.begin(), regularity.end(),
                                                  [](const auto& r) { return r.has_value(); }));
  std::vector<Box> boxes;
  for (const BezierTriangle& t : patches) boxes.push_back(box_of(t));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (const auto& [i, j] : candidate_pairs(boxes)) {
    // Near a zero of N no certificate holds, and the irregularity is already an error.
    if (regularity[i] || regularity[j])
      ++out.pairs_skipped;
    else
      pairs.emplace_back(i, j);
  }
  out.pairs_checked = pairs.size();
  // Each pair's problems in its own slot, merged in pair order: the report does not depend
  // on the number of threads.
  std::vector<std::vector<InputProblem>> found(pairs.size());
  parallel_for(pairs.size(), options.threads, options.progress, [&](std::size_t k) {
    const auto [i, j] = pairs[k];
    const SharedBoundary s = shared_boundary(mesh, i, j);
    const PairCheck c =
        check_pair(patches[i], patches[j], s, PairCheckOptions{options.max_depth, 20000});
    if (c.verdict != Validity::Valid)
      found[k].push_back(
          intersection_problem(c, patches[i], patches[j], s, i, j, options.max_depth));
    check_degeneracy(patches[i], patches[j], i, j, s, options.max_depth, found[k]);
  });
  for (const auto& f : found) out.problems.insert(out.problems.end(), f.begin(), f.end());
  for (const InputProblem& p : out.problems) {
    if (p.verdict == Validity::Invalid) out.verdict = Validity::Invalid;
    if (p.verdict == Validity::Inconclusive && out.verdict == Validity::Valid)
      out.verdict = Validity::Inconclusive;
  }
  return out;
}

}  // namespace bzg
