// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/scene.h"

#include <gmsh.h>

#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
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
  std::size_t total = left_out + beyond_slice;
  for (std::size_t n : drawn) total += n;
  return total;
}

Scene classify_current_model(const KindSelection& kinds, const std::set<std::size_t>& failures) {
  Scene scene;
  std::vector<double> parametric;
  gmsh::model::mesh::getNodes(scene.node_tags, scene.coordinates, parametric, -1, -1, false, false);
  std::map<std::pair<RenderKind, int>, ElementBlock> blocks;
  std::map<std::pair<int, std::size_t>, EdgeBlock> edges;  // by line type, nodes per element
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
          const int line = gmsh::model::mesh::getElementType("Line", info.order);
          EdgeBlock& block = edges[{line, edge_nodes.size() / tags.size()}];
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
  for (auto& [key, block] : edges) {
    block.gmsh_line_type = key.first;
    block.nodes_per_element = key.second;
    scene.straight_edges.push_back(std::move(block));
  }
  for (std::size_t t : failures)
    if (!found.count(t)) scene.failures_missing.insert(t);
  return scene;
}

namespace {

// Keeps the runs of `per` nodes (one element each) with a node on the kept side;
// returns how many runs it dropped.
std::size_t keep_near_side(std::vector<std::size_t>& nodes, std::size_t per,
                           const std::function<bool(std::size_t)>& beyond,
                           std::vector<std::size_t>* tags) {
  std::vector<std::size_t> kept_nodes, kept_tags;
  const std::size_t runs = nodes.size() / per;
  for (std::size_t r = 0; r < runs; ++r) {
    bool all_beyond = true;
    for (std::size_t k = 0; k < per; ++k) all_beyond = all_beyond && beyond(nodes[r * per + k]);
    if (all_beyond) continue;
    kept_nodes.insert(kept_nodes.end(), nodes.begin() + static_cast<std::ptrdiff_t>(r * per),
                      nodes.begin() + static_cast<std::ptrdiff_t>((r + 1) * per));
    if (tags) kept_tags.push_back((*tags)[r]);
  }
  nodes = std::move(kept_nodes);
  if (tags) *tags = std::move(kept_tags);
  return runs - nodes.size() / per;
}

}  // namespace

void drop_beyond_slice(Scene& scene, const Slice& slice) {
  std::unordered_map<std::size_t, double> coordinate;
  for (std::size_t i = 0; i < scene.node_tags.size(); ++i)
    coordinate[scene.node_tags[i]] =
        scene.coordinates[3 * i + static_cast<std::size_t>(slice.axis)];
  const auto beyond = [&](std::size_t node) { return coordinate.at(node) > slice.value; };
  for (ElementBlock& block : scene.blocks) {
    const std::size_t dropped =
        keep_near_side(block.nodes, block.nodes.size() / block.tags.size(), beyond, &block.tags);
    scene.drawn[index(block.kind)] -= dropped;
    scene.beyond_slice += dropped;
  }
  std::erase_if(scene.blocks, [](const ElementBlock& b) { return b.tags.empty(); });
  for (EdgeBlock& block : scene.straight_edges) {
    const std::size_t dropped =
        keep_near_side(block.nodes, block.nodes_per_element, beyond, nullptr);
    scene.drawn[index(RenderKind::Straight)] -= dropped;
    scene.beyond_slice += dropped;
  }
}

void load_scene(const Scene& scene) {
  gmsh::clear();
  gmsh::model::add("bzg-render");
  // The nodes live in an entity of their own with no elements, so any block may use them.
  int tag = 1;
  gmsh::model::addDiscreteEntity(kVolume, tag);
  std::unordered_set<std::size_t> used;
  for (const ElementBlock& block : scene.blocks)
    used.insert(block.nodes.begin(), block.nodes.end());
  for (const EdgeBlock& block : scene.straight_edges)
    used.insert(block.nodes.begin(), block.nodes.end());
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates;
  for (std::size_t i = 0; i < scene.node_tags.size(); ++i) {
    if (!used.count(scene.node_tags[i])) continue;
    node_tags.push_back(scene.node_tags[i]);
    coordinates.insert(coordinates.end(),
                       scene.coordinates.begin() + static_cast<std::ptrdiff_t>(3 * i),
                       scene.coordinates.begin() + static_cast<std::ptrdiff_t>(3 * i + 3));
  }
  gmsh::model::mesh::addNodes(kVolume, tag, node_tags, coordinates);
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
