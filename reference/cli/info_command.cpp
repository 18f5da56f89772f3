// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/info_command.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <set>

#include "certify/io/patch_file.h"
#include "reference/cli/cli_input.h"
#include "reference/patches/input_patches.h"
#include "reference/patches/patch_mesh.h"

namespace bzg {

namespace {

std::string kinds_of(const PatchFile& file) {
  std::set<int> kinds;
  for (const RawPatch& r : file.records) kinds.insert(static_cast<int>(r.kind));
  std::string s;
  for (int k : kinds) s += (s.empty() ? "" : ", ") + std::to_string(k);
  return s;
}

nlohmann::ordered_json vec_json(const Vec3& v) {
  return {v.x.get_d(), v.y.get_d(), v.z.get_d()};
}
nlohmann::ordered_json vec_exact(const Vec3& v) {
  return {v.x.get_str(), v.y.get_str(), v.z.get_str()};
}

void print_json(std::ostream& out, const PatchFile& file, const InputPatches& in,
                const PatchMesh& mesh, const BoundingBox& box) {
  const EdgeCounts c = count_edges(mesh);
  nlohmann::ordered_json groups = nlohmann::ordered_json::array();
  for (const PatchGroup& g : file.groups) groups.push_back({{"id", g.id}, {"name", g.name}});
  const nlohmann::ordered_json j = {{"input", file.path},
                                    {"records", file.records.size()},
                                    {"patches", in.patches.size()},
                                    {"degree", in.degree},
                                    {"vertices", mesh.vertices.size()},
                                    {"edges",
                                     {{"total", mesh.edges.size()},
                                      {"boundary", c.boundary},
                                      {"manifold", c.manifold},
                                      {"non_manifold", c.non_manifold},
                                      {"lens_pairs", lens_edges(mesh).size()}}},
                                    {"euler_characteristic", euler_characteristic(mesh)},
                                    {"closed", is_closed(mesh)},
                                    {"bounding_box",
                                     {{"of", "control points"},
                                      {"min", vec_json(box.min)},
                                      {"max", vec_json(box.max)},
                                      {"min_exact", vec_exact(box.min)},
                                      {"max_exact", vec_exact(box.max)}}},
                                    {"groups", groups}};
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

void print_text(std::ostream& out, const PatchFile& file, const InputPatches& in,
                const PatchMesh& mesh, const BoundingBox& box) {
  const EdgeCounts c = count_edges(mesh);
  out << "input                 " << file.path << '\n'
      << "records               " << file.records.size() << " (kinds " << kinds_of(file) << ")\n"
      << "patches               " << in.patches.size() << " Bezier triangles of degree "
      << in.degree << '\n'
      << "vertices              " << mesh.vertices.size() << '\n'
      << "edges                 " << mesh.edges.size() << ": " << c.boundary << " boundary, "
      << c.manifold << " manifold, " << c.non_manifold << " non-manifold";
  if (const auto lenses = lens_edges(mesh).size(); lenses > 0)
    out << ", " << lenses << " lens pair" << (lenses == 1 ? "" : "s")
        << " (two edges, same corners)";
  out << '\n'

      << "euler characteristic  " << euler_characteristic(mesh) << '\n'
      << "closed                " << (is_closed(mesh) ? "yes" : "no") << '\n'
      << "bounding box          [" << box.min.x.get_d() << ", " << box.max.x.get_d() << "] x ["
      << box.min.y.get_d() << ", " << box.max.y.get_d() << "] x [" << box.min.z.get_d() << ", "
      << box.max.z.get_d() << "] (of the control points)\n"
      << "groups                " << file.groups.size() << '\n';
  for (const PatchGroup& g : file.groups) out << "  " << g.id << ' ' << g.name << '\n';
}

}  // namespace

ExitCode run_info(const InfoOptions& options, std::ostream& out, std::ostream& err) {
  const auto input = read_input(options.input, "info", err);
  if (!input) return ExitCode::Usage;
  const PatchFile& file = *input;
  const InputPatches in = input_patches(file);
  PatchMesh mesh;
  try {
    mesh = build_patch_mesh(patch_nets(in),
                            options.allow_lenses ? LensPolicy::AllowLenses : LensPolicy::Reject);
  } catch (const AdjacencyError& e) {
    err << "bzg info: " << file.path << ": " << describe_patch(file, in, e.first_patch()) << " and "
        << describe_patch(file, in, e.second_patch())
        << " share the corners of an edge but not its inner control points (a crack; if they are "
           "two "
           "different curves between the same corners, pass --allow-lens)\n";
    return ExitCode::CheckFailed;
  }
  const BoundingBox box = control_point_box(patch_nets(in));
  if (options.json)
    print_json(out, file, in, mesh, box);
  else
    print_text(out, file, in, mesh, box);
  return ExitCode::Success;
}

}  // namespace bzg
