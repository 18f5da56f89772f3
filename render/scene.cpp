// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/scene.h"

#include <gmsh.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "render/palette.h"

namespace bzg::render {

namespace {

constexpr int kVolume = 3;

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
  std::string family;  // "Tetrahedron", "Hexahedron", ...
  int order = 1;
  int num_nodes = 0;
};

TypeInfo type_info(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
  return {name.substr(0, name.find(' ')), order, num_nodes};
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
  std::set<std::size_t> found;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, kVolume);
  for (const auto& [dim, tag] : entities) {
    const RenderKind group_kind = entity_kind(tag);
    std::vector<int> types;
    gmsh::model::mesh::getElementTypes(types, dim, tag);
    for (int type : types) {
      const TypeInfo info = type_info(type);
      std::vector<std::size_t> tags, nodes;
      gmsh::model::mesh::getElementsByType(type, tags, nodes, tag);
      const bool tetrahedron = info.family == "Tetrahedron";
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
        if (kind == RenderKind::Straight && tetrahedron) {  // corners first in Gmsh's order
          const auto first = nodes.begin() + static_cast<std::ptrdiff_t>(e * per);
          scene.straight_corners.insert(scene.straight_corners.end(), first, first + 4);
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
  const std::size_t dropped = keep_near_side(scene.straight_corners, 4, beyond, nullptr);
  scene.drawn[index(RenderKind::Straight)] -= dropped;
  scene.beyond_slice += dropped;
}

namespace {

// Gmsh list data "SS": per tetrahedron the x, then y, then z of its 4 corners, then a value per
// corner (one constant: the view's colour map turns it into the grey of palette.h).
void add_straight_view(const Scene& scene) {
  if (scene.straight_corners.empty()) return;
  std::unordered_map<std::size_t, std::size_t> position;
  for (std::size_t i = 0; i < scene.node_tags.size(); ++i) position[scene.node_tags[i]] = i;
  std::vector<double> data;
  const std::size_t tetrahedra = scene.straight_corners.size() / 4;
  for (std::size_t t = 0; t < tetrahedra; ++t) {
    for (std::size_t axis = 0; axis < 3; ++axis)
      for (std::size_t k = 0; k < 4; ++k)
        data.push_back(
            scene.coordinates[3 * position.at(scene.straight_corners[4 * t + k]) + axis]);
    data.insert(data.end(), 4, kStraightGrey);
  }
  const int view = gmsh::view::add("straight");
  gmsh::view::addListData(view, "SS", static_cast<int>(tetrahedra), data);
}

}  // namespace

Bounds load_scene(const Scene& scene) {
  gmsh::clear();
  gmsh::model::add("bzg-render");
  // The nodes live in an entity of their own with no elements, so any block may use them.
  int tag = 1;
  gmsh::model::addDiscreteEntity(kVolume, tag);
  std::unordered_set<std::size_t> used;
  for (const ElementBlock& block : scene.blocks)
    used.insert(block.nodes.begin(), block.nodes.end());
  used.insert(scene.straight_corners.begin(), scene.straight_corners.end());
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
  Bounds box;
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const std::size_t axis = i % 3;
    box.min[axis] = i < 3 ? coordinates[i] : std::min(box.min[axis], coordinates[i]);
    box.max[axis] = i < 3 ? coordinates[i] : std::max(box.max[axis], coordinates[i]);
  }
  for (const ElementBlock& block : scene.blocks) {
    gmsh::model::addDiscreteEntity(kVolume, ++tag);
    gmsh::model::mesh::addElementsByType(tag, block.gmsh_type, block.tags, block.nodes);
    const Rgb c = kind_colour(block.kind);
    gmsh::model::setColor({{kVolume, tag}}, c.r, c.g, c.b);
  }
  add_straight_view(scene);
  return box;
}

}  // namespace bzg::render
