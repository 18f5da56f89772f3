// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg render` without drawing: kinds from physical-group names, option parsing, the view's
// rotation, the palette's pixel classes, certifier reports, and the sorting of a mesh's
// elements into kinds. (Drawing itself is tested through the command, tests/render.)
#include <doctest/doctest.h>
#include <gmsh.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "certify/io/input_error.h"
#include "certify/io/msh_gmsh.h"
#include "render/draw.h"
#include "render/failure_report.h"
#include "render/palette.h"
#include "render/render_kind.h"
#include "render/render_options.h"
#include "render/scene.h"

using namespace bzg::render;

TEST_CASE("physical-group names give kinds, in the spellings the README lists") {
  CHECK(kind_from_group_name("Face +n") == RenderKind::FacePlus);
  CHECK(kind_from_group_name("face") == RenderKind::FacePlus);
  CHECK(kind_from_group_name("Face -n") == RenderKind::FaceMinus);
  CHECK(kind_from_group_name("face_-n") == RenderKind::FaceMinus);
  CHECK(kind_from_group_name("Face \xE2\x88\x92n") == RenderKind::FaceMinus);  // U+2212
  CHECK(kind_from_group_name("FACE - N") == RenderKind::FaceMinus);
  CHECK(kind_from_group_name("InnerEdge +n") == RenderKind::InnerEdge);
  CHECK(kind_from_group_name("inner-edge") == RenderKind::InnerEdge);
  CHECK(kind_from_group_name("BoundaryEdge -n") == RenderKind::BoundaryEdge);
  CHECK(kind_from_group_name("BOUNDARY_EDGE") == RenderKind::BoundaryEdge);
  CHECK(kind_from_group_name("straight 3") == RenderKind::Straight);
  // Words, not substrings: a "Surface" is no face, "-nose" is no side.
  CHECK(kind_from_group_name("Surface") == RenderKind::Other);
  CHECK(kind_from_group_name("face-nose") == RenderKind::FacePlus);
  CHECK(kind_from_group_name("edge") == RenderKind::Other);
  CHECK(kind_from_group_name("") == RenderKind::Other);
}

TEST_CASE("--kinds lists kinds; failures always show") {
  std::string bad;
  const auto k = parse_kind_list("face,straight", bad);
  REQUIRE(k);
  CHECK((*k)[index(RenderKind::FacePlus)]);
  CHECK((*k)[index(RenderKind::FaceMinus)]);
  CHECK((*k)[index(RenderKind::Straight)]);
  CHECK((*k)[index(RenderKind::Failure)]);
  CHECK_FALSE((*k)[index(RenderKind::InnerEdge)]);
  CHECK_FALSE((*k)[index(RenderKind::Other)]);
  CHECK_FALSE(parse_kind_list("face,edges", bad));
  CHECK(bad == "edges");
  CHECK_FALSE(parse_kind_list("", bad));
  CHECK_FALSE(parse_kind_list("face,", bad));
}

TEST_CASE("--slice, --view and --size parse, and refuse what they cannot mean") {
  const auto s = parse_slice("z=-0.25");
  REQUIRE(s);
  CHECK(s->axis == 2);
  CHECK(s->value == -0.25);
  CHECK_FALSE(parse_slice("w=1"));
  CHECK_FALSE(parse_slice("x="));
  CHECK_FALSE(parse_slice("x=1e999"));
  CHECK_FALSE(parse_slice("x=1,2"));
  const auto v = parse_view("-30,45");
  REQUIRE(v);
  CHECK(v->azimuth == -30);
  CHECK(v->elevation == 45);
  CHECK_FALSE(parse_view("30"));
  CHECK_FALSE(parse_view("30,91"));
  const auto z = parse_size("640x480");
  REQUIRE(z);
  CHECK(z->width == 640);
  CHECK(z->height == 480);
  CHECK_FALSE(parse_size("640"));
  CHECK_FALSE(parse_size("8x8"));
  CHECK_FALSE(parse_size("640x480x3"));
  std::string error;
  RenderOptions o;
  o.shrink = 0;
  CHECK_FALSE(check_options(o, error));
  CHECK(error.find("--shrink") != std::string::npos);
  o.shrink = 1;
  CHECK(check_options(o, error));
}

namespace {

using V = std::array<double, 3>;

// Gmsh's General.Rotation: glRotated(x, 1,0,0) glRotated(y, 0,1,0) glRotated(z, 0,0,1), so a
// point p is drawn at Rx Ry Rz p (screen x right, y up, z towards the viewer).
V rotate(int axis, double degrees, const V& p) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  V q = p;
  q[a] = c * p[a] - s * p[b];
  q[b] = s * p[a] + c * p[b];
  return q;
}

V screen(const GmshRotation& r, const V& p) {
  return rotate(0, r.x, rotate(1, r.y, rotate(2, r.z, p)));
}

}  // namespace

TEST_CASE("--view az,el puts the viewer where MATLAB's view(az, el) does, z up") {
  for (const View v : {View{0, 0}, View{30, 25}, View{-120, 60}, View{200, -40}, View{0, 90}}) {
    CAPTURE(v.azimuth);
    CAPTURE(v.elevation);
    const double az = v.azimuth * M_PI / 180, el = v.elevation * M_PI / 180;
    // MATLAB: the viewer sits along (sin az cos el, -cos az cos el, sin el).
    const V to_viewer = {std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
    const V s = screen(gmsh_rotation(v), to_viewer);
    CHECK(s[0] == doctest::Approx(0).epsilon(1e-12));
    CHECK(s[1] == doctest::Approx(0).epsilon(1e-12));
    CHECK(s[2] == doctest::Approx(1));
    // z points up the screen (or, looking straight down, x points right).
    if (std::fabs(v.elevation) < 90)
      CHECK(screen(gmsh_rotation(v), {0, 0, 1})[1] > 0);
    else
      CHECK(screen(gmsh_rotation(v), {1, 0, 0})[0] == doctest::Approx(1));
  }
}

TEST_CASE("the zoom fills the window with the rotated box") {
  // From above, a 2 by 1 box in 800x600: Gmsh shows 2 by 1.5 (the aspect), plus 0.2 on each
  // side: 2.8 by 2.1; the box's 2 by 1 fills 0.9 of it at zoom 0.9 * min(2.8/2, 2.1/1).
  const Bounds flat{{0, 0, 0}, {2, 1, 0}};
  CHECK(fit_scale(flat, View{0, 90}, ImageSize{800, 600}) == doctest::Approx(0.9 * 1.4));
  // From the side (az 0, el 0) a unit cube shows its x, z square: Gmsh shows 4/3 by 1, plus
  // borders: 1.4 * (4/3, 1); the 1 by 1 square fits at 0.9 * 1.4.
  const Bounds cube{{0, 0, 0}, {1, 1, 1}};
  CHECK(fit_scale(cube, View{0, 0}, ImageSize{800, 600}) == doctest::Approx(0.9 * 1.4));
  // A tall box seen from the side is limited by its height: 1.4 * 1 / 4 (width 1, height 4).
  const Bounds tall{{0, 0, 0}, {1, 1, 4}};
  CHECK(fit_scale(tall, View{0, 0}, ImageSize{800, 600}) == doctest::Approx(0.9 * 1.4 / 4));
}

TEST_CASE("pixels classify by hue: shaded kinds keep their kind, greys have none") {
  for (RenderKind k : {RenderKind::FacePlus, RenderKind::FaceMinus, RenderKind::InnerEdge,
                       RenderKind::BoundaryEdge, RenderKind::Failure}) {
    const Rgb c = kind_colour(k);
    CHECK(nearest_kind(c) == k);
    CHECK(nearest_kind({c.r / 2, c.g / 2, c.b / 2}) == k);  // in shadow
  }
  CHECK_FALSE(nearest_kind({255, 255, 255}));
  CHECK_FALSE(nearest_kind({0, 0, 0}));
  CHECK_FALSE(nearest_kind(kind_colour(RenderKind::Straight)));
  CHECK_FALSE(nearest_kind(kind_colour(RenderKind::Other)));
  CHECK_FALSE(nearest_kind({0, 200, 200}));  // cyan: no kind's hue
}

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST_CASE("a certifier report names its failed elements and their partners") {
  const std::string path = temp_file("bzg_render_report.json",
                                     R"({"failures": [{"element": 7, "check": "regularity"},
                       {"element": 3, "check": "facet", "witness": {"other_element": 9}},
                       {"element": null, "check": "conformance"}]})");
  CHECK(reported_elements(path) == std::set<std::size_t>{3, 7, 9});
  const std::string not_json = temp_file("bzg_render_not_json.json", "{\"failures\": [");
  CHECK_THROWS_AS(reported_elements(not_json), bzg::InputError);
  const std::string no_failures = temp_file("bzg_render_no_failures.json", "{\"elements\": 3}");
  CHECK_THROWS_AS(reported_elements(no_failures), bzg::InputError);
  CHECK_THROWS_AS(reported_elements("/nonexistent/report.json"), bzg::InputError);
  for (const auto& p : {path, not_json, no_failures}) std::filesystem::remove(p);
}

namespace {

// Two linear tetrahedra in an entity grouped "Face -n" (tags 1, 2), one quadratic
// tetrahedron in "Straight" (tag 5) and one linear one in an ungrouped entity (tag 8).
void add_test_model() {
  gmsh::model::add("kinds");
  const auto add = [&](int entity, const std::string& group, std::vector<std::size_t> tags,
                       int order) {
    gmsh::model::addDiscreteEntity(3, entity);
    const int type = gmsh::model::mesh::getElementType("Tetrahedron", order);
    std::string name;
    int dim = 0, got = 0, n = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, got, n, local, primary);
    std::vector<std::size_t> node_tags, element_nodes;
    for (std::size_t e = 0; e < tags.size(); ++e)
      for (int k = 0; k < n; ++k) {
        node_tags.push_back(100 * static_cast<std::size_t>(entity) + node_tags.size());
        element_nodes.push_back(node_tags.back());
      }
    std::vector<double> coords;
    for (std::size_t i = 0; i < node_tags.size(); ++i)
      for (int j = 0; j < 3; ++j)
        coords.push_back(local[3 * (i % static_cast<std::size_t>(n)) + j]);
    gmsh::model::mesh::addNodes(3, entity, node_tags, coords);
    gmsh::model::mesh::addElementsByType(entity, type, tags, element_nodes);
    if (group.empty()) return;
    gmsh::model::addPhysicalGroup(3, {entity}, entity);
    gmsh::model::setPhysicalName(3, entity, group);
  };
  add(1, "Face -n", {1, 2}, 1);
  add(2, "Straight", {5}, 2);
  add(3, "", {8}, 1);
}

}  // namespace

TEST_CASE("a mesh's elements sort into kinds by group name; reported ones are failures") {
  bzg::GmshSession session;
  add_test_model();
  std::string bad;
  const KindSelection all = *parse_kind_list("face,inner-edge,boundary-edge,straight,other", bad);
  const Scene s = classify_current_model(all, {2, 8, 42});
  CHECK(s.drawn[index(RenderKind::FaceMinus)] == 1);
  CHECK(s.drawn[index(RenderKind::Failure)] == 2);
  CHECK(s.drawn[index(RenderKind::Straight)] == 1);
  CHECK(s.drawn[index(RenderKind::Other)] == 0);
  CHECK(s.failures_missing == std::set<std::size_t>{42});
  CHECK(s.volume_elements() == 4);
  // The straight quadratic tetrahedron is drawn as its 4 corners (Gmsh lists them first).
  REQUIRE(s.straight_corners.size() == 4);
  CHECK(s.straight_corners == std::vector<std::size_t>{200, 201, 202, 203});

  const Scene faces = classify_current_model(*parse_kind_list("face", bad), {});
  CHECK(faces.drawn[index(RenderKind::FaceMinus)] == 2);
  CHECK(faces.left_out == 2);
  REQUIRE(faces.blocks.size() == 1);
  CHECK(faces.blocks[0].tags == std::vector<std::size_t>{1, 2});
  CHECK(faces.blocks[0].nodes.size() == 8);

  // Every element has its corner (0, 0, 0) on the near side of x = 0.5, none of x = -0.5.
  Scene near = s;
  drop_beyond_slice(near, Slice{0, 0.5});
  CHECK(near.beyond_slice == 0);
  CHECK(near.blocks.size() == s.blocks.size());
  Scene far = s;
  drop_beyond_slice(far, Slice{0, -0.5});
  CHECK(far.beyond_slice == 4);
  CHECK(far.drawn == std::array<std::size_t, kRenderKinds>{});
  CHECK(far.blocks.empty());
  CHECK(far.straight_corners.empty());
  CHECK(far.volume_elements() == 4);
  gmsh::model::remove();
}
