// SPDX-License-Identifier: AGPL-3.0-or-later
// check_png FILE WIDTH HEIGHT MIN_COLOURS [--order K1,K2,...] [--has K]... [--lacks K]...
// Decodes a PNG (libpng), and passes iff it is WIDTH by HEIGHT, has at least MIN_COLOURS
// distinct colours (a blank or flat picture has a handful), the kinds listed in --order
// cover strictly decreasing pixel counts (each at least 50 pixels), every --has kind covers at
// least 50 pixels and every --lacks kind none. Pixels are sorted into kinds by hue
// (render/palette.h, nearest_kind). Kinds: face+ face- inner-edge boundary-edge failure.
#include <png.h>

#include <array>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "render/palette.h"

using bzg::render::RenderKind;

namespace {

constexpr std::size_t kPresent = 50;  // pixels: well above antialiasing specks at edges

const std::map<std::string, RenderKind>& kind_names() {
  static const std::map<std::string, RenderKind> m = {{"face+", RenderKind::FacePlus},
                                                      {"face-", RenderKind::FaceMinus},
                                                      {"inner-edge", RenderKind::InnerEdge},
                                                      {"boundary-edge", RenderKind::BoundaryEdge},
                                                      {"failure", RenderKind::Failure}};
  return m;
}

std::vector<RenderKind> kinds(const std::string& list) {
  std::vector<RenderKind> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    out.push_back(kind_names().at(list.substr(start, comma - start)));
    start = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: check_png FILE WIDTH HEIGHT MIN_COLOURS [--order K,...] [--has K] "
                 "[--lacks K]\n";
    return 2;
  }
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, argv[1])) {
    std::cout << "FAIL: " << argv[1] << ": " << image.message << '\n';
    return 1;
  }
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    std::cout << "FAIL: " << argv[1] << ": " << image.message << '\n';
    return 1;
  }
  bool ok = true;
  const auto fail = [&](const std::string& why) {
    std::cout << "FAIL: " << why << '\n';
    ok = false;
  };
  if (image.width != std::stoul(argv[2]) || image.height != std::stoul(argv[3]))
    fail("size " + std::to_string(image.width) + "x" + std::to_string(image.height));
  std::set<std::array<png_byte, 3>> colours;
  std::map<RenderKind, std::size_t> count;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3) {
    colours.insert({pixels[i], pixels[i + 1], pixels[i + 2]});
    if (const auto k = bzg::render::nearest_kind({pixels[i], pixels[i + 1], pixels[i + 2]}))
      ++count[*k];
  }
  std::cout << image.width << "x" << image.height << ", " << colours.size() << " colours;";
  for (const auto& [name, k] : kind_names()) std::cout << ' ' << name << ' ' << count[k];
  std::cout << '\n';
  if (colours.size() < std::stoul(argv[4])) fail("too few colours");
  for (int a = 5; a + 1 < argc; a += 2) {
    const std::string option = argv[a];
    const std::vector<RenderKind> listed = kinds(argv[a + 1]);
    for (std::size_t i = 0; i < listed.size(); ++i) {
      const std::size_t n = count[listed[i]];
      if (option == "--lacks" && n > 0) fail(std::string(argv[a + 1]) + " present");
      if (option != "--lacks" && n < kPresent) fail(std::string(argv[a + 1]) + " missing");
      if (option == "--order" && i > 0 && n >= count[listed[i - 1]])
        fail("not in the order " + std::string(argv[a + 1]));
    }
  }
  std::cout << (ok ? "ok\n" : "");
  return ok ? 0 : 1;
}
