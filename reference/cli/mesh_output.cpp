// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_output.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "certify/io/msh_writer.h"
#include "certify/io/vtu_writer.h"
#include "reference/cli/layer_output.h"
#include "reference/elements/lagrange_nodes.h"
#include "reference/validate/parallel.h"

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

namespace {

// Every element of the mesh in tag order, with its .msh group name and input patch (-1 off
// the patches).
struct TaggedNet {
  const BezierTet* net = nullptr;
  std::string kind;
  long long patch = -1;
};

std::vector<TaggedNet> tagged_nets(const VolumeMesh& m) {
  std::vector<TaggedNet> out;
  for (const FaceElement& f : m.mesh_layer.face_elements)
    out.push_back({&f.net, kind_group(f), static_cast<long long>(f.patch)});
  for (const EdgeElement& e : m.mesh_layer.edge_elements) out.push_back({&e.net, kind_group(e), -1});
  for (const BezierTet& h : m.straight.nets) out.push_back({&h, "Straight", -1});
  return out;
}

}  // namespace

void write_volume_msh(const std::string& path, const VolumeMesh& m, int degree, unsigned threads) {
  const auto lattice = gmsh_tetrahedron_lattice(degree);
  const std::vector<TaggedNet> nets = tagged_nets(m);
  // The nodes of each element are independent: computed on `threads`, each in its own slot.
  std::vector<MshNodes> elements(nets.size());
  parallel_for(nets.size(), threads, {},
               [&](std::size_t i) { elements[i] = rounded_lagrange_nodes(*nets[i].net, lattice); });
  // One entity per (kind, patch); physical groups gather them by kind and by patch.
  std::map<std::pair<std::string, long long>, std::size_t> entity;
  std::vector<MshGroup> groups;
  std::map<std::string, std::vector<std::size_t>> by_kind;
  std::map<long long, std::vector<std::size_t>> by_patch;
  for (std::size_t i = 0; i < nets.size(); ++i) {
    auto [it, fresh] = entity.emplace(std::pair{nets[i].kind, nets[i].patch}, groups.size());
    if (fresh) {
      groups.push_back({"", {}});
      by_kind[nets[i].kind].push_back(it->second);
      if (nets[i].patch >= 0) by_patch[nets[i].patch].push_back(it->second);
    }
    groups[it->second].elements.push_back(i);
  }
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

void write_volume_vtu(const std::string& path, const VolumeMesh& m, int degree, unsigned threads) {
  const std::vector<TaggedNet> nets = tagged_nets(m);
  const auto& names = vtu_kind_names();
  std::vector<VtuCell> cells(nets.size());
  parallel_for(nets.size(), threads, {}, [&](std::size_t i) {
    const int code = static_cast<int>(std::find(names.begin(), names.end(), nets[i].kind) - names.begin());
    cells[i] = VtuCell{rounded(nets[i].net->points()), code, nets[i].patch};
  });
  write_vtu_bezier_tetrahedra(path, degree, cells, names);
}

MeshPaths mesh_paths(const std::string& prefix) {
  return {prefix + ".bzg", prefix + ".msh", prefix + ".vtu", prefix + ".report.json"};
}

void remove_files(const std::vector<std::string>& paths) {
  std::error_code ignored;
  for (const std::string& p : paths) std::filesystem::remove(p, ignored);
}

}  // namespace bzg
