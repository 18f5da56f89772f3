// SPDX-License-Identifier: AGPL-3.0-or-later
// The native .msh reader: Gmsh's MSH 2.2 and 4.1 formats, ASCII and binary, as the Gmsh
// reference manual ("File formats") describes them. The $Nodes and $Elements sections are
// parsed; every other section is skipped. No Gmsh SDK: loading libgmsh and its OpenCASCADE
// libraries alone costs more than reading a 20,000-element mesh this way (issue 14), and the
// certifier's reading stays its own. tests/certify/test_gmsh.cpp reads every variant both ways
// (this reader, read_msh_with_gmsh) and compares.
#include "certify/io/msh_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>

#include "certify/io/file_data.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_cursor.h"
#include "certify/io/msh_element_types.h"
#include "certify/io/msh_entities.h"
#include "certify/io/msh_lines.h"
#include "certify/io/msh_raw_mesh.h"

namespace bzg {

namespace msh {
bool is_tetrahedron(const GmshElementType& t) {
  return t.dim == kVolumeDim && std::string_view(t.name).rfind("Tetrahedron", 0) == 0;
}

const GmshElementType& element_type(MshCursor& in, int type) {
  const GmshElementType* t = gmsh_element_type(type);
  if (t == nullptr) in.fail("element type " + std::to_string(type) + " is not a Gmsh element type");
  if (t->num_nodes == 0)
    in.fail("element type " + std::to_string(type) + " (" + t->name +
            ") has a variable number of nodes, which the certifier does not read");
  if (t->order == 0 && t->dim > 0)  // Gmsh's one-node types, not mesh elements (Gmsh refuses them)
    in.fail("element type " + std::to_string(type) + " (" + t->name + ") is not a mesh element");
  return *t;
}

std::optional<std::string> refused_element_block(const RawMesh& mesh, int dim, int tag,
                                                 const GmshElementType& t) {
  const std::string entity =
      "entity " + std::to_string(tag) + " of dimension " + std::to_string(dim);
  if (dim != t.dim)
    return "a block of " + std::string(t.name) + " elements in " + entity +
           ": Gmsh 4.8 refuses the file (it adds elements only to entities of their dimension)";
  if (mesh.entities.count({dim, tag}) == 0)
    return "a block of elements in " + entity +
           ", which neither $Entities nor a node block declares: Gmsh 4.8 refuses the file";
  return std::nullopt;
}

void count_other_element(const GmshElementType& t, RawMesh& mesh, std::size_t count) {
  if (t.dim == kVolumeDim && !is_tetrahedron(t)) mesh.other_volume[t.type] += count;
  if (t.dim == kSurfaceDim && std::string_view(t.name).rfind("Triangle", 0) == 0)
    mesh.surface_triangles += count;
}
}  // namespace msh

namespace {
using namespace msh;

constexpr std::size_t kMaxSectionName = 64;  // characters of a section line kept

enum class MshVersion { V2, V4 };

struct Header {
  MshVersion version = MshVersion::V4;
  bool binary = false;
};

// The line that ends a section opened by the line `opening`, as Gmsh 4.8 reads it.
// MSH 4: "$End" and the opening line's text after its "$", trailing blanks (and a carriage
// return: a CRLF opening line needs a CRLF end line, and the reverse) included: its
// reader skips to exactly that line, so a file whose "$Nodes " is ended by "$EndNodes", or whose
// "$MeshFormat " by "$EndMeshFormat", is read by Gmsh as if the rest were not there (no
// elements: checked with the Gmsh SDK in test_gmsh.cpp); such a file is refused here.
// MSH 2: its reader takes the next "$" line, whatever it says, as the end; here "$End" and the
// name, with trailing blanks allowed, a part of what it accepts.
struct SectionEnd {
  std::string marker;
  MshCursor::Blanks blanks = MshCursor::Blanks::exact;
};
SectionEnd section_end(std::string_view opening, bool v4) {
  if (v4) return {"$End" + std::string(opening.substr(1)), MshCursor::Blanks::exact};
  return {"$End" + std::string(without_trailing_blanks(opening).substr(1)),
          MshCursor::Blanks::trailing_allowed};
}

Header read_header(MshCursor& in) {
  const std::string_view first = in.token();
  if (first != "$MeshFormat") in.fail("not a Gmsh .msh file: it does not begin with $MeshFormat");
  const std::size_t first_at = static_cast<std::size_t>(first.data() - in.data().data());
  if (first_at > 0 && in.data()[first_at - 1] != '\n')
    in.fail("expected $MeshFormat at the start of a line (Gmsh reads no indented section line)");
  in.set_section("$MeshFormat");
  const std::size_t format_line = in.position();
  const std::string opening = "$MeshFormat" + std::string(in.marker_line());
  if (without_trailing_blanks(opening) != "$MeshFormat") {
    in.seek(format_line);
    in.fail("$MeshFormat must be alone on its line (Gmsh reads the format from the next line)");
  }
  const std::string_view version = in.token();
  Header h;
  if (version == "4.1")
    h.version = MshVersion::V4;
  else if (version == "2.2" || version == "2.1" || version == "2.0" || version == "2")
    h.version = MshVersion::V2;
  else
    in.fail("MSH version " + std::string(version) +
            " is not supported (2.2 and 4.1 are; Gmsh converts: gmsh FILE -save -format msh41)");
  const int file_type = in.number<int>("the file type (0 ASCII, 1 binary)");
  const int data_size = in.number<int>("the data size");
  if (file_type != 0 && file_type != 1) in.fail("file type must be 0 (ASCII) or 1 (binary)");
  h.binary = file_type == 1;
  if (data_size != static_cast<int>(sizeof(std::uint64_t)))
    in.fail("data size " + std::to_string(data_size) + " is not supported (8 is)");
  in.line();  // the rest of the format line
  if (h.binary) {
    in.set_binary(true);  // from here on, errors name a byte offset, not a line
    if (in.binary<std::int32_t>() != 1)
      in.fail("a binary .msh of the other byte order (its test integer is not 1)");
  }
  const SectionEnd end = section_end(opening, h.version == MshVersion::V4);
  in.expect_line(end.marker, end.blanks);
  return h;
}

// A count from the file as a reservation hint, capped: a corrupt count must not allocate (the
// reader's arrays are populated mappings, bulk_vector.h, so what is reserved is memory used).
// Every record takes at least `record_bytes` of what is left of the file, so what an honest
// file's hint asks for is what its records need: at most 4 bytes of memory per byte of file.
std::size_t capped(std::uint64_t count, const MshCursor& in, std::size_t record_bytes) {
  constexpr std::uint64_t kMaxHint = std::uint64_t{1} << 24;
  return static_cast<std::size_t>(std::min({count, kMaxHint, std::uint64_t{in.remaining() / record_bytes}}));
}

// The fewest bytes a node takes in the file: "t\nx y z\n" in ASCII (2 + 6; its tag and
// coordinates, 32 bytes, are kept), a tag and three doubles in binary.
std::size_t node_bytes(bool binary, std::size_t tag_bytes) {
  constexpr std::size_t kAsciiNode = 8;
  return binary ? tag_bytes + 3 * sizeof(double) : kAsciiNode;
}

BlocksHeader read_blocks_header(MshCursor& in, bool binary) {
  BlocksHeader h{};
  h.blocks = in.value<std::uint64_t>(binary, "the number of blocks");
  h.total = in.value<std::uint64_t>(binary, "the number of items");
  h.min_tag = in.value<std::uint64_t>(binary, "the smallest tag");
  h.max_tag = in.value<std::uint64_t>(binary, "the largest tag");
  return h;
}

void add_node(MshCursor& in, RawMesh& mesh, std::size_t tag, const std::array<double, 3>& xyz) {
  for (double c : xyz)
    if (!std::isfinite(c))
      in.fail("node " + std::to_string(tag) + " has a non-finite coordinate (" + std::to_string(c) +
              ")");
  mesh.node_tags.push_back(tag);
  mesh.coordinates.push_back(xyz);
}

// MSH 4.1: blocks of nodes by entity, each its tags then its coordinates (and parametric
// coordinates, one per dimension of the entity, skipped).
void read_nodes_v4(MshCursor& in, bool binary, RawMesh& mesh, const LineIndex& lines) {
  using Size = std::uint64_t;
  const BlocksHeader header = read_blocks_header(in, binary);
  const auto [blocks, total, min_tag, max_tag] = header;
  if (!binary && lines.parallel() && total >= kMinParallelLines &&
      read_node_section_by_lines(in, mesh, header, lines))
    return;
  const std::size_t hint = capped(total, in, node_bytes(binary, sizeof(std::uint64_t)));
  mesh.node_tags.reserve(hint);
  mesh.coordinates.reserve(hint);
  std::vector<std::size_t> tags;
  for (Size b = 0; b < blocks; ++b) {
    const auto dim = in.value<std::int32_t>(binary, "an entity dimension");
    const auto entity = in.value<std::int32_t>(binary, "an entity tag");
    const auto parametric = in.value<std::int32_t>(binary, "the parametric flag");
    const auto count = in.value<Size>(binary, "a block's number of nodes");
    if (dim < 0 || dim > kVolumeDim) in.fail("entity dimension " + std::to_string(dim));
    mesh.entities.emplace(dim, entity);
    // Every node takes at least a byte of the file: a larger count is a lie, refused before
    // any allocation it would ask for.
    if (count > in.remaining() / (binary ? sizeof(Size) : 2))
      in.fail("a node block claims more nodes than the file holds");
    const int skipped = parametric ? dim : 0;
    tags.resize(static_cast<std::size_t>(count));
    for (auto& t : tags) {
      t = in.value<Size>(binary, "a node tag");
      if (t < min_tag || t > max_tag)
        in.fail("node tag " + std::to_string(t) + " is outside the header's range " +
                std::to_string(min_tag) + " to " + std::to_string(max_tag));
    }
    for (std::size_t t : tags) {
      std::array<double, 3> xyz{};
      for (double& c : xyz) c = in.value<double>(binary, "a coordinate");
      for (int p = 0; p < skipped; ++p) in.value<double>(binary, "a parametric coordinate");
      add_node(in, mesh, t, xyz);
    }
  }
  if (mesh.coordinates.size() != total)
    in.fail("the header says " + std::to_string(total) + " nodes, the blocks hold " +
            std::to_string(mesh.coordinates.size()));
}

// MSH 2.2: the count, then per node its tag and x y z.
void read_nodes_v2(MshCursor& in, bool binary, RawMesh& mesh) {
  const auto total = in.number<std::uint64_t>("the number of nodes");
  if (binary) in.line();  // the binary records start on the next line
  const std::size_t hint = capped(total, in, node_bytes(binary, sizeof(std::int32_t)));
  mesh.node_tags.reserve(hint);
  mesh.coordinates.reserve(hint);
  for (std::uint64_t i = 0; i < total; ++i) {
    const std::int64_t tag = binary ? in.binary<std::int32_t>()
                                    : static_cast<std::int64_t>(in.number<std::uint32_t>("a node tag"));
    if (tag < 0) in.fail("a negative node tag");
    std::array<double, 3> xyz{};
    for (double& c : xyz) c = in.value<double>(binary, "a coordinate");
    if (!binary && !in.at_line_end())
      in.fail("node " + std::to_string(tag) + ": more values on its line than x y z");
    add_node(in, mesh, static_cast<std::size_t>(tag), xyz);
  }
}


// Keeps a tetrahedron (its tag and node indices), counts the rest; `next` yields the values.
// Every element's nodes must be in the file, whatever its type (Gmsh refuses the file too).
template <class Next>
void add_element(MshCursor& in, const GmshElementType& t, RawMesh& mesh, Next&& next) {
  const std::size_t tag = next();
  const bool tetrahedron = is_tetrahedron(t);
  auto* kept = tetrahedron ? &mesh.tetrahedra[t.type] : nullptr;
  if (kept) kept->first.push_back(tag);
  for (int k = 0; k < t.num_nodes; ++k) {
    const std::size_t node = next();
    const std::size_t i = mesh.index->find(node);
    if (i == kNone)
      in.fail("element " + std::to_string(tag) + " uses node " + std::to_string(node) +
              ", which is not in the file");
    if (kept) kept->second.push_back(i);
  }
  count_other_element(t, mesh, 1);
}

// Room for `count` more elements of type t (a hint from the file, capped: it may lie).
void reserve(const GmshElementType& t, RawMesh& mesh, std::uint64_t count, const MshCursor& in) {
  if (!is_tetrahedron(t)) return;
  auto& [tags, nodes] = mesh.tetrahedra[t.type];
  // Its tag and nodes, each at least two bytes ("v "; more in binary), 8 bytes each kept.
  const std::size_t n = capped(count, in, 2 * (1 + static_cast<std::size_t>(t.num_nodes)));
  reserve_more(tags, n);
  reserve_more(nodes, n * static_cast<std::size_t>(t.num_nodes));
}

void read_elements_v4(MshCursor& in, bool binary, RawMesh& mesh, const LineIndex& lines) {
  using Size = std::uint64_t;
  const BlocksHeader header = read_blocks_header(in, binary);
  const auto [blocks, total, min_tag, max_tag] = header;
  if (!binary && lines.parallel() && total >= kMinParallelLines &&
      read_element_section_by_lines(in, mesh, header, lines))
    return;
  Size read = 0;
  for (Size b = 0; b < blocks; ++b) {
    const auto dim = in.value<std::int32_t>(binary, "an entity dimension");
    const auto entity = in.value<std::int32_t>(binary, "an entity tag");
    const GmshElementType& t = element_type(in, in.value<std::int32_t>(binary, "an element type"));
    if (const auto why = refused_element_block(mesh, dim, entity, t)) in.fail(*why);
    const auto count = in.value<Size>(binary, "a block's number of elements");
    if (count > total - read) in.fail("the element blocks hold more elements than the header says");
    read += count;
    reserve(t, mesh, count, in);
    for (Size e = 0; e < count; ++e) {
      int k = 0;
      add_element(in, t, mesh, [&] {
        const auto v = in.value<Size>(binary, "a tag");
        if (k++ == 0 && (v < min_tag || v > max_tag))
          in.fail("element tag " + std::to_string(v) + " is outside the header's range " +
                  std::to_string(min_tag) + " to " + std::to_string(max_tag));
        return static_cast<std::size_t>(v);
      });
    }
  }
  if (read != total)
    in.fail("the header says " + std::to_string(total) + " elements, the blocks hold " +
            std::to_string(read));
}

// MSH 2.2: every element's tag, whatever its type, in `tags`: Gmsh 4.8's MSH 2 reader keeps
// one element per tag (the last: a triangle can replace a tetrahedron), so a repeated tag is
// refused.
void refuse_repeated_tags(const MshCursor& in, std::vector<std::size_t> tags) {
  std::sort(tags.begin(), tags.end());
  const auto twice = std::adjacent_find(tags.begin(), tags.end());
  if (twice != tags.end())
    throw InputError(
        in.path(), 0,
        "element tag " + std::to_string(*twice) +
            " occurs twice (Gmsh's MSH 2 reader keeps only the last element of a tag)");
}

// MSH 2.2 ASCII: per element its tag, type, number of tags, the tags, the nodes.
void read_elements_v2_ascii(MshCursor& in, RawMesh& mesh) {
  const auto total = in.number<std::uint64_t>("the number of elements");
  std::vector<std::size_t> element_tags;
  for (std::uint64_t e = 0; e < total; ++e) {
    const auto tag = in.number<std::size_t>("an element tag");
    const GmshElementType& t = element_type(in, in.number<int>("an element type"));
    const auto tags = in.number<int>("the number of element tags");
    for (int k = 0; k < tags; ++k) in.number<long long>("an element tag value");
    bool first = true;
    add_element(in, t, mesh, [&] {
      return std::exchange(first, false) ? tag : in.number<std::size_t>("a node tag");
    });
    // Records are self-describing (type, number of tags): with a value too many, the rest of
    // the file parses as other elements (from review: a tetrahedron and a phantom triangle,
    // certified, where Gmsh reads no mesh). Gmsh writes one element per line.
    if (!in.at_line_end())
      in.fail("element " + std::to_string(tag) + ": more values on its line than a " + t.name +
              " has");
    element_tags.push_back(tag);
  }
  refuse_repeated_tags(in, std::move(element_tags));
}

// MSH 2.2 binary: blocks of one type, each a header (type, count, number of tags) and then
// per element its tag, the tags and the nodes, all 4-byte integers.
void read_elements_v2_binary(MshCursor& in, RawMesh& mesh) {
  const auto total = in.number<std::uint64_t>("the number of elements");
  in.line();
  std::vector<std::size_t> element_tags;
  for (std::uint64_t read = 0; read < total;) {
    const GmshElementType& t = element_type(in, in.binary<std::int32_t>());
    const auto count = in.binary<std::int32_t>();
    const auto tags = in.binary<std::int32_t>();
    if (count <= 0 || tags < 0 || static_cast<std::uint64_t>(count) > total - read)
      in.fail("a bad element block header");
    for (std::int32_t e = 0; e < count; ++e) {
      int k = 0;
      add_element(in, t, mesh, [&] {
        const auto v = in.binary<std::int32_t>();
        if (v < 0) in.fail(k == 0 ? "a negative element tag" : "a negative node tag");
        if (k++ == 0) {
          for (int s = 0; s < tags; ++s) in.binary<std::int32_t>();
          element_tags.push_back(static_cast<std::size_t>(v));
        }
        return static_cast<std::size_t>(v);
      });
    }
    read += static_cast<std::uint64_t>(count);
  }
  refuse_repeated_tags(in, std::move(element_tags));
}
}  // namespace

namespace {
MshFile assemble(const std::string& path, RawMesh&& raw) {
  MshFile out;
  out.path = path;
  out.coordinates = std::move(raw.coordinates);
  for (auto& [type, kept] : raw.tetrahedra) {
    // A block that declares none of its elements adds no tetrahedra (and no order to report).
    if (kept.first.empty()) continue;
    const GmshElementType& t = *gmsh_element_type(type);
    MshTetrahedra block;
    block.type.gmsh_type = type;
    block.type.name = t.name;
    block.type.order = t.order;
    block.type.num_nodes = t.num_nodes;
    // Complete tetrahedra get their reference nodes (the certifier refuses the others by name).
    if (t.order >= 1 && static_cast<std::size_t>(t.num_nodes) == gmsh_tetrahedron_lattice(t.order).size())
      for (const auto& ijk : gmsh_tetrahedron_lattice(t.order))
        for (int c : ijk) block.type.local_coords.push_back(static_cast<double>(c) / t.order);
    block.tags = std::move(kept.first);
    block.nodes = std::move(kept.second);
    out.tetrahedra.push_back(std::move(block));
  }
  for (const auto& [type, count] : raw.other_volume)
    out.other_volume_elements.emplace_back(gmsh_element_type(type)->name, count);
  out.surface_triangles = raw.surface_triangles;
  out.blocks_read_by_lines = raw.blocks_read_by_lines;
  return out;
}

// A section line that is not exactly $Nodes or $Elements but that Gmsh 4.8 would read as one:
// its readers compare only a prefix of the name ("Nodes", "Elements"; in MSH 2 also "NO" and
// "ELM", the MSH 1 names, and "ParametricNodes"). Skipping such a section would certify a mesh
// other than the one Gmsh reads from the file.
bool read_by_gmsh_as_mesh_data(const std::string& name, bool v4) {
  if (name == "$Nodes" || name == "$Elements") return false;
  const auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  if (starts("$Nodes") || starts("$Elements")) return true;
  return !v4 && (starts("$NO") || starts("$ELM") || starts("$ParametricNodes"));
}

// A section of post-processing data to Gmsh 4.8 (its readers match these prefixes). At the
// first one, its MSH 2 and MSH 4 readers stop reading the mesh and read the rest of the file as
// data on it: before $Elements, Gmsh reads no elements (checked with the Gmsh SDK in
// test_gmsh.cpp), so such a file is refused rather than certified as the mesh after it.
bool read_by_gmsh_as_post_processing(const std::string& name) {
  const auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
  return starts("$NodeData") || starts("$ElementData") || starts("$ElementNodeData");
}

void refuse_post_processing_before_elements(MshCursor& in, const std::string& name, bool elements) {
  if (!elements && read_by_gmsh_as_post_processing(name))
    in.fail("section " + name.substr(0, kMaxSectionName) +
            " before $Elements: Gmsh stops reading the mesh there (it reads no elements)");
}

// Gmsh's MSH 2 reader does not skip an unknown section: it reads every "$" line it meets as a
// section, so nodes or elements inside one are read by Gmsh (review 1: a mesh inside
// $Comments). Such a section is refused rather than skipped past them.
void skip_v2_section(MshCursor& in, const std::string& end, bool elements) {
  for (;;) {
    if (elements && in.at_end()) return;  // as skip_past_line: Gmsh has the mesh by then
    const std::string_view line = without_trailing_blanks(in.marker_line());
    if (line == end) return;
    if (line.empty() || line[0] != '$') continue;
    const std::string name(line);
    if (name == "$Nodes" || name == "$Elements" || read_by_gmsh_as_mesh_data(name, false))
      in.fail("a line " + name.substr(0, kMaxSectionName) +
              " inside an unknown section: Gmsh's MSH 2 reader reads it; not read here");
    refuse_post_processing_before_elements(in, name, elements);
  }
}

// A section's opening line: "$Name", not a stray end marker, nothing Gmsh would read as nodes
// or elements under another name.
void check_section_name(MshCursor& in, const std::string& name, bool v4) {
  if (name.empty() || name[0] != '$')
    in.fail("expected a section ($Name), found '" + name.substr(0, kMaxSectionName) + "'");
  if (name.rfind("$End", 0) == 0) in.fail(name.substr(0, kMaxSectionName) + " closes no open section");
  if (!v4 && name == "$ParametricNodes")
    in.fail("MSH 2.2's $ParametricNodes is not read (save without Mesh.SaveParametric, or as 4.1)");
  if (read_by_gmsh_as_mesh_data(name, v4))
    in.fail("section " + name.substr(0, kMaxSectionName) +
            ": Gmsh reads it as nodes or elements (it matches section names by prefix); not read here");
}

RawMesh read_sections(MshCursor& in, const LineIndex& lines) {
  const Header h = read_header(in);
  const bool v4 = h.version == MshVersion::V4;
  RawMesh raw;
  bool nodes = false, elements = false;
  while (!in.at_end()) {
    const std::size_t opening_at = in.position();
    if (!in.at_line_start())
      in.fail("a section line must start its line (Gmsh reads no indented section line)");
    const std::string_view opening = in.marker_line();
    // Gmsh tells sections by a prefix of their line, so trailing blanks do not change which.
    const std::string name(without_trailing_blanks(opening));
    const std::size_t after_opening = in.position();
    in.seek(opening_at);  // an error about the name names its line
    check_section_name(in, name, v4);
    refuse_post_processing_before_elements(in, name, elements);
    in.seek(after_opening);
    in.set_section(name.substr(0, kMaxSectionName));
    const SectionEnd end = section_end(opening, v4);
    if (name == "$Nodes" || name == "$Elements") {
      if (name == "$Nodes" ? std::exchange(nodes, true) : std::exchange(elements, true))
        in.fail("a second " + name + " section");
      if (name == "$Elements" && !nodes) in.fail("$Elements before $Nodes");
      if (name == "$Nodes") {
        v4 ? read_nodes_v4(in, h.binary, raw, lines) : read_nodes_v2(in, h.binary, raw);
        raw.index.emplace(in.path(), raw.node_tags);
      } else if (v4) {
        read_elements_v4(in, h.binary, raw, lines);
      } else {
        h.binary ? read_elements_v2_binary(in, raw) : read_elements_v2_ascii(in, raw);
      }
    } else if (name == "$PhysicalNames") {
      read_physical_names(in);
    } else if (v4 && (name == "$Entities" || name == "$PartitionedEntities")) {
      read_entities(in, h.binary, name == "$PartitionedEntities", raw.entities);
    } else if (h.binary && !elements) {
      // Skipping to the end marker could land inside binary data (the marker's bytes can occur
      // there) and read a different mesh than Gmsh does: refused instead.
      in.fail("section " + name.substr(0, kMaxSectionName) +
              " before $Elements in a binary file cannot be skipped safely (save as ASCII)");
    } else {
      // After $Elements the file's end may come first: Gmsh, looking for the end line, then
      // reads no more, and it has the mesh (from review: a blank after $Periodic's opening).
      if (v4 && !in.skip_past_line(end.marker, elements)) break;
      if (!v4) skip_v2_section(in, end.marker, elements);
      continue;
    }
    if (v4 && name == "$Elements" && in.next_line_differs_in_blanks(end.marker)) {
      // Gmsh has read the elements; it then looks for the exact end line, reading nothing
      // else, to the end of the file if it must (from review: "$EndElements " was refused).
      if (!in.skip_past_line(end.marker, true)) break;
      continue;
    }
    in.expect_line(end.marker, end.blanks);
  }
  in.set_section("");
  if (!nodes) throw InputError(in.path(), 0, "no $Nodes section (truncated file?)");
  if (!elements) throw InputError(in.path(), 0, "no $Elements section (truncated file?)");
  return raw;
}
}  // namespace

MshFile read_msh(const std::string& path, unsigned threads) {
  PartTeam team(threads);
  return read_msh(path, team);
}

MshFile read_msh(const std::string& path, PartTeam& team) {
  // The team is stopped however the read ends (an InputError included).
  struct StopAtEnd {
    PartTeam& team;
    ~StopAtEnd() { team.stop(); }
  } stop_at_end{team};
  const FileData file(path, team);
  MshCursor in(path, file.view());
  const LineIndex lines{file.view(), &file.newlines_per_chunk(), &team};
  MshFile out = assemble(path, read_sections(in, lines));
  if (out.tetrahedra.empty()) {
    std::string others;
    for (const auto& [type, count] : out.other_volume_elements)
      others += (others.empty() ? " (only " : ", ") + std::to_string(count) + " " + type;
    throw InputError(path, 0, "no tetrahedra in the mesh" + (others.empty() ? others : others + ")"));
  }
  return out;
}

}  // namespace bzg
