// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/palette.h"

#include <algorithm>
#include <cmath>

namespace bzg::render {

Rgb kind_colour(RenderKind k) {
  switch (k) {
    case RenderKind::FacePlus:
      return {40, 90, 220};
    case RenderKind::FaceMinus:
      return {40, 170, 70};
    case RenderKind::InnerEdge:
      return {215, 35, 35};
    case RenderKind::BoundaryEdge:
      return {145, 55, 200};
    case RenderKind::Straight:
      return {179, 179, 179};  // kStraightGrey
    case RenderKind::Other:
      return {200, 200, 195};
    case RenderKind::Failure:
      return {255, 225, 0};
  }
  return {0, 0, 0};
}

namespace {

// Hue in degrees and saturation (max - min) / max, as in HSV.
struct Hue {
  double degrees = 0, saturation = 0;
};

Hue hue_of(Rgb c) {
  const double r = c.r, g = c.g, b = c.b;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (hi <= 0 || hi == lo) return {0, 0};
  const double d = hi - lo;
  double h = 0;
  if (hi == r)
    h = std::fmod((g - b) / d + 6.0, 6.0);
  else if (hi == g)
    h = (b - r) / d + 2.0;
  else
    h = (r - g) / d + 4.0;
  return {60.0 * h, d / hi};
}

double hue_distance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

}  // namespace

std::optional<RenderKind> nearest_kind(Rgb pixel) {
  constexpr double kMinSaturation = 0.35;  // the kinds' colours have at least 0.6
  constexpr double kMaxHueDistance = 20;   // the kinds' hues are at least 50 degrees apart
  const Hue p = hue_of(pixel);
  if (p.saturation < kMinSaturation || std::max({pixel.r, pixel.g, pixel.b}) < 40)
    return std::nullopt;
  std::optional<RenderKind> best;
  double best_distance = kMaxHueDistance;
  for (RenderKind k : {RenderKind::FacePlus, RenderKind::FaceMinus, RenderKind::InnerEdge,
                       RenderKind::BoundaryEdge, RenderKind::Failure}) {
    const double d = hue_distance(p.degrees, hue_of(kind_colour(k)).degrees);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

}  // namespace bzg::render
