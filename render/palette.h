// SPDX-License-Identifier: AGPL-3.0-or-later
// The colours of `bzg render`, as in the paper's figures (Fig. 1, 2, 9, 15-19): face elements
// blue (+n side) and green (-n side), edge elements red, boundary-edge auxiliary elements
// purple (Fig. 9), straight elements grey and see-through (Fig. 1); a loud yellow for
// elements a certifier report names (the paper's yellow is input patches, never drawn here).
// Elements of no kind (meshes from other tools) are light grey. The PNG tests classify pixels
// by these colours (nearest_kind), so the two stay one table.
#pragma once

#include <optional>

#include "render/render_kind.h"

namespace bzg::render {

struct Rgb {
  int r = 0, g = 0, b = 0;  // 0..255
};

Rgb kind_colour(RenderKind k);

// Straight elements are drawn through Gmsh's grayscale colour map at this level (0 black,
// 1 white), with this opacity: the see-through grey of Fig. 1.
constexpr double kStraightGrey = 0.7;
constexpr double kStraightOpacity = 0.2;

// The saturated kind whose colour has the hue nearest to the pixel's, or nullopt for a pixel
// that is nearly grey (background, edges, highlights, straight and other elements), or whose
// hue is far from every kind's. Lighting scales a colour, which keeps its hue, so shaded
// pixels of one element classify as its kind.
std::optional<RenderKind> nearest_kind(Rgb pixel);

}  // namespace bzg::render
