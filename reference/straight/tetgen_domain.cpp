// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/straight/tetgen_domain.h"

#include <tetgen.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>

namespace bzg {

namespace {

std::string text(const Vec3& p) {
  std::ostringstream os;
  os << '(' << p.x.get_d() << ", " << p.y.get_d() << ", " << p.z.get_d() << ')';
  return os.str();
}

Scalar volume6(const StraightTet& t) { return det(t[1] - t[0], t[2] - t[0], t[3] - t[0]); }

// The exact points TetGen gets, in order, and their indices.
struct Points {
  std::vector<Vec3> exact;
  std::map<Vec3, int, Vec3LexLess> index;
  int add(const Vec3& p) {
    auto [it, fresh] = index.emplace(p, static_cast<int>(exact.size()));
    if (fresh) exact.push_back(p);
    return it->second;
  }
};

std::array<Vec3, 8> box_corners(const BoundingBox& b) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] = Vec3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
  return c;
}

// The box's six faces as corner indices into box_corners.
constexpr int kBoxFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};

void set_polygon(tetgenio::facet& f, const std::vector<int>& vertices) {
  f.numberofpolygons = 1;
  f.polygonlist = new tetgenio::polygon[1];
  f.numberofholes = 0;
  f.holelist = nullptr;
  tetgenio::polygon& p = f.polygonlist[0];
  p.numberofvertices = static_cast<int>(vertices.size());
  p.vertexlist = new int[vertices.size()];
  for (std::size_t i = 0; i < vertices.size(); ++i) p.vertexlist[i] = vertices[i];
}

// Which box face (0..5) a point lies on: axis 2a + (max side), or -1.
bool on_box_face(const Vec3& p, const BoundingBox& b, int face) {
  const int axis = face / 2;
  const bool high = face % 2 == 1;
  const Scalar& v = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
  const Scalar& side = axis == 0 ? (high ? b.max.x : b.min.x) : axis == 1 ? (high ? b.max.y : b.min.y) : (high ? b.max.z : b.min.z);
  return v == side;
}

// Twice the area of a triangle on box face `face`, projected on the face's plane.
Scalar area2_on_face(const std::array<Vec3, 3>& t, int face) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  const int axis = face / 2;
  const Scalar& a = axis == 0 ? n.x : axis == 1 ? n.y : n.z;
  return abs(a);
}

}  // namespace

BoundingBox enlarged_box(const BoundingBox& b, double fraction) {
  const Vec3 d = b.max - b.min;
  const double diagonal = std::sqrt(d.x.get_d() * d.x.get_d() + d.y.get_d() * d.y.get_d() + d.z.get_d() * d.z.get_d());
  Scalar margin(fraction * (diagonal > 0 ? diagonal : 1.0));
  if (margin <= 0) margin = 1;
  const Vec3 m(margin, margin, margin);
  return {b.min - m, b.max + m};
}

std::vector<std::string> check_straight_domain(const std::vector<StraightTet>& tets, const FacetSet& free,
                                               const std::optional<BoundingBox>& box) {
  std::vector<std::string> problems;
  std::map<FacetKey, std::vector<std::array<Vec3, 3>>, FacetKeyLess> facets;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (const Scalar v = volume6(tets[t]); v <= 0)
      problems.push_back("tetrahedron " + std::to_string(t) + " at " + text(tets[t][0]) + " has " +
                         (v == 0 ? "zero" : "negative") + " volume with the exact coordinates");
    for (int m = 0; m < 4; ++m) {
      const auto f = outward_facet(tets[t], m);
      facets[facet_key(f)].push_back(f);
    }
  }
  std::array<Scalar, 6> covered{};
  std::size_t free_found = 0;
  for (const auto& [key, list] : facets) {
    if (list.size() > 2) problems.push_back("a facet at " + text(key[0]) + " is shared by more than two tetrahedra");
    if (list.size() != 1) {
      if (free.count(key)) problems.push_back("free facet at " + text(key[0]) + " lies inside the straight part");
      continue;
    }
    if (free.count(key)) {
      ++free_found;
      continue;
    }
    int face = -1;
    for (int f = 0; box && f < 6 && face < 0; ++f)
      if (on_box_face(key[0], *box, f) && on_box_face(key[1], *box, f) && on_box_face(key[2], *box, f)) face = f;
    if (face < 0) problems.push_back("the straight part has a boundary facet at " + text(key[0]) + ", " + text(key[1]) +
                                     ", " + text(key[2]) + " that is neither a free facet of the layer nor on the box");
    else covered[static_cast<std::size_t>(face)] += area2_on_face(list.front(), face);
  }
  if (free_found != free.size())
    problems.push_back(std::to_string(free.size() - free_found) + " free facets of the layer are not facets of the straight part");
  if (!box) return problems;
  const Vec3 d = box->max - box->min;
  const std::array<Scalar, 3> face_area2{2 * d.y * d.z, 2 * d.x * d.z, 2 * d.x * d.y};
  for (std::size_t f = 0; f < 6; ++f)
    if (covered[f] != face_area2[f / 2]) problems.push_back("box face " + std::to_string(f) + " is not covered exactly");
  return problems;
}

StraightDomain tetrahedralize_domain(const FreeBoundary& free, const std::optional<BoundingBox>& box,
                                     const std::vector<Vec3>& hole_points, const std::string& switches) {
  StraightDomain out;
  Points points;
  std::vector<std::array<int, 3>> triangles;
  for (const FreeFacet& f : free.facets) triangles.push_back({points.add(f.corners[0]), points.add(f.corners[1]), points.add(f.corners[2])});
  std::array<int, 8> box_index{};
  if (box) {
    const auto corners = box_corners(*box);
    for (std::size_t i = 0; i < 8; ++i) box_index[i] = points.add(corners[i]);
  }
  const std::size_t box_facets = box ? 6 : 0;
  // Distinct exact points must stay distinct in double, or TetGen would see one point.
  std::map<std::array<double, 3>, std::size_t> rounded;
  for (std::size_t i = 0; i < points.exact.size(); ++i) {
    const Vec3& p = points.exact[i];
    if (!rounded.emplace(std::array<double, 3>{nearest_double(p.x), nearest_double(p.y), nearest_double(p.z)}, i).second)
      out.problems.push_back("two corners round to the same double point " + text(p));
  }
  if (!out.ok()) return out;
  tetgenio in, result;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.exact.size());
  in.pointlist = new REAL[3 * points.exact.size()];
  for (std::size_t i = 0; i < points.exact.size(); ++i) {
    in.pointlist[3 * i] = nearest_double(points.exact[i].x);
    in.pointlist[3 * i + 1] = nearest_double(points.exact[i].y);
    in.pointlist[3 * i + 2] = nearest_double(points.exact[i].z);
  }
  in.numberoffacets = static_cast<int>(triangles.size() + box_facets);
  in.facetlist = new tetgenio::facet[triangles.size() + box_facets];
  for (std::size_t t = 0; t < triangles.size(); ++t)
    set_polygon(in.facetlist[t], {triangles[t][0], triangles[t][1], triangles[t][2]});
  for (int f = 0; f < static_cast<int>(box_facets); ++f) {
    std::vector<int> quad;
    for (int c : kBoxFaces[f]) quad.push_back(box_index[static_cast<std::size_t>(c)]);
    set_polygon(in.facetlist[triangles.size() + static_cast<std::size_t>(f)], quad);
  }
  in.numberofholes = static_cast<int>(hole_points.size());
  in.holelist = new REAL[3 * hole_points.size()];
  for (std::size_t h = 0; h < hole_points.size(); ++h) {
    in.holelist[3 * h] = hole_points[h].x.get_d();
    in.holelist[3 * h + 1] = hole_points[h].y.get_d();
    in.holelist[3 * h + 2] = hole_points[h].z.get_d();
  }
  if (const char* dump = std::getenv("BZG_DUMP_PLC")) {
    std::vector<char> name(dump, dump + std::strlen(dump) + 1);
    in.save_nodes(name.data());
    in.save_poly(name.data());
  }
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  try {
    tetrahedralize(sw.data(), &in, &result);
  } catch (...) {
    out.problems.push_back("TetGen failed on the piecewise linear complex of the layer's free boundary and the box (" +
                           std::to_string(triangles.size()) + " free facets); tetgen -d on it names intersecting facets");
    return out;
  }
  // Output points are mapped back by their doubles, which TetGen copies from the input: it
  // renumbers points when it drops unused ones (an interior-only domain drops the outer shell).
  std::vector<Vec3> exact;
  for (int i = 0; i < result.numberofpoints; ++i) {
    const std::array<double, 3> x{result.pointlist[3 * i], result.pointlist[3 * i + 1], result.pointlist[3 * i + 2]};
    const auto it = rounded.find(x);
    if (it != rounded.end()) {
      exact.push_back(points.exact[it->second]);
      continue;
    }
    exact.emplace_back(Scalar(x[0]), Scalar(x[1]), Scalar(x[2]));
    ++out.steiner_points;
  }
  for (int t = 0; t < result.numberoftetrahedra; ++t) {
    StraightTet tet;
    for (int k = 0; k < 4; ++k)
      tet[static_cast<std::size_t>(k)] = exact[static_cast<std::size_t>(result.tetrahedronlist[4 * t + k] - result.firstnumber)];
    // TetGen's corner order has det(b - a, c - a, d - a) > 0, ours; checked exactly below.
    out.tets.push_back(std::move(tet));
  }
  return out;
}

}  // namespace bzg
