// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/scene.h"

#include <gmsh.h>

#include <map>
#include <string>
#include <utility>

#include "render/palette.h"

namespace bzg::render {

namespace {

constexpr int kVolume = 3, kCurve = 1;

RenderKind entity_kind(int tag) {
  std::vector<int> groups;
  gmsh::model::getPhysicalGroupsForEntity(kVolume, tag, groups);
  for (int g : groups) {
    std::string name;
    gmsh::model::getPhysicalName(kVolume, g, name);
    const RenderKind k = kind_from_group_name(name);
    if (k != RenderKind::Other) return k;
  }
  return RenderKind::Other;
}

struct TypeInfo {
  int order = 1;
  int num_nodes = 0;
};

TypeInfo type_info(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
  return {order, num_nodes};
}

// The edges of element e (of n), each order + 1 nodes, appended to `out`.
void append_edges(const std::vector<std::size_t>& edge_nodes, std::size_t e, std::size_t n,
                  std::vector<std::size_t>& out) {
  const std::size_t per_element = edge_nodes.size() / n;
  out.insert(out.end(), edge_nodes.begin() + static_cast<std::ptrdiff_t>(e * per_element),
             edge_nodes.begin() + static_cast<std::ptrdiff_t>((e + 1) * per_element));
}

}  // namespace

std::size_t Scene::volume_elements() const {
  std::size_t total = left_out;
  for (std::size_t n : drawn) total += n;
  return total;
}

Scene classify_current_model(const KindSelection& kinds, const std::set<std::size_t>& failures) {
  Scene scene;
  std::vector<double> parametric;
  gmsh::model::mesh::getNodes(scene.node_tags, scene.coordinates, parametric, -1, -1, false,
                              false);
  std::map<std::pair<RenderKind, int>, ElementBlock> blocks;
  std::map<int, EdgeBlock> edges;  // by line type
  std::set<std::size_t> found;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, kVolume);
  for (const auto& [dim, tag] : entities) {
    const RenderKind group_kind = entity_kind(tag);
    std::vector<int> types;
    gmsh::model::mesh::getElementTypes(types, dim, tag);
    for (int type : types) {
      const TypeInfo info = type_info(type);
      std::vector<std::size_t> tags, nodes, edge_nodes;
      gmsh::model::mesh::getElementsByType(type, tags, nodes, tag);
      if (group_kind == RenderKind::Straight)
        gmsh::model::mesh::getElementEdgeNodes(type, edge_nodes, tag, false);
      const auto per = static_cast<std::size_t>(info.num_nodes);
      for (std::size_t e = 0; e < tags.size(); ++e) {
        const bool failed = failures.count(tags[e]) > 0;
        if (failed) found.insert(tags[e]);
        const RenderKind kind = failed ? RenderKind::Failure : group_kind;
        if (!kinds[index(kind)]) {
          ++scene.left_out;
          continue;
        }
        ++scene.drawn[index(kind)];
        if (kind == RenderKind::Straight) {
          EdgeBlock& block = edges[gmsh::model::mesh::getElementType("Line", info.order)];
          append_edges(edge_nodes, e, tags.size(), block.nodes);
          continue;
        }
        ElementBlock& block = blocks[{kind, type}];
        block.kind = kind;
        block.gmsh_type = type;
        block.tags.push_back(tags[e]);
        block.nodes.insert(block.nodes.end(), nodes.begin() + static_cast<std::ptrdiff_t>(e * per),
                           nodes.begin() + static_cast<std::ptrdiff_t>((e + 1) * per));
      }
    }
  }
  for (auto& [key, block] : blocks) scene.blocks.push_back(std::move(block));
  for (auto& [type, block] : edges) {
    block.gmsh_line_type = type;
    scene.straight_edges.push_back(std::move(block));
  }
  for (std::size_t t : failures)
    if (!found.count(t)) scene.failures_missing.insert(t);
  return scene;
}

void load_scene(const Scene& scene) {
  gmsh::clear();
  gmsh::model::add("bzg-render");
  // The nodes live in an entity of their own with no elements, so any block may use them.
  int tag = 1;
  gmsh::model::addDiscreteEntity(kVolume, tag);
  gmsh::model::mesh::addNodes(kVolume, tag, scene.node_tags, scene.coordinates);
  for (const ElementBlock& block : scene.blocks) {
    gmsh::model::addDiscreteEntity(kVolume, ++tag);
    gmsh::model::mesh::addElementsByType(tag, block.gmsh_type, block.tags, block.nodes);
    const Rgb c = kind_colour(block.kind);
    gmsh::model::setColor({{kVolume, tag}}, c.r, c.g, c.b);
  }
  int curve = 0;
  for (const EdgeBlock& block : scene.straight_edges) {
    gmsh::model::addDiscreteEntity(kCurve, ++curve);
    // Tag 0: Gmsh numbers the new line elements after the existing ones.
    gmsh::model::mesh::addElementsByType(curve, block.gmsh_line_type, {}, block.nodes);
    const Rgb c = kind_colour(RenderKind::Straight);
    gmsh::model::setColor({{kCurve, curve}}, c.r, c.g, c.b);
  }
}

}  // namespace bzg::render
