// SPDX-License-Identifier: AGPL-3.0-or-later
// The native .msh reader (certify/io/msh_file.h) on files written here byte by byte from the
// Gmsh reference manual's description of MSH 2.2 and 4.1 (ASCII and binary): what it reads is
// what was written, and every malformed or cut file is refused with an InputError. Agreement
// with the Gmsh SDK's own reading is in test_gmsh.cpp.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "certify/io/bulk_vector.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_element_types.h"
#include "certify/io/msh_file.h"
#include "tests/support/temp_file.h"

namespace {

// Two order-2 tetrahedra (type 11) sharing the face 1 2 3, one triangle (type 2), one hexahedron
// (type 5), node tags 10..23 (not from 1, not dense from 0). Coordinates that need all 53 bits.
constexpr int kTet10 = 11;
constexpr int kNodes = 14;
double coordinate(int node, int c) { return (node + 1) * 0.1 + c / 3.0 - 1e-300 * (c == 2); }
std::size_t node_tag(int node) { return static_cast<std::size_t>(10 + node); }
const std::vector<std::vector<int>> kTets = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9},
                                             {1, 2, 3, 10, 11, 12, 13, 4, 5, 6}};

struct Bytes {
  std::string s;
  Bytes& text(const std::string& t) {
    s += t;
    return *this;
  }
  template <class T>
  Bytes& raw(T v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// $MeshFormat: version, file type, data size 8, and in binary files the byte-order integer 1.
Bytes mesh_format(const char* version, bool binary) {
  Bytes b;
  b.text("$MeshFormat\n").text(version).text(binary ? " 1 8\n" : " 0 8\n");
  if (binary) b.raw<std::int32_t>(1).text("\n");
  return b;
}

std::string v41(bool binary) {
  Bytes b = mesh_format("4.1", binary);
  b.text("$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n$Entities\n");
  using U = std::uint64_t;
  using I = std::int32_t;
  // A surface entity and two volume entities, those of the element blocks (Gmsh refuses a
  // block in an entity it does not know); volume 1's four physical tags are the bytes of
  // "\n$EndEntities\n\0\0".
  const char marker[17] = "\n$EndEntities\n\0";
  std::array<I, 4> physical{};
  std::memcpy(physical.data(), marker, sizeof physical);
  if (binary) {
    const auto plain_entity = [&](I tag) {
      b.raw<I>(tag);
      for (int c = 0; c < 6; ++c) b.raw<double>(c);
      b.raw<U>(0).raw<U>(0);  // no physical tags, no bounding entities
    };
    b.raw<U>(0).raw<U>(0).raw<U>(1).raw<U>(2);
    plain_entity(1);
    b.raw<I>(1);
    for (int c = 0; c < 6; ++c) b.raw<double>(c);
    b.raw<U>(4);
    for (I p : physical) b.raw<I>(p);
    b.raw<U>(0);
    plain_entity(2);
    b.text("\n$EndEntities\n$Nodes\n");
  } else {
    b.text("0 0 1 2\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 4");
    for (I p : physical) b.text(" " + std::to_string(p));
    b.text(" 0\n2 0 0 0 1 1 1 0 0\n$EndEntities\n$Nodes\n");
  }
  if (binary) {
    b.raw<U>(1).raw<U>(kNodes).raw<U>(10).raw<U>(23);
    b.raw<I>(3).raw<I>(1).raw<I>(1).raw<U>(kNodes);  // parametric: u v w per node, skipped
    for (int n = 0; n < kNodes; ++n) b.raw<U>(node_tag(n));
    for (int n = 0; n < kNodes; ++n) {
      for (int c = 0; c < 3; ++c) b.raw<double>(coordinate(n, c));
      for (int c = 0; c < 3; ++c) b.raw<double>(-7);
    }
    b.text("\n$EndNodes\n$Elements\n");
    b.raw<U>(3).raw<U>(4).raw<U>(1).raw<U>(4);
    b.raw<I>(3).raw<I>(1).raw<I>(kTet10).raw<U>(2);
    for (std::size_t e = 0; e < 2; ++e) {
      b.raw<U>(e + 1);
      for (int n : kTets[e]) b.raw<U>(node_tag(n));
    }
    b.raw<I>(2).raw<I>(1).raw<I>(2).raw<U>(1).raw<U>(3).raw<U>(10).raw<U>(11).raw<U>(12);
    b.raw<I>(3).raw<I>(2).raw<I>(5).raw<U>(1).raw<U>(4);
    for (int n = 0; n < 8; ++n) b.raw<U>(node_tag(n));
    return b.text("\n$EndElements\n").s;
  }
  b.text("1 14 10 23\n3 1 1 14\n");
  for (int n = 0; n < kNodes; ++n) b.text(std::to_string(node_tag(n)) + "\n");
  for (int n = 0; n < kNodes; ++n)
    b.text(number(coordinate(n, 0)) + " " + number(coordinate(n, 1)) + " " +
           number(coordinate(n, 2)) + " -7 -7 -7\n");
  b.text("$EndNodes\n$Elements\n3 4 1 4\n3 1 11 2\n");
  for (std::size_t e = 0; e < 2; ++e) {
    b.text(std::to_string(e + 1));
    for (int n : kTets[e]) b.text(" " + std::to_string(node_tag(n)));
    b.text("\n");
  }
  b.text("2 1 2 1\n3 10 11 12\n3 2 5 1\n4");
  for (int n = 0; n < 8; ++n) b.text(" " + std::to_string(node_tag(n)));
  return b.text("\n$EndElements\n").s;
}

std::string v22(bool binary) {
  Bytes b = mesh_format("2.2", binary);
  b.text("$EndMeshFormat\n$Nodes\n14\n");
  using I = std::int32_t;
  for (int n = 0; n < kNodes; ++n) {
    if (binary) {
      b.raw<I>(static_cast<I>(node_tag(n)));
      for (int c = 0; c < 3; ++c) b.raw<double>(coordinate(n, c));
    } else {
      b.text(std::to_string(node_tag(n)) + " " + number(coordinate(n, 0)) + " " +
             number(coordinate(n, 1)) + " " + number(coordinate(n, 2)) + "\n");
    }
  }
  b.text(binary ? "\n$EndNodes\n$Elements\n4\n" : "$EndNodes\n$Elements\n4\n");
  if (binary) {
    b.raw<I>(kTet10).raw<I>(2).raw<I>(2);
    for (I e = 0; e < 2; ++e) {
      b.raw<I>(e + 1).raw<I>(99).raw<I>(1);
      for (int n : kTets[static_cast<std::size_t>(e)]) b.raw<I>(static_cast<I>(node_tag(n)));
    }
    b.raw<I>(2).raw<I>(1).raw<I>(0).raw<I>(3).raw<I>(10).raw<I>(11).raw<I>(12);
    b.raw<I>(5).raw<I>(1).raw<I>(0).raw<I>(4);
    for (int n = 0; n < 8; ++n) b.raw<I>(static_cast<I>(node_tag(n)));
    return b.text("\n$EndElements\n").s;
  }
  for (std::size_t e = 0; e < 2; ++e) {
    b.text(std::to_string(e + 1) + " 11 2 99 1");
    for (int n : kTets[e]) b.text(" " + std::to_string(node_tag(n)));
    b.text("\n");
  }
  b.text("3 2 0 10 11 12\n4 5 0");
  for (int n = 0; n < 8; ++n) b.text(" " + std::to_string(node_tag(n)));
  return b.text("\n$EndElements\n").s;
}

std::string write_temp(const std::string& content) {
  static const bzg::test::TempFile file{
      std::filesystem::temp_directory_path() /
      ("bzg_test_msh_reader_" + std::to_string(::getpid()) + ".msh")};
  std::ofstream(file.path, std::ios::binary | std::ios::trunc) << content;
  return file.path.string();
}

std::string refusal(const std::string& content) {
  const std::string path = write_temp(content);
  try {
    bzg::read_msh(path);
  } catch (const bzg::InputError& e) {
    const std::string what = e.what();
    return what.substr(path.size());
  }
  return "read without error";
}

void check_the_written_mesh(const bzg::MshFile& m) {
  REQUIRE(m.coordinates.size() == kNodes);
  REQUIRE(m.tetrahedra.size() == 1);
  const bzg::MshTetrahedra& block = m.tetrahedra[0];
  CHECK(block.type.gmsh_type == kTet10);
  CHECK(block.type.name == "Tetrahedron 10");
  CHECK(block.type.num_nodes == 10);
  CHECK(std::vector<std::size_t>(block.tags.begin(), block.tags.end()) == std::vector<std::size_t>{1, 2});
  REQUIRE(block.nodes.size() == 20);
  for (std::size_t e = 0; e < 2; ++e)
    for (std::size_t k = 0; k < 10; ++k)
      for (int c = 0; c < 3; ++c)  // bit for bit: the decimal has 17 digits, the read rounds
        CHECK(m.coordinates[block.nodes[10 * e + k]][static_cast<std::size_t>(c)] ==
              coordinate(kTets[e][k], c));
  // Gmsh's order-2 node order: corners, then the edges 01, 12, 20, 30, 32, 31 (midpoints).
  const std::vector<double> expected = {0, 0, 0,   1, 0, 0,   0, 1, 0,   0, 0, 1,   0.5, 0, 0,
                                        0.5, 0.5, 0, 0, 0.5, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 0, 0.5};
  CHECK(block.type.local_coords == expected);
  CHECK(m.surface_triangles == 1);
  REQUIRE(m.other_volume_elements.size() == 1);
  CHECK(m.other_volume_elements[0] == std::pair<std::string, std::size_t>{"Hexahedron 8", 1});
}

}  // namespace

TEST_CASE("the native .msh reader reads back what was written, in all four variants") {
  for (bool binary : {false, true}) {
    CAPTURE(binary);
    check_the_written_mesh(bzg::read_msh(write_temp(v41(binary))));
    check_the_written_mesh(bzg::read_msh(write_temp(v22(binary))));
  }
}

TEST_CASE("every cut of a .msh file is refused, in all four variants") {
  for (bool binary : {false, true})
    for (const std::string& file : {v41(binary), v22(binary)}) {
      CAPTURE(binary);
      CAPTURE(file.substr(0, 20));
      const std::size_t complete = file.rfind("$EndElements") + std::strlen("$EndElements");
      int refused = 0;
      for (std::size_t length = 0; length < complete; ++length) {
        const std::string why = refusal(file.substr(0, length));
        refused += why != "read without error";
        if (why == "read without error") CAPTURE(length);
      }
      CHECK(refused == static_cast<int>(complete));
      CHECK(refusal(file.substr(0, complete)) == "read without error");
    }
}

TEST_CASE("malformed .msh files get one line naming the file and the line") {
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";
  const auto elements = [](const std::string& body) { return "$Elements\n1 1 1 1\n" + body + "$EndElements\n"; };
  CHECK(refusal("$MeshFormat\n4 0 8\n$EndMeshFormat\n") ==
        ":2: MSH version 4 is not supported (2.2 and 4.1 are; Gmsh converts: gmsh FILE -save -format msh41)");
  CHECK(refusal("$MeshFormat\n4.1 0 4\n$EndMeshFormat\n") == ":2: data size 4 is not supported (8 is)");
  CHECK(refusal("solid cube\n") == ":1: not a Gmsh .msh file: it does not begin with $MeshFormat");
  CHECK(refusal(head + "$Nodes\n1 1 1 1\n3 1 0 1\n1\n0 0 x\n$EndNodes\n") ==
        ":8: expected a coordinate, found 'x'");
  // A count that lies is refused before it is allocated.
  CHECK(refusal(head + "$Nodes\n1 1 1 1\n3 1 0 1152921504606846976\n1\n0 0 0\n$EndNodes\n") ==
        ":6: a node block claims more nodes than the file holds");
  CHECK(refusal(head + nodes + elements("3 1 999 1\n1 1 2 3 4\n")) ==
        ":18: element type 999 is not a Gmsh element type");
  CHECK(refusal(head + nodes + elements("3 1 4 1\n1 1 2 3 9\n")) ==
        ":19: element 1 uses node 9, which is not in the file");
  // A curve, a surface and a volume entity, each tag 1 (the nodes are in volume 1).
  const std::string entities =
      "$Entities\n0 1 1 1\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n";
  CHECK(refusal(head + entities + nodes +
                "$Elements\n2 2 1 2\n1 1 1 1\n1 9\n3 1 4 1\n2 1 2 3 4\n$EndElements\n") ==
        ":25: element 1 uses node 9, which is not in the file");  // a line element, too
  CHECK(refusal(head + nodes + elements("3 1 87 1\n1 1\n")) ==
        ":18: element type 87 (Tetrahedron 1) is not a mesh element");
  CHECK(refusal(head + "$Nodes\n1 5 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n") ==
        ":14: the header says 5 nodes, the blocks hold 4");
  CHECK(refusal(head + nodes + "$Elements\n1 2 1 2\n3 1 4 1\n1 1 2 3 4\n$EndElements\n") ==
        ":19: the header says 2 elements, the blocks hold 1");
  CHECK(refusal(head + "$Nodes\n1 4 1 3\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n") ==
        ":10: node tag 4 is outside the header's range 1 to 3");
  CHECK(
      refusal("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$ParametricNodes\n0\n$EndParametricNodes\n") ==
      ":4: MSH 2.2's $ParametricNodes is not read (save without Mesh.SaveParametric, or as 4.1)");
  CHECK(refusal(head + "$Nodes\n1 2 1 1\n3 1 0 2\n1\n1\n0 0 0\n1 0 0\n$EndNodes\n" +
                elements("3 1 4 1\n1 1 1 1 1\n")) == ": node tag 1 occurs twice");
  CHECK(refusal(head + entities + nodes + elements("2 1 2 1\n1 1 2 3\n")) ==
        ": no tetrahedra in the mesh");
  // A block of tetrahedra that declares none adds none (from review: it made "0 tetrahedra").
  CHECK(refusal(head + entities + nodes +
                "$Elements\n2 1 1 1\n2 1 2 1\n1 1 2 3\n3 1 4 0\n$EndElements\n") ==
        ": no tetrahedra in the mesh");
  // Element blocks that Gmsh 4.8 refuses: in an entity that neither $Entities nor a node block
  // declares, or of another dimension than their elements (with the Gmsh SDK in test_gmsh.cpp).
  const std::string undeclared =
      ", which neither $Entities nor a node block declares: Gmsh 4.8 refuses the file";
  const std::string other_dimension =
      ": Gmsh 4.8 refuses the file (it adds elements only to entities of their dimension)";
  CHECK(refusal(head + nodes + elements("3 7 4 1\n1 1 2 3 4\n")) ==
        ":18: a block of elements in entity 7 of dimension 3" + undeclared);
  CHECK(refusal(head + entities + nodes + elements("3 7 4 1\n1 1 2 3 4\n")) ==
        ":24: a block of elements in entity 7 of dimension 3" + undeclared);
  CHECK(refusal(head + nodes + elements("2 1 2 1\n1 1 2 3\n")) ==
        ":18: a block of elements in entity 1 of dimension 2" + undeclared);
  CHECK(refusal(head + entities + nodes + elements("2 1 4 1\n1 1 2 3 4\n")) ==
        ":24: a block of Tetrahedron 4 elements in entity 1 of dimension 2" + other_dimension);
  CHECK(refusal(head + nodes +
                "$Elements\n2 2 1 2\n3 1 4 1\n1 1 2 3 4\n3 1 2 1\n2 1 2 3\n$EndElements\n") ==
        ":20: a block of Triangle 3 elements in entity 1 of dimension 3" + other_dimension);
  CHECK(refusal(head + nodes) == ": no $Elements section (truncated file?)");
  CHECK(refusal(head + nodes + "$Comments\nno end\n") ==
        ":17: truncated file: it ends inside $Comments");
  CHECK(refusal(head + nodes + elements("3 1 4 1\n1 1 2 3 4 5\n")) ==
        ":19: expected $EndElements");
}

TEST_CASE("binary files: sections before $Elements are read by structure or refused") {
  // v41(true) holds an $Entities section whose physical tags spell "\n$EndEntities\n": read by
  // its structure, the marker's bytes inside the data do not end it (the round trip above).
  std::string file = v41(true);
  const std::size_t nodes = file.find("$Nodes\n");
  file.insert(nodes, "$Junk\n1\n$EndJunk\n");
  CHECK(refusal(file) ==
        ": section $Junk before $Elements in a binary file cannot be skipped safely (save as ASCII) (byte " +
            std::to_string(nodes + std::strlen("$Junk\n")) + ")");
  // After $Elements, an unknown section is skipped as in ASCII files.
  check_the_written_mesh(bzg::read_msh(write_temp(v41(true) + "$Junk\n1\n$EndJunk\n")));
}

TEST_CASE("sections Gmsh would read as nodes or elements are refused, not skipped") {
  // From review: Gmsh 4.8 matches section names by prefix, so "$NodesX", "$ElementsX" or
  // "$Elements " (a trailing space) are nodes or elements to it; skipped here, the certifier
  // certified another mesh than Gmsh's.
  const std::string v4 = v41(false), v2 = v22(false);
  CHECK(refusal(v4 + "$ElementsX\n1 1 1 1\n3 1 4 1\n9 10 11 12 13\n$EndElementsX\n").find(
            "section $ElementsX: Gmsh reads it as nodes or elements") != std::string::npos);
  CHECK(refusal(v4 + "$Elements \n$EndElements \n").find("a second $Elements section") !=
        std::string::npos);
  std::string between = v4;
  between.insert(between.find("$Elements\n"), "$NodesX\n0\n$EndNodesX\n");
  CHECK(refusal(between).find("section $NodesX: Gmsh reads it") != std::string::npos);
  CHECK(refusal(v2 + "$ELM\n0\n$ENDELM\n").find("section $ELM: Gmsh reads it") != std::string::npos);
  CHECK(refusal(v41(true) + "$ElementsX\n$EndElementsX\n").find("section $ElementsX: Gmsh reads it") !=
        std::string::npos);
  // MSH 2: Gmsh reads nodes and elements even inside an unknown section.
  CHECK(refusal(v2 + "$Comments\n$Elements\n0\n$EndElements\n$EndComments\n")
            .find("a line $Elements inside an unknown section") != std::string::npos);
  // Names that only look alike are other sections, skipped as before.
  check_the_written_mesh(bzg::read_msh(write_temp(v4 + "$NodeData\n1\n$EndNodeData\n")));
  check_the_written_mesh(bzg::read_msh(write_temp(v2 + "$ElementData\n1\n$EndElementData\n")));
}

namespace {

// `file` with `blanks` after the section marker on line `index` (counted from 0) alone, or after
// every marker when index is npos. ASCII files only: a binary block can hold a "$" line's bytes.
std::string with_blanks(const std::string& file, std::size_t index, const std::string& blanks) {
  std::string out;
  std::size_t marker = 0;
  for (std::size_t begin = 0; begin < file.size();) {
    const std::size_t end = std::min(file.find('\n', begin), file.size());
    out += file.substr(begin, end - begin);
    if (file[begin] == '$' && (index == std::string::npos || marker++ == index)) out += blanks;
    out += file.substr(end, 1);
    begin = end + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("blanks after section markers: read as Gmsh 4.8 reads them, or refused") {
  const std::string v4 = v41(false), v2 = v22(false);
  const std::size_t markers = 10, markers_v2 = 6;  // in v41(false) and v22(false)
  const std::size_t every = std::string::npos;
  REQUIRE(with_blanks(v4, every, " ").size() == v4.size() + markers);
  REQUIRE(with_blanks(v2, every, " ").size() == v2.size() + markers_v2);
  for (const std::string blanks : {" ", "\t", " \t "}) {
    CAPTURE(blanks.size());
    // The same blanks after a section's opening and end lines: Gmsh's MSH 4 reader ends the
    // section at "$End" and the opening line's text, so it reads the whole mesh.
    check_the_written_mesh(bzg::read_msh(write_temp(with_blanks(v4, every, blanks))));
    // Blanks after one of the two alone: Gmsh skips to the end of the file looking for the end
    // line, and reads no later section (test_gmsh.cpp); refused, naming the line. Except for
    // $Elements, the last two markers: Gmsh has read the mesh by then, and so has the reader.
    for (std::size_t m = 0; m < markers; ++m) {
      CAPTURE(m);
      if (m + 2 >= markers) {
        check_the_written_mesh(bzg::read_msh(write_temp(with_blanks(v4, m, blanks))));
        continue;
      }
      const std::string why = refusal(with_blanks(v4, m, blanks));
      const bool opening = m % 2 == 0;
      CHECK(why.find(std::string("with the trailing blanks of its opening line (spaces, tabs, a "
                                 "carriage return: ") +
                     (opening ? std::to_string(blanks.size()) + "), found 0"
                              : "0), found " + std::to_string(blanks.size()))) !=
            std::string::npos);
    }
    // MSH 2: Gmsh's reader ends a section at the next "$" line; blanks after either are read.
    check_the_written_mesh(bzg::read_msh(write_temp(with_blanks(v2, every, blanks))));
    for (std::size_t m = 0; m < markers_v2; ++m) {
      CAPTURE(m);
      check_the_written_mesh(bzg::read_msh(write_temp(with_blanks(v2, m, blanks))));
    }
  }
  // In a binary file, as in ASCII: the same blanks after $Nodes and $EndNodes, or refused.
  const auto replace = [](std::string file, const std::string& from, const std::string& to) {
    const std::size_t at = file.find(from);
    REQUIRE(at != std::string::npos);
    return file.replace(at, from.size(), to);
  };
  const std::string binary = v41(true);
  const std::string opened = replace(binary, "\n$Nodes\n", "\n$Nodes \n");
  check_the_written_mesh(
      bzg::read_msh(write_temp(replace(opened, "\n$EndNodes\n", "\n$EndNodes \n"))));
  CHECK(refusal(opened).find(
            "expected $EndNodes with the trailing blanks of its opening line (spaces, tabs, a "
            "carriage return: 1), found 0") != std::string::npos);
  // The format on the opening line itself: Gmsh reads it from the next line.
  CHECK(refusal("$MeshFormat 4.1 0 8\n$EndMeshFormat\n") ==
        ":1: $MeshFormat must be alone on its line (Gmsh reads the format from the next line)");
}

TEST_CASE("post-processing sections before $Elements are refused: Gmsh reads no elements then") {
  // Gmsh 4.8 stops reading the mesh at $NodeData, $ElementData or $ElementNodeData (prefixes);
  // with the Gmsh SDK in test_gmsh.cpp.
  for (const std::string& file : {v41(false), v22(false), v41(true), v22(true)})
    for (const std::string name : {"NodeData", "ElementData", "ElementNodeData", "ElementDataX"}) {
      CAPTURE(file.substr(0, 20));
      CAPTURE(name);
      const std::string section = "$" + name + "\n1\n$End" + name + "\n";
      for (const std::string before : {"$Nodes\n", "$Elements\n"}) {
        std::string early = file;
        const std::size_t at = early.find(before);
        early.insert(at, section);
        const bool binary = file.find(" 1 8\n") != std::string::npos;
        const std::size_t line =
            1 + static_cast<std::size_t>(std::count(early.begin(), early.begin() + at, '\n'));
        CHECK(refusal(early) ==
              (binary ? ": section $" : ":" + std::to_string(line) + ": section $") + name +
                  " before $Elements: Gmsh stops reading the mesh there (it reads no "
                  "elements)" +
                  (binary ? " (byte " + std::to_string(at) + ")" : ""));
      }
      check_the_written_mesh(bzg::read_msh(write_temp(file + section)));
    }
  // MSH 2: a "$" line inside an unknown section is a section to Gmsh.
  std::string hidden = v22(false);
  hidden.insert(hidden.find("$Elements\n"), "$Comments\n$NodeData\n$EndComments\n");
  CHECK(refusal(hidden).find("section $NodeData before $Elements") != std::string::npos);
  check_the_written_mesh(
      bzg::read_msh(write_temp(v22(false) + "$Comments\n$NodeData\n$EndComments\n")));
}

TEST_CASE("section lines as Gmsh 4.8's loop reads them: first column, carriage returns, length") {
  // From review: each of these made Gmsh read no elements while the certifier read the mesh.
  const std::string v4 = v41(false), v2 = v22(false);
  const auto replaced = [](std::string file, const std::string& from, const std::string& to) {
    const std::size_t at = file.find(from);
    REQUIRE(at != std::string::npos);
    return file.replace(at, from.size(), to);
  };
  for (const std::string& file : {v4, v2}) {
    CHECK(refusal(replaced(file, "\n$EndNodes\n", "\n  $EndNodes\n"))
              .find("expected $EndNodes at the start of a line (Gmsh reads no indented section "
                    "line)") != std::string::npos);
    CHECK(refusal(replaced(file, "\n$Nodes\n", "\n\t$Nodes\n"))
              .find("a section line must start its line (Gmsh reads no indented section line)") !=
          std::string::npos);
    CHECK(refusal(" " + file).find("expected $MeshFormat at the start of a line") !=
          std::string::npos);
    // A section end hidden in a long comment line: Gmsh reads lines in pieces of 1,023.
    const std::string hidden =
        "$Comments\n" + std::string(1023, 'x') + "$EndComments\n$EndComments\n";
    CHECK(refusal(replaced(file, "$Nodes\n", hidden + "$Nodes\n"))
              .find("a line of more than 1022 characters where Gmsh looks for section lines") !=
          std::string::npos);
    // Blank lines between sections, and 1,022 characters, are read.
    check_the_written_mesh(bzg::read_msh(write_temp(
        replaced(file, "$Nodes\n",
                 "\n\n$Comments\n" + std::string(1022, 'x') + "\n$EndComments\n$Nodes\n"))));
  }
  // MSH 4.1: a carriage return on one of a section's two lines alone is one blank more.
  CHECK(refusal(replaced(v4, "\n$Nodes\n", "\n$Nodes\r\n"))
            .find("expected $EndNodes with the trailing blanks of its opening line (spaces, tabs, "
                  "a carriage return: 1), found 0") != std::string::npos);
  CHECK(refusal(replaced(v4, "\n$EndEntities\n", "\n$EndEntities\r\n"))
            .find("expected $EndEntities") != std::string::npos);
  // After $Elements Gmsh has the mesh: an end line that differs in blanks, or a last section
  // whose end never comes, only make it skip to the end of the file, as here.
  check_the_written_mesh(
      bzg::read_msh(write_temp(replaced(v4, "$EndElements\n", "$EndElements \n"))));
  check_the_written_mesh(bzg::read_msh(write_temp(v4 + "$Periodic \n0\n$EndPeriodic\n")));
  check_the_written_mesh(bzg::read_msh(write_temp(v2 + "$Comments\nno end\n")));
}

TEST_CASE("MSH 2.2: a repeated element tag or a value too many on a line is refused") {
  // Gmsh's MSH 2 reader keeps one element per tag, the last (test_gmsh.cpp): a repeated tag,
  // even a triangle's, would change the mesh.
  std::string ascii = v22(false);
  const std::size_t second = ascii.find("\n2 11 2 99 1");
  REQUIRE(second != std::string::npos);
  CHECK(refusal(std::string(ascii).replace(second + 1, 1, "1")) ==
        ": element tag 1 occurs twice (Gmsh's MSH 2 reader keeps only the last element of a tag)");
  const std::size_t triangle = ascii.find("\n3 2 0 10 11 12");
  REQUIRE(triangle != std::string::npos);
  CHECK(refusal(std::string(ascii).replace(triangle + 1, 1, "2"))
            .find("element tag 2 occurs twice") != std::string::npos);
  std::string binary = v22(true);
  const auto int32 = [](std::int32_t v) {
    return std::string(reinterpret_cast<const char*>(&v), 4);
  };
  const std::size_t tag2 = binary.find(int32(2) + int32(99) + int32(1));
  REQUIRE(tag2 != std::string::npos);
  CHECK(refusal(binary.replace(tag2, 4, int32(1))).find("element tag 1 occurs twice") !=
        std::string::npos);
  // A value too many: the self-describing records (type, number of tags) would read the rest
  // as other elements (from review: a tetrahedron and a phantom triangle, certified).
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  const std::string nodes = "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 0 -1\n$EndNodes\n";
  CHECK(refusal(head + nodes +
                "$Elements\n2\n1 4 2 0 1 1 2 3 4 5\n2 4 2 0 1 1 3 2 5\n$EndElements\n") ==
        ":14: element 1: more values on its line than a Tetrahedron 4 has");
  CHECK(refusal(head + "$Nodes\n2\n1 0 0 0 0\n2 1 0 0\n$EndNodes\n") ==
        ":6: node 1: more values on its line than x y z");
  // A record over two lines, as a token reader reads it, and blanks after one: read.
  const std::string split =
      head + nodes + "$Elements\n2\n1 4 2 0 1\n1 2 3 4 \t\n2 4 2 0 1 1 3 2 5\r\n$EndElements\n";
  CHECK(bzg::read_msh(write_temp(split)).tetrahedra.at(0).tags.size() == 2);
}

TEST_CASE("the element-type table is sorted and Gmsh's tetrahedra have the simplex node counts") {
  int tetrahedra = 0;
  for (int type = 1; type <= 200; ++type) {
    const bzg::GmshElementType* t = bzg::gmsh_element_type(type);
    if (t == nullptr) continue;
    CHECK(t->type == type);
    const std::string name = t->name;
    if (name.rfind("Tetrahedron ", 0) != 0 || t->order < 1) continue;
    const auto lattice_size = bzg::gmsh_tetrahedron_lattice(t->order).size();
    // Complete ones are named after their node count; incomplete ones have fewer.
    if (static_cast<std::size_t>(t->num_nodes) == lattice_size) ++tetrahedra;
    CHECK(static_cast<std::size_t>(t->num_nodes) <= lattice_size);
  }
  CHECK(tetrahedra == 10);  // orders 1 to 10
  CHECK(bzg::gmsh_element_type(0) == nullptr);
  CHECK(bzg::gmsh_element_type(201) == nullptr);
}

TEST_CASE("reserve_more grows a vector geometrically, as many small element blocks need") {
  // The reader reserves room block by block; one element at a time for 100,000 blocks must
  // not reallocate for each (it did, reserving exactly size() + more: quadratic time).
  bzg::BulkVector<std::size_t> v;
  int reallocations = 0;
  bool room = true;
  for (std::size_t i = 0; i < 100000; ++i) {
    const std::size_t capacity = v.capacity();
    bzg::reserve_more(v, 1);
    reallocations += v.capacity() != capacity ? 1 : 0;
    room = room && v.capacity() >= i + 1;
    v.push_back(i);
  }
  CHECK(room);
  CHECK(reallocations <= 20);  // doubling from 1 reaches 100,000 in 17 steps
  bzg::reserve_more(v, 0);
  CHECK(v.capacity() >= v.size());
}
