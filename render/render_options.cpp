// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/render_options.h"

#include <charconv>
#include <cmath>

namespace bzg::render {

namespace {

std::optional<double> parse_double(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

std::optional<Slice> parse_slice(std::string_view text) {
  if (text.size() < 3 || text[1] != '=') return std::nullopt;
  const std::string_view axes = "xyz";
  const std::size_t axis = axes.find(text[0]);
  const auto value = parse_double(text.substr(2));
  if (axis == std::string_view::npos || !value) return std::nullopt;
  return Slice{static_cast<int>(axis), *value};
}

std::optional<View> parse_view(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const auto az = parse_double(text.substr(0, comma));
  const auto el = parse_double(text.substr(comma + 1));
  if (!az || !el || std::fabs(*el) > 90) return std::nullopt;
  return View{*az, *el};
}

std::optional<ImageSize> parse_size(std::string_view text) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const auto w = parse_int(text.substr(0, x));
  const auto h = parse_int(text.substr(x + 1));
  constexpr int kMin = 16, kMax = 8192;
  if (!w || !h || *w < kMin || *h < kMin || *w > kMax || *h > kMax) return std::nullopt;
  return ImageSize{*w, *h};
}

std::optional<RenderSettings> check_options(const RenderOptions& options, std::string& error) {
  RenderSettings s;
  if (!(options.shrink > 0 && options.shrink <= 1)) {
    error = "--shrink must be in (0, 1], got " + std::to_string(options.shrink);
    return std::nullopt;
  }
  s.shrink = options.shrink;
  std::string bad;
  const auto kinds = parse_kind_list(options.kinds, bad);
  if (!kinds) {
    error = "--kinds: unknown kind '" + bad +
            "' (kinds: face, inner-edge, boundary-edge, straight, other)";
    return std::nullopt;
  }
  s.kinds = *kinds;
  if (!options.slice.empty()) {
    s.slice = parse_slice(options.slice);
    if (!s.slice) {
      error = "--slice must be AXIS=VALUE with AXIS x, y or z, got '" + options.slice + "'";
      return std::nullopt;
    }
  }
  const auto view = parse_view(options.view);
  if (!view) {
    error = "--view must be AZIMUTH,ELEVATION in degrees (elevation in [-90, 90]), got '" +
            options.view + "'";
    return std::nullopt;
  }
  s.view = *view;
  const auto size = parse_size(options.size);
  if (!size) {
    error = "--size must be WxH with 16 to 8192 pixels each, got '" + options.size + "'";
    return std::nullopt;
  }
  s.size = *size;
  return s;
}

}  // namespace bzg::render
