// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/layer_output.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "certify/io/msh_writer.h"
#include "reference/elements/lagrange_nodes.h"

namespace bzg {

namespace {

std::array<std::array<mpq_class, 2>, 3> parameter_corners(const FaceElement& f) {
  const ParamTriangle& d = f.domain;
  const auto uv = [](const ParamPoint& p) { return std::array<mpq_class, 2>{p.u, p.v}; };
  if (f.side == Side::Positive) return {uv(d[0]), uv(d[1]), uv(d[2])};
  return {uv(d[0]), uv(d[2]), uv(d[1])};
}

ExactElement exact_element(std::size_t tag, ElementKind kind, const BezierTet& net) {
  ExactElement e{tag, to_string(kind), {}};  // element_kind.h's names are the format's
  for (const Vec3& p : net.points()) e.points.push_back(RawPoint{p.x, p.y, p.z});
  return e;
}

struct LayerMsh {
  std::vector<MshNodes> elements;
  std::vector<MshGroup> groups;
};

LayerMsh layer_msh(const CurvedLayer& layer, int degree) {
  const auto lattice = gmsh_tetrahedron_lattice(degree);
  LayerMsh out;
  out.groups = {{"Face +n", {}}, {"Face -n", {}}, {"InnerEdge", {}}, {"BoundaryEdge", {}},
                {"BoundaryEdge auxiliary", {}}};
  const auto add = [&](const BezierTet& net, std::size_t group) {
    out.groups[group].elements.push_back(out.elements.size());
    out.elements.push_back(rounded_lagrange_nodes(net, lattice));
  };
  for (const FaceElement& f : layer.face_elements) add(f.net, f.side == Side::Positive ? 0 : 1);
  for (const EdgeElement& e : layer.edge_elements)
    add(e.net, e.kind == ElementKind::InnerEdge ? 2 : e.role == EdgeElementRole::Auxiliary ? 4 : 3);
  std::erase_if(out.groups, [](const MshGroup& g) { return g.elements.empty(); });
  return out;
}

}  // namespace

std::string temporary_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string())).string();
}

ExactMesh exact_layer(const CurvedLayer& layer, int degree) {
  ExactMesh m;
  m.degree = degree;
  std::size_t tag = 1;
  for (const FaceElement& f : layer.face_elements) {
    m.elements.push_back(exact_element(tag, f.kind, f.net));
    m.facets.push_back(PatchFacet{tag, 2, f.patch, parameter_corners(f)});
    ++tag;
  }
  for (const EdgeElement& e : layer.edge_elements) m.elements.push_back(exact_element(tag++, e.kind, e.net));
  return m;
}

std::vector<std::string> layer_file_paths(const std::string& prefix) { return {prefix + ".bzg", prefix + ".msh"}; }

void remove_layer_files(const std::string& prefix) {
  std::error_code ignored;
  for (const std::string& p : layer_file_paths(prefix)) std::filesystem::remove(p, ignored);
}

void write_layer_files(const std::string& prefix, const CurvedLayer& layer, int degree) {
  remove_layer_files(prefix);
  const auto paths = layer_file_paths(prefix);
  const std::string bzg_tmp = temporary_path(paths[0]), msh_tmp = temporary_path(paths[1]);
  try {
    write_exact_mesh(bzg_tmp, exact_layer(layer, degree));
    const LayerMsh msh = layer_msh(layer, degree);
    write_msh_tetrahedra(msh_tmp, degree, msh.elements, msh.groups);
    std::filesystem::rename(bzg_tmp, paths[0]);
    std::filesystem::rename(msh_tmp, paths[1]);
  } catch (const std::exception& e) {
    std::error_code ignored;
    for (const std::string& p : {bzg_tmp, msh_tmp, paths[0], paths[1]}) std::filesystem::remove(p, ignored);
    throw std::runtime_error(e.what());
  }
}

}  // namespace bzg
