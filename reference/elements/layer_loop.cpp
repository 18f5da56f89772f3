// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/layer_loop.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "reference/elements/box_pairs.h"
#include "reference/elements/input_edge_ends.h"
#include "reference/elements/tet_contact.h"
#include "reference/elements/tet_disjoint.h"
#include "reference/patches/refinement.h"

namespace bzg {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Adds the time of one stage to its column of Table 1.
class StageTimer {
 public:
  explicit StageTimer(double& column) : column_(column), start_(Clock::now()) {}
  ~StageTimer() { column_ += seconds_since(start_); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& column_;
  Clock::time_point start_;
};

// What an edge's elements depend on: its incident triangles and, for a boundary edge, every
// triangle at its endpoints and at its input edge's ends (Algorithm 4's angles,
// endpoint_constraints and max_tan2). Equal keys in two
// rounds mean the same fan, so its elements are kept (update(q) does not queue it).
struct EdgeKey {
  std::vector<std::pair<TriangleKey, int>> uses;
  std::vector<TriangleKey> star;
  friend bool operator<(const EdgeKey& a, const EdgeKey& b) {
    if (a.uses < b.uses) return true;
    if (b.uses < a.uses) return false;
    return a.star < b.star;
  }
};

EdgeKey edge_key(const PatchMesh& mesh, std::size_t e, const std::vector<TriangleKey>& keys,
                 const std::vector<std::vector<std::size_t>>& at_vertex, const Refinement& refinement) {
  EdgeKey k;
  const MeshEdge& edge = mesh.edges[e];
  for (const EdgeUse& u : edge.uses) k.uses.emplace_back(keys[u.patch], u.local_edge);
  std::sort(k.uses.begin(), k.uses.end());
  if (edge.kind() == EdgeKind::Boundary) {
    for (std::size_t v : edge.vertices)
      for (std::size_t t : at_vertex[v]) k.star.push_back(keys[t]);
    // max_tan2: other input patches' triangles at the input edge's ends, and the end
    // sub-edge's own triangle when there are any (input_end_bound).
    const std::size_t parent = refinement.parent[edge.uses.front().patch];
    for (const EdgeEnd& x : refinement.input_ends[e]) {
      bool others = false;
      for (std::size_t t : at_vertex[x.vertex])
        if (refinement.parent[t] != parent) {
          k.star.push_back(keys[t]);
          others = true;
        }
      if (others) k.star.push_back(keys[mesh.edges[x.edge].uses.front().patch]);
    }
    std::sort(k.star.begin(), k.star.end());
    k.star.erase(std::unique(k.star.begin(), k.star.end()), k.star.end());
  }
  return k;
}

std::vector<std::vector<std::size_t>> triangles_at_vertices(const PatchMesh& mesh) {
  std::vector<std::vector<std::size_t>> at(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.patch_vertices.size(); ++t)
    for (std::size_t v : mesh.patch_vertices[t]) at[v].push_back(t);
  return at;
}

// Linear versions as keys, corners in storage order (the loop's elements keep theirs).
struct TetLess {
  bool operator()(const StraightTet& a, const StraightTet& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                        [](const Vec3& x, const Vec3& y) { return lex_less(x, y); });
  }
};
struct TetPairLess {
  bool operator()(const std::pair<StraightTet, StraightTet>& a, const std::pair<StraightTet, StraightTet>& b) const {
    const TetLess less;
    if (less(a.first, b.first)) return true;
    if (less(b.first, a.first)) return false;
    return less(a.second, b.second);
  }
};

// One round's view of the refined patch mesh.
struct RoundMesh {
  std::vector<BezierTriangle> nets;
  std::vector<TriangleKey> keys;
  Refinement refinement;  // input patches and input_edge_ends
  std::vector<EdgeKey> edge_keys;
};

RoundMesh round_mesh(const RefinablePatchMesh& rmesh) {
  RoundMesh r;
  for (const SubPatch& s : rmesh.triangles()) {
    r.nets.push_back(s.net);
    r.keys.push_back(key_of(s));
  }
  const PatchMesh& mesh = rmesh.mesh();
  const auto at_vertex = triangles_at_vertices(mesh);
  r.refinement = refinement_of(rmesh);
  for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    r.edge_keys.push_back(edge_key(mesh, e, r.keys, at_vertex, r.refinement));
  return r;
}

// The loop's memory across rounds: face elements by triangle, edge elements by fan.
struct LoopState {
  LoopState(const std::vector<BezierTriangle>& patches, const FaceElementOptions& o, const LoopLimits& l)
      : rmesh(patches), options(o), limits(l) {}
  RefinablePatchMesh rmesh;
  FaceElementOptions options;
  LoopLimits limits;
  std::map<TriangleKey, std::optional<FacePair>> faces;
  std::map<EdgeKey, std::vector<EdgeElement>> covered;
  std::map<std::size_t, SubdivisionCause> marked;  // this round's triangles to subdivide
  // The last disjointness pass: the linear versions it saw and the pairs it found overlapping.
  // A pair of linear versions both seen then and not found overlapping needs no new test.
  std::set<StraightTet, TetLess> tested;
  std::set<std::pair<StraightTet, StraightTet>, TetPairLess> overlapping;
  bool timed_out = false;  // the time limit ran out inside a disjointness pass
  std::vector<UncoveredEdge> uncovered;            // this round's reasons
  LoopStats stats;
  LoopProgress progress;
  Clock::time_point start = Clock::now();
  Clock::time_point last_report = Clock::now();
};

bool out_of_time(const LoopState& s) {
  return s.limits.time_limit && Clock::now() - s.start >= *s.limits.time_limit;
}

void report(LoopState& s, const ProgressCallback& callback, std::chrono::duration<double> interval, bool force) {
  s.progress.seconds = seconds_since(s.start);
  if (!callback || (!force && Clock::now() - s.last_report < interval)) return;
  s.last_report = Clock::now();
  callback(s.progress);
}

// "for each T_i do for both sides construct a face element", cached per triangle.
const std::optional<FacePair>& faces_of(LoopState& s, const RoundMesh& r, std::size_t t) {
  auto it = s.faces.find(r.keys[t]);
  if (it != s.faces.end()) return it->second;
  StageTimer timer(s.stats.seconds_guard);
  const SubPatch& sub = s.rmesh.triangles()[t];
  return s.faces.emplace(r.keys[t], face_pair(sub.parent, sub.domain, sub.net, s.options)).first->second;
}

void mark(LoopState& s, std::size_t t, SubdivisionCause cause) { s.marked.emplace(t, cause); }

// Face and edge elements built so far (both sides of every strongly guardable triangle).
std::size_t standing_elements(const LoopState& s) {
  std::size_t n = 0;
  for (const auto& [key, f] : s.faces) n += f ? 2 : 0;
  for (const auto& [key, els] : s.covered) n += els.size();
  return n;
}

// The incident triangle with the tallest face element (Sec. 5.3), ties to the first.
std::size_t tallest(LoopState& s, const RoundMesh& r, const std::vector<std::size_t>& triangles) {
  std::size_t best = triangles.front();
  Scalar best_height = -1;
  for (std::size_t t : triangles) {
    const FacePair& f = *faces_of(s, r, t);
    const Scalar h = std::max(squared_height(f.positive), squared_height(f.negative));
    if (h > best_height) {
      best_height = h;
      best = t;
    }
  }
  return best;
}

// One popped edge (the body of Algorithm 1's while loop up to the disjointness pass).
void process_edge(LoopState& s, const RoundMesh& r, std::size_t e) {
  const MeshEdge& edge = s.rmesh.mesh().edges[e];
  std::vector<std::size_t> incident;
  for (const EdgeUse& u : edge.uses) incident.push_back(u.patch);
  // update(q) would have removed e from the queue when an incident triangle was subdivided.
  for (std::size_t t : incident)
    if (s.marked.count(t)) return;
  ++s.stats.edges_popped;
  // "if any T_i is not strongly guardable then subdivide T_i"
  bool guardable = true;
  for (std::size_t t : incident)
    if (!faces_of(s, r, t)) {
      guardable = false;
      if (s.limits.subdivide) mark(s, t, SubdivisionCause::NotStronglyGuardable);
      s.uncovered.push_back({e, "triangle " + std::to_string(t) + " is not strongly guardable"});
    }
  if (!guardable) return;
  const FaceLookup lookup = [&](std::size_t t, Side side) -> const FaceElement& {
    return faces_of(s, r, t)->on(side);
  };
  SectorCover c;
  {
    StageTimer timer(s.stats.seconds_edges);
    c = cover_edge(r.nets, s.rmesh.mesh(), e, lookup, s.options, &r.refinement);
  }
  // "if e is not coverable then subdivide the T_i with tallest face element"
  if (!c.covered()) {
    if (s.limits.subdivide) mark(s, tallest(s, r, incident), SubdivisionCause::Uncoverable);
    s.uncovered.push_back({e, c.uncoverable});
    return;
  }
  // "construct edge elements for e"
  s.covered[r.edge_keys[e]] = std::move(c.elements);
}

// Keeps the elements of fans that still exist; the rest were "deleted" with their triangles.
void drop_stale(LoopState& s, const RoundMesh& r) {
  std::set<EdgeKey> live(r.edge_keys.begin(), r.edge_keys.end());
  std::erase_if(s.covered, [&](const auto& kv) { return !live.count(kv.first); });
  std::set<TriangleKey> tris(r.keys.begin(), r.keys.end());
  std::erase_if(s.faces, [&](const auto& kv) { return !tris.count(kv.first); });
}

// The layer as it stands: face elements of the triangles that have them (Positive, Negative),
// then the edge elements of every covered edge in edge order, with this round's edge index.
CurvedLayer assemble(LoopState& s, const RoundMesh& r, std::vector<std::size_t>& owner) {
  CurvedLayer layer;
  owner.clear();
  for (std::size_t t = 0; t < r.keys.size(); ++t) {
    const auto& f = faces_of(s, r, t);
    if (!f) {
      layer.not_strongly_guardable.push_back(t);
      continue;
    }
    layer.face_elements.push_back(f->positive);
    layer.face_elements.push_back(f->negative);
    owner.push_back(t);
    owner.push_back(t);
  }
  for (std::size_t e = 0; e < r.edge_keys.size(); ++e) {
    auto it = s.covered.find(r.edge_keys[e]);
    if (it == s.covered.end()) continue;
    for (EdgeElement el : it->second) {
      el.edge = e;
      layer.edge_elements.push_back(std::move(el));
    }
  }
  layer.uncovered = s.uncovered;
  return layer;
}

// The triangles whose face elements are involved in an element's fan: its own triangle for a
// face element, the incident triangles for an edge element.
std::vector<std::size_t> involved(const LoopState& s, const CurvedLayer& layer, const std::vector<std::size_t>& owner,
                                  std::size_t element) {
  if (element < layer.face_elements.size()) return {owner[element]};
  const EdgeElement& el = layer.edge_elements[element - layer.face_elements.size()];
  std::vector<std::size_t> out;
  for (const EdgeUse& u : s.rmesh.mesh().edges[el.edge].uses) out.push_back(u.patch);
  return out;
}

// Algorithm 1's disjointness pass over the whole layer (stricter than "non-adjacent edges":
// every pair of elements, Sec. 4.6's rule); marks the tallest involved triangle per pair.
std::vector<ElementOverlap> disjointness_pass(LoopState& s, const RoundMesh& r, const CurvedLayer& layer,
                                              const std::vector<std::size_t>& owner) {
  StageTimer timer(s.stats.seconds_itest);
  ++s.stats.disjointness_passes;
  std::vector<StraightTet> tets;
  for (const FaceElement& f : layer.face_elements) tets.push_back(linear_version(f.net));
  for (const EdgeElement& e : layer.edge_elements) tets.push_back(linear_version(e.net));
  std::vector<BoundingBox> boxes;
  std::vector<bool> seen;
  for (const StraightTet& t : tets) {
    boxes.push_back(tet_box(t));
    seen.push_back(s.tested.count(t) > 0);
  }
  std::vector<ElementOverlap> out;
  std::set<std::pair<StraightTet, StraightTet>, TetPairLess> found;
  constexpr std::size_t kClockEvery = 256;  // pairs between looks at the time limit
  std::size_t tested = 0;
  for (const auto& [i, j] : touching_box_pairs(boxes)) {
    if (++tested % kClockEvery == 0 && out_of_time(s)) {
      s.timed_out = true;
      break;
    }
    if (seen[i] && seen[j] && !s.overlapping.count({tets[i], tets[j]})) continue;  // unchanged, apart then
    if (tet_contact(tets[i], tets[j]) != TetContact::Overlap) continue;
    found.insert({tets[i], tets[j]});
    out.push_back({i, j});
    if (!s.limits.subdivide) continue;
    std::vector<std::size_t> tris = involved(s, layer, owner, i);
    const auto more = involved(s, layer, owner, j);
    tris.insert(tris.end(), more.begin(), more.end());
    mark(s, tallest(s, r, tris), SubdivisionCause::Overlap);
  }
  s.tested = std::set<StraightTet, TetLess>(tets.begin(), tets.end());
  s.overlapping = std::move(found);
  s.progress.overlapping_pairs = out.size();
  return out;
}

LayerResult finish(LoopState& s, const RoundMesh& r, LoopOutcome outcome, CurvedLayer layer,
                   std::vector<ElementOverlap> overlaps) {
  LayerResult out;
  out.outcome = outcome;
  out.triangles = s.rmesh.triangles();
  out.mesh = s.rmesh.mesh();
  out.layer = std::move(layer);
  out.overlaps = std::move(overlaps);
  s.stats.triangles_out = r.keys.size();
  s.stats.red_splits = s.rmesh.red_splits();
  out.stats = s.stats;
  s.progress.seconds = seconds_since(s.start);
  out.last = s.progress;
  return out;
}

}  // namespace

const char* to_string(SubdivisionCause c) {
  switch (c) {
    case SubdivisionCause::NotStronglyGuardable: return "not strongly guardable";
    case SubdivisionCause::Uncoverable: return "uncoverable";
    case SubdivisionCause::Overlap: return "overlap";
  }
  return "?";
}

const char* to_string(LoopOutcome o) {
  switch (o) {
    case LoopOutcome::Complete: return "complete";
    case LoopOutcome::Incomplete: return "incomplete";
    case LoopOutcome::TriangleLimit: return "triangle limit";
    case LoopOutcome::TimeLimit: return "time limit";
  }
  return "?";
}

Scalar squared_height(const FaceElement& f) {
  const int n = f.net.degree();
  const Vec3& c0 = f.net.at(0, 0, 0);
  const Vec3 normal = cross(f.net.at(n, 0, 0) - c0, f.net.at(0, n, 0) - c0);
  const Scalar h = dot(f.net.at(0, 0, n) - c0, normal);
  return h * h / dot(normal, normal);
}

LayerResult curved_layer_loop(const std::vector<BezierTriangle>& patches, const FaceElementOptions& options,
                              const LoopLimits& limits, const ProgressCallback& progress,
                              std::chrono::duration<double> progress_interval) {
  LoopState s(patches, options, limits);
  s.stats.triangles_in = patches.size();
  for (;;) {
    ++s.stats.rounds;
    const RoundMesh r = round_mesh(s.rmesh);
    drop_stale(s, r);
    s.marked.clear();
    s.uncovered.clear();
    std::vector<std::size_t> queue;  // update(q): the edges whose fans are new
    for (std::size_t e = 0; e < r.edge_keys.size(); ++e)
      if (!s.covered.count(r.edge_keys[e])) queue.push_back(e);
    s.progress.round = s.stats.rounds;
    s.progress.triangles = r.keys.size();
    for (std::size_t i = 0; i < queue.size(); ++i) {
      s.progress.queue = queue.size() - i;
      if (out_of_time(s)) return finish(s, r, LoopOutcome::TimeLimit, {}, {});
      if (Clock::now() - s.last_report >= progress_interval) s.progress.elements = standing_elements(s);
      report(s, progress, progress_interval, false);
      process_edge(s, r, queue[i]);
    }
    s.progress.queue = 0;
    std::vector<ElementOverlap> overlaps;
    std::vector<std::size_t> owner;
    CurvedLayer layer = assemble(s, r, owner);
    s.progress.elements = layer.face_elements.size() + layer.edge_elements.size();
    if (s.marked.empty()) {
      // "if q is empty then for each pair of non-adjacent edges ..." (Sec. 4.6)
      if (out_of_time(s)) return finish(s, r, LoopOutcome::TimeLimit, std::move(layer), {});
      overlaps = disjointness_pass(s, r, layer, owner);
      if (s.timed_out) return finish(s, r, LoopOutcome::TimeLimit, {}, {});
      report(s, progress, progress_interval, false);
      if (s.marked.empty()) {
        const bool whole = overlaps.empty() && layer.uncovered.empty() && layer.not_strongly_guardable.empty();
        return finish(s, r, whole ? LoopOutcome::Complete : LoopOutcome::Incomplete, std::move(layer),
                      std::move(overlaps));
      }
    }
    std::vector<std::size_t> split;
    for (const auto& [t, cause] : s.marked) {
      split.push_back(t);
      ++s.stats.subdivisions[static_cast<std::size_t>(cause)];
    }
    if (out_of_time(s)) return finish(s, r, LoopOutcome::TimeLimit, {}, {});
    {
      StageTimer timer(s.stats.seconds_subdiv);
      s.rmesh.subdivide(split);
    }
    s.progress.triangles = s.rmesh.triangles().size();
    if (limits.max_triangles && s.rmesh.triangles().size() > *limits.max_triangles) {
      const RoundMesh now = round_mesh(s.rmesh);
      s.progress.triangles = now.keys.size();
      return finish(s, now, LoopOutcome::TriangleLimit, {}, {});
    }
  }
}

}  // namespace bzg
