// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/draw.h"

#include <fcntl.h>
#include <gmsh.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/palette.h"

namespace bzg::render {

namespace {

// FLTK and Xlib print warnings (e.g. X_ChangeProperty under Xvfb) straight to file
// descriptor 2; a successful render keeps stderr empty, so it points elsewhere meanwhile.
class QuietStderr {
 public:
  QuietStderr() : saved_(dup(STDERR_FILENO)) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, STDERR_FILENO);
      close(null);
    }
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    dup2(saved_, STDERR_FILENO);
    close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
};

void set(const char* name, double value) {
  gmsh::option::setNumber(name, value);
}

// p <- rotation of p by `degrees` about coordinate axis `axis` (right-handed, as glRotated).
void rotate(int axis, double degrees, double p[3]) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const double pa = p[a], pb = p[b];
  p[a] = c * pa - s * pb;
  p[b] = s * pa + c * pb;
}

void set_slice(const Slice& slice) {
  // Gmsh draws where A x + B y + C z + D >= 0: keep AXIS <= VALUE.
  const char* coefficient[3] = {"General.Clip0A", "General.Clip0B", "General.Clip0C"};
  for (int i = 0; i < 3; ++i) set(coefficient[i], i == slice.axis ? -1.0 : 0.0);
  set("General.Clip0D", slice.value);
  set("Mesh.Clip", 1);  // plane 0
  set("Mesh.ClipWholeElements", 1);
  set("General.ClipWholeElements", 1);  // the straight elements' view
}

// The straight elements' view (scene.h): one grey of the grayscale colour map, see-through,
// shrunk and clipped like the mesh, no scale, no element edges.
void set_straight_view(int index, const RenderSettings& s) {
  const std::string view = "View[" + std::to_string(index) + "].";
  const auto set_view = [&](const char* name, double value) {
    gmsh::option::setNumber(view + name, value);
  };
  set_view("ColormapNumber", 9);  // grayscale
  set_view("RangeType", 2);       // custom range
  set_view("CustomMin", 0);
  set_view("CustomMax", 1);
  set_view("ColormapAlpha", kStraightOpacity);
  set_view("ShowScale", 0);
  set_view("ShowElement", 0);
  set_view("Explode", s.shrink);
  set_view("Clip", s.slice ? 1 : 0);
}

void set_display_options(const RenderSettings& s) {
  set("General.GraphicsWidth", s.size.width);
  set("General.GraphicsHeight", s.size.height);
  set("General.MenuWidth", 0);
  set("General.SmallAxes", 0);
  set("General.DisplayBorderFactor", kBorderFactor);
  set("General.Axes", 0);
  set("General.BackgroundGradient", 0);
  gmsh::option::setColor("General.Background", 255, 255, 255);
  set("General.Trackball", 0);
  const GmshRotation r = gmsh_rotation(s.view);
  set("General.RotationX", r.x);
  set("General.RotationY", r.y);
  set("General.RotationZ", r.z);
  set("Mesh.SurfaceFaces", 0);
  set("Mesh.SurfaceEdges", 0);
  set("Mesh.VolumeFaces", 1);
  set("Mesh.VolumeEdges", 1);
  set("Mesh.Lines", 1);
  set("Mesh.LineWidth", 1.5);
  set("Mesh.Points", 0);
  set("Mesh.ColorCarousel", 1);  // by entity: the colours load_scene gave each kind
  set("Mesh.Explode", s.shrink);
  set("Mesh.NumSubEdges", 8);  // curved faces and edges drawn with 8 segments per edge
  if (s.slice) set_slice(*s.slice);
  std::vector<int> views;
  gmsh::view::getTags(views);
  for (int tag : views) set_straight_view(gmsh::view::getIndex(tag), s);
}

}  // namespace

GmshRotation gmsh_rotation(const View& view) {
  return {view.elevation - 90.0, 0.0, -view.azimuth};
}

double fit_scale(const Bounds& box, const View& view, const ImageSize& size) {
  double extent[3], diagonal = 0;
  for (int i = 0; i < 3; ++i) {
    extent[i] = box.max[i] - box.min[i];
    diagonal = std::max(diagonal, extent[i]);
  }
  if (diagonal <= 0) return 1;
  // Gmsh's window in world units (drawContext::initProjection): the x, y box grown to the
  // window's aspect, then by the border factor on each side.
  const double wx = std::max(extent[0], 1e-9 * diagonal), wy = std::max(extent[1], 1e-9 * diagonal);
  const double aspect = static_cast<double>(size.height) / size.width;
  double vw = wx, vh = wy;
  if (aspect > wy / wx)
    vh = aspect * wx;
  else
    vw = wy / aspect;
  vw *= 1 + 2 * kBorderFactor;
  vh *= 1 + 2 * kBorderFactor;
  // The box's corners on the screen after the view's rotation (x right, y up).
  const GmshRotation r = gmsh_rotation(view);
  double px = 0, py = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = ((corner >> i) & 1 ? 0.5 : -0.5) * extent[i];
    rotate(2, r.z, p);
    rotate(1, r.y, p);
    rotate(0, r.x, p);
    px = std::max(px, 2 * std::fabs(p[0]));
    py = std::max(py, 2 * std::fabs(p[1]));
  }
  return kFill * std::min(px > 0 ? vw / px : 1e9, py > 0 ? vh / py : 1e9);
}

void draw_png(const RenderSettings& settings, const Bounds& box, const std::string& png) {
  std::filesystem::remove(png);
  {
    QuietStderr quiet;
    gmsh::fltk::initialize();
    set_display_options(settings);
    const double zoom = fit_scale(box, settings.view, settings.size);
    set("General.ScaleX", zoom);
    set("General.ScaleY", zoom);
    set("General.ScaleZ", zoom);
    gmsh::graphics::draw();
    gmsh::write(png);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(png, ec) || std::filesystem::file_size(png, ec) == 0)
    throw std::runtime_error("Gmsh wrote no picture to " + png);
}

}  // namespace bzg::render
