// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/draw.h"

#include <fcntl.h>
#include <gmsh.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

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

void set_slice(const Slice& slice) {
  // Gmsh draws where A x + B y + C z + D >= 0: keep AXIS <= VALUE.
  const char* coefficient[3] = {"General.Clip0A", "General.Clip0B", "General.Clip0C"};
  for (int i = 0; i < 3; ++i) set(coefficient[i], i == slice.axis ? -1.0 : 0.0);
  set("General.Clip0D", slice.value);
  set("Mesh.Clip", 1);  // plane 0
  set("Mesh.ClipWholeElements", 1);
}

void set_display_options(const RenderSettings& s) {
  set("General.GraphicsWidth", s.size.width);
  set("General.GraphicsHeight", s.size.height);
  set("General.MenuWidth", 0);
  set("General.SmallAxes", 0);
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
}

}  // namespace

GmshRotation gmsh_rotation(const View& view) {
  return {view.elevation - 90.0, 0.0, -view.azimuth};
}

void draw_png(const RenderSettings& settings, const std::string& png) {
  std::filesystem::remove(png);
  {
    QuietStderr quiet;
    gmsh::fltk::initialize();
    set_display_options(settings);
    gmsh::graphics::draw();
    gmsh::write(png);
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(png, ec) || std::filesystem::file_size(png, ec) == 0)
    throw std::runtime_error("Gmsh wrote no picture to " + png);
}

}  // namespace bzg::render
