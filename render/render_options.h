// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg render MESH -o FILE.png [options]`: the options as given on the command line, and
// their parsed, checked form. Display only: doubles are fine here.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "render/render_kind.h"

namespace bzg::render {

struct RenderOptions {
  std::string input;
  std::string output;
  double shrink = 0.8;  // Mesh.Explode: each element scaled by this about its barycentre
  std::string kinds = "face,inner-edge,boundary-edge,straight,other";
  std::string slice;  // AXIS=VALUE, e.g. z=0.5; empty: no slice
  std::string view = "30,25";
  std::string size = "800x600";
  std::string highlight_failures;  // a bzg-certify --report JSON file; empty: none
};

// A slice keeps the elements on the side AXIS <= VALUE, drawn whole (Gmsh's clipping plane
// with Mesh.ClipWholeElements), so the cut shows the elements inside.
struct Slice {
  int axis = 0;  // 0, 1, 2 for x, y, z
  double value = 0;
};

// Azimuth about the z axis and elevation above the xy plane, in degrees, as in MATLAB's view:
// (0, 0) looks along +y, (0, 90) looks down the z axis.
struct View {
  double azimuth = 0, elevation = 0;
};

struct ImageSize {
  int width = 0, height = 0;
};

std::optional<Slice> parse_slice(std::string_view text);
std::optional<View> parse_view(std::string_view text);
// WxH with 16 <= W, H <= 8192.
std::optional<ImageSize> parse_size(std::string_view text);

// An axis-aligned box: the extent of what is drawn.
struct Bounds {
  double min[3] = {0, 0, 0}, max[3] = {0, 0, 0};
};

// Everything checked: what the drawing needs.
struct RenderSettings {
  double shrink = 0.8;
  KindSelection kinds{};
  std::optional<Slice> slice;
  View view;
  ImageSize size;
};

// The checked settings, or nullopt with a one-line message in `error` (naming the option).
std::optional<RenderSettings> check_options(const RenderOptions& options, std::string& error);

}  // namespace bzg::render
