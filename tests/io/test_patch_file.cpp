// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>

#include <string>

#include "certify/io/input_error.h"
#include "certify/io/patch_file.h"

using namespace bzg;

namespace {
std::string error_of(const std::string& text, bool bpt = false) {
  try {
    if (bpt)
      parse_bpt(text, "in.bpt");
    else
      parse_bv(text, "in.bv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("kind 3: a triangular patch in row-ascending order") {
  const PatchFile f = parse_bv("3 2\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n0 2 0.5\n", "t.bv");
  REQUIRE(f.records.size() == 1);
  const RawPatch& r = f.records[0];
  CHECK(r.kind == PatchKind::Triangle);
  CHECK(r.degree_u == 2);
  CHECK(r.points.size() == 6);
  CHECK(r.points[5][2] == mpq_class(1, 2));
  CHECK(r.line == 1);
}

TEST_CASE("kinds 4 and 5: tensor-product patches, row-major") {
  const PatchFile f = parse_bv("4 1\n0 0 0\n0 1 0\n1 0 0\n1 1 1\n5\n1 2\n0 0 0\n0 1 0\n0 2 0\n"
                               "1 0 0\n1 1 0\n1 2 0.25\n",
                               "t.bv");
  REQUIRE(f.records.size() == 2);
  CHECK(f.records[0].kind == PatchKind::TensorSquare);
  CHECK(f.records[0].degree_v == 1);
  CHECK(f.records[1].kind == PatchKind::Tensor);
  CHECK(f.records[1].degree_u == 1);
  CHECK(f.records[1].degree_v == 2);
  CHECK(f.records[1].points.size() == 6);
  CHECK(f.records[1].line == 6);
  CHECK(f.records[1].points[5][2] == mpq_class(1, 4));
}

TEST_CASE("kind 1: a polyhedron with triangles and quads") {
  const PatchFile f = parse_bv("1\n4 2\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n", "p.bv");
  REQUIRE(f.records.size() == 1);
  CHECK(f.records[0].kind == PatchKind::Polyhedron);
  CHECK(f.records[0].faces.size() == 2);
  CHECK(f.records[0].faces[1] == std::vector<std::size_t>{0, 1, 2, 3});
}

TEST_CASE("Group lines name the patches after them") {
  const PatchFile f =
      parse_bv("3 1\n0 0 0\n1 0 0\n0 1 0\nGroup 4 top lid\n3 1\n0 0 1\n1 0 1\n0 1 1\n", "g.bv");
  REQUIRE(f.groups.size() == 1);
  CHECK(f.groups[0].id == "4");
  CHECK(f.groups[0].name == "top lid");
  CHECK_FALSE(f.records[0].group.has_value());
  CHECK(f.records[1].group == std::optional<std::size_t>(0));
}

TEST_CASE("bpt: a count, then degree lines and points") {
  std::string text = "1\n3 3\n";
  for (int i = 0; i < 16; ++i) text += std::to_string(i) + " 0 0.5\n";
  const PatchFile f = parse_bpt(text, "t.bpt");
  REQUIRE(f.records.size() == 1);
  CHECK(f.records[0].points.size() == 16);
  CHECK(f.records[0].points[15][0] == 15);
  CHECK(error_of(text + "7\n", true).find("in.bpt:19: unexpected '7' after the last of 1") == 0);
}

TEST_CASE("errors say file and line in one line") {
  CHECK(error_of("") == "in.bv:1: no patches in the file");
  CHECK(error_of("3 1\n0 0 0\n1 0 0\n0 1") ==
        "in.bv:4: unexpected end of file: expected z of point 3 of 3 of the kind-3 patch at line 1");
  CHECK(error_of("3 1\n0 0 0\n1 0 0\n0 1 x\n").find("in.bv:4: z of point 3") == 0);
  CHECK(error_of("\n\n9 1 1\n").find("in.bv:3: patch kind 9 (PN triangles) is not supported") == 0);
  CHECK(error_of("10 1 1 1 1\n").find("in.bv:1: patch kind 10 (PN quads)") == 0);
  CHECK(error_of("5 20 20\n").find("in.bv:1: the kind-5 patch at line 1 has triangle degree 40") == 0);
  CHECK(error_of("1\n3 1\n0 0 0\n1 0 0\n0 1 0\n5 0 1 2 0 1\n").find("maximum 4") !=
        std::string::npos);
  CHECK(error_of("1\n3 1\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").find("in.bv:6: corner count of face 1") == 0);
  CHECK(error_of("1\n3 1\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").find("must be 3 or 4") !=
        std::string::npos);
  CHECK(error_of("0 0 0\n").find("in.bv:1: unknown patch kind 0") == 0);
  CHECK(error_of(std::string("3 1\n\x01", 6)).find("in.bv:2: not a text file (byte 0x01)") == 0);
  for (const std::string& e : {error_of(""), error_of("3 1\n0 nan 0\n")})
    CHECK(e.find('\n') == std::string::npos);
}

TEST_CASE("read_patch_file chooses the format by extension and reports unreadable files") {
  CHECK_THROWS_AS(read_patch_file("/nonexistent/x.bv"), InputError);
  CHECK(read_patch_file(std::string(BZG_FIXTURES) + "/teapot.bpt").records.size() == 32);
  CHECK(read_patch_file(std::string(BZG_FIXTURES) + "/bicubic.bv").groups.size() == 1);
}
