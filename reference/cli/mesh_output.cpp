// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_output.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "certify/io/msh_writer.h"
#include "certify/io/vtu_writer.h"
#include "reference/cli/layer_output.h"
#include "reference/elements/lagrange_nodes.h"

namespace bzg {

namespace {

// The .msh group of a layer element by kind (the names `bzg render` reads).
std::string kind_group(const FaceElement& f) { return f.side == Side::Positive ? "Face +n" : "Face -n"; }
std::string kind_group(const EdgeElement& e) {
  return e.kind == ElementKind::InnerEdge ? "InnerEdge"
                                          : e.role == EdgeElementRole::Auxiliary ? "BoundaryEdge auxiliary" : "BoundaryEdge";
}

}  // namespace

ExactMesh exact_volume_mesh(const VolumeMesh& m, int degree) {
  ExactMesh out = exact_layer(m.mesh_layer, degree);
  std::size_t tag = out.elements.size() + 1;
  for (const BezierTet& h : m.straight.nets) {
    ExactElement e{tag++, to_string(ElementKind::Straight), {}};
    for (const Vec3& p : h.points()) e.points.push_back(RawPoint{p.x, p.y, p.z});
    out.elements.push_back(std::move(e));
  }
  return out;
}

void write_volume_msh(const std::string& path, const VolumeMesh& m, int degree) {
  const auto lattice = gmsh_tetrahedron_lattice(degree);
  std::vector<MshNodes> elements;
  // One entity per (kind, patch); physical groups gather them by kind and by patch.
  std::map<std::pair<std::string, long long>, std::size_t> entity;
  std::vector<MshGroup> groups;
  std::map<std::string, std::vector<std::size_t>> by_kind;
  std::map<long long, std::vector<std::size_t>> by_patch;
  const auto add = [&](const BezierTet& net, const std::string& kind, long long patch) {
    auto [it, fresh] = entity.emplace(std::pair{kind, patch}, groups.size());
    if (fresh) {
      groups.push_back({"", {}});
      by_kind[kind].push_back(it->second);
      if (patch >= 0) by_patch[patch].push_back(it->second);
    }
    groups[it->second].elements.push_back(elements.size());
    elements.push_back(rounded(lagrange_nodes(net, lattice)));
  };
  for (const FaceElement& f : m.mesh_layer.face_elements) add(f.net, kind_group(f), static_cast<long long>(f.patch));
  for (const EdgeElement& e : m.mesh_layer.edge_elements) add(e.net, kind_group(e), -1);
  for (const BezierTet& h : m.straight.nets) add(h, "Straight", -1);
  std::vector<MshPhysical> physicals;
  for (const auto& [kind, list] : by_kind) physicals.push_back({kind, list});
  for (const auto& [patch, list] : by_patch) physicals.push_back({"Patch " + std::to_string(patch), list});
  write_msh_tetrahedra(path, degree, elements, groups, physicals);
}

const std::vector<std::string>& vtu_kind_names() {
  static const std::vector<std::string> names{"Face +n", "Face -n", "InnerEdge", "BoundaryEdge", "BoundaryEdge auxiliary",
                                              "Straight"};
  return names;
}

void write_volume_vtu(const std::string& path, const VolumeMesh& m, int degree) {
  std::vector<VtuCell> cells;
  const auto code = [](const std::string& name) {
    const auto& names = vtu_kind_names();
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const auto add = [&](const BezierTet& net, const std::string& kind, long long patch) {
    cells.push_back(VtuCell{rounded(net.points()), code(kind), patch});
  };
  for (const FaceElement& f : m.mesh_layer.face_elements) add(f.net, kind_group(f), static_cast<long long>(f.patch));
  for (const EdgeElement& e : m.mesh_layer.edge_elements) add(e.net, kind_group(e), -1);
  for (const BezierTet& h : m.straight.nets) add(h, "Straight", -1);
  write_vtu_bezier_tetrahedra(path, degree, cells, vtu_kind_names());
}

MeshPaths mesh_paths(const std::string& prefix) {
  return {prefix + ".bzg", prefix + ".msh", prefix + ".vtu", prefix + ".report.json"};
}

void remove_files(const std::vector<std::string>& paths) {
  std::error_code ignored;
  for (const std::string& p : paths) std::filesystem::remove(p, ignored);
}

}  // namespace bzg
