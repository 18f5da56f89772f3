// SPDX-License-Identifier: AGPL-3.0-or-later
// What `bzg render` draws: the volume elements of a .msh file sorted into kinds (by the names
// of the physical groups of their entities, render_kind.h), then loaded into Gmsh as one
// coloured entity per kind. Element tags stay those of the file, so a certifier report's tags
// find their elements. Straight tetrahedra are drawn grey and see-through: Gmsh 4.8 draws mesh
// faces without alpha blending, so they go into a post-processing view (list data "SS" over
// their corners; straight-sided, so the corners are the element) whose colours do blend.
#pragma once

#include <array>
#include <cstddef>
#include <set>
#include <vector>

#include "render/render_kind.h"
#include "render/render_options.h"

namespace bzg::render {

struct ElementBlock {
  RenderKind kind = RenderKind::Other;
  int gmsh_type = 0;
  std::vector<std::size_t> tags;
  std::vector<std::size_t> nodes;  // tags.size() by the type's node count, Gmsh's order
};

struct Scene {
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates;  // 3 per node
  std::vector<ElementBlock> blocks;
  std::vector<std::size_t> straight_corners;      // 4 corner nodes per straight tetrahedron
  std::array<std::size_t, kRenderKinds> drawn{};  // elements drawn, per kind
  std::size_t left_out = 0;                       // elements of kinds not selected
  std::size_t beyond_slice = 0;                   // elements wholly beyond the slice
  std::set<std::size_t> failures_missing;         // reported tags with no volume element
  std::size_t volume_elements() const;            // all volume elements of the file
};

// Reads the current Gmsh model (after gmsh::open). Elements whose tag is in `failures` are of
// kind Failure whatever their group says.
Scene classify_current_model(const KindSelection& kinds, const std::set<std::size_t>& failures);

// Drops the elements whose nodes all lie beyond a slice (coordinate > value): Gmsh's clipping
// plane would hide them anyway, and without them Gmsh frames the part that shows. Their
// counts move from `drawn` to `beyond_slice`. Elements across the plane stay (drawn whole).
void drop_beyond_slice(Scene& scene, const Slice& slice);

// Replaces every Gmsh model and view by one model holding the scene (only the nodes its
// elements use, so the view frames what is drawn) and, for straight tetrahedra, one view: an entity
// per block, coloured by kind.
// Returns the box of the nodes loaded.
Bounds load_scene(const Scene& scene);

}  // namespace bzg::render
