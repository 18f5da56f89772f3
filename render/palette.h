// SPDX-License-Identifier: AGPL-3.0-or-later
// The colours of `bzg render`, as in the paper's figures (Fig. 1, 2, 15-19): face elements
// blue (+n side) and green (-n side), edge elements red, boundary-edge auxiliary elements
// purple, straight elements grey; a loud yellow for elements a certifier report names.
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

// The saturated kind whose colour has the hue nearest to the pixel's, or nullopt for a pixel
// that is nearly grey (background, edges, highlights, straight and other elements), or whose
// hue is far from every kind's. Lighting scales a colour, which keeps its hue, so shaded
// pixels of one element classify as its kind.
std::optional<RenderKind> nearest_kind(Rgb pixel);

}  // namespace bzg::render
