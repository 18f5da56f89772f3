// SPDX-License-Identifier: AGPL-3.0-or-later
// Drawing the current Gmsh model into a PNG with Gmsh's own OpenGL renderer
// (gmsh::fltk::initialize, gmsh::graphics::draw, gmsh::write). Needs an X display: under no
// display, `bzg render` runs itself under Xvfb first (headless.h).
#pragma once

#include <string>

#include "render/render_options.h"

namespace bzg::render {

// Gmsh's rotation angles (General.RotationX, Y, Z, applied as Rx Ry Rz to the model) for a
// view: the azimuth turns the model about z, then Rx(elevation - 90) turns z up the screen.
struct GmshRotation {
  double x = 0, y = 0, z = 0;
};
GmshRotation gmsh_rotation(const View& view);

// Gmsh fits the box's world x and y extents (plus General.DisplayBorderFactor around them)
// into the window, whatever the rotation; so a rotated box can stick out or look small. The
// zoom (General.Scale) that makes the rotated box's corners fill kFill of the window instead.
constexpr double kBorderFactor = 0.2;
constexpr double kFill = 0.9;
double fit_scale(const Bounds& box, const View& view, const ImageSize& size);

// Sets Gmsh's display options (size, shrink, curved faces with Mesh.NumSubEdges, colours by
// entity, the clipping plane of a slice, the view and its zoom for `box`), draws and writes
// `png`. Gmsh's and X's chatter on stderr is dropped while it draws. Throws
// std::runtime_error if no PNG appears.
void draw_png(const RenderSettings& settings, const Bounds& box, const std::string& png);

}  // namespace bzg::render
