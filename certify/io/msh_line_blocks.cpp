// SPDX-License-Identifier: AGPL-3.0-or-later
// MSH 4.1 ASCII $Nodes and $Elements sections read line by line on several threads
// (msh_lines.h). The block headers and the checks are the token reader's (msh_file.cpp):
// block dimensions and counts, tag ranges, finite coordinates, element types, element nodes
// that are in the file. Any refusal leaves the section to the token reader, which then names
// the error.
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "certify/io/msh_lines.h"
#include "certify/io/msh_raw_mesh.h"

namespace bzg::msh {

namespace {
// The start of the line after a section header ending at pos, if nothing but whitespace
// follows it on its line.
std::optional<std::size_t> next_line_start(std::string_view data, std::size_t pos) {
  while (pos < data.size() && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r')) ++pos;
  if (pos >= data.size() || data[pos] != '\n') return std::nullopt;
  return pos + 1;
}

// Room in the range's bytes for `fields` values, each a character and a separator (the last
// perhaps without its newline, at the end of the file): a section that passes this check asks
// for no more memory than its values need (8 bytes each, 4 per byte of file).
bool holds_fields(const LineRange& range, std::uint64_t fields) {
  return range.end - range.begin + 1 >= 2 * fields;
}

// Sections of many small blocks are left to the token reader, which keeps nothing per block:
// the plan keeps about 112 bytes per block (its ranges and units), and a file of 8 million
// empty blocks took 442 MB on two threads against 67 MB on one, so that under a memory limit
// the thread count decided between a verdict and running out of memory (review of issue 14).
// Past kFreeBlocks, a block must bring kMinRecordsPerBlock records on average (each at least
// 8 bytes of the file): the plan then stays under a byte per byte of the section.
constexpr std::size_t kFreeBlocks = 1024;
constexpr std::uint64_t kMinRecordsPerBlock = 16;

bool too_many_blocks(std::size_t blocks, std::uint64_t records) {
  return blocks > kFreeBlocks + records / kMinRecordsPerBlock;
}

bool in_range(std::uint64_t tag, const BlocksHeader& range) {
  return tag >= range.min_tag && tag <= range.max_tag;
}

// A block's header line: four values, alone on their line, as the token reader reads them.
struct BlockHeaderLine {
  std::int32_t dim = 0, entity = 0, third = 0;  // third: parametric flag, or element type
  std::uint64_t count = 0;
  std::size_t fields_end = 0;  // just past its last value
  std::size_t next = 0;        // the start of the next line
};

std::optional<BlockHeaderLine> block_header(std::string_view data, std::size_t pos) {
  if (pos >= data.size()) return std::nullopt;
  LineFields f(data.data() + pos, data.data() + data.size());
  BlockHeaderLine h;
  if (!f.next(h.dim) || !f.next(h.entity) || !f.next(h.third) || !f.next(h.count) || !f.done())
    return std::nullopt;
  h.fields_end = static_cast<std::size_t>(f.end_of_fields() - data.data());
  h.next = static_cast<std::size_t>(f.next_line() - data.data());
  return h;
}

// The cursor's place after the section: past the last value of its last line.
std::size_t section_end(std::size_t last_header_end, std::uint64_t last_count,
                        std::size_t parsed_end) {
  return last_count == 0 ? last_header_end : parsed_end;
}
}  // namespace

bool read_node_section_by_lines(MshCursor& in, RawMesh& mesh, const BlocksHeader& header,
                                const LineIndex& lines) {
  const std::string_view data = in.data();
  auto pos = next_line_start(data, in.position());
  if (!pos || header.blocks == 0) return false;
  struct Block {
    std::size_t first;  // its first node's index
    int skipped;        // parametric values per node
  };
  std::vector<Block> blocks;
  std::vector<LineRange> ranges;  // block b: its tags (2b), its coordinates (2b + 1)
  std::vector<std::pair<int, int>> entities;  // the blocks' (dimension, tag), kept on success
  std::uint64_t nodes = 0;
  BlockHeaderLine last;
  for (std::uint64_t b = 0; b < header.blocks; ++b) {
    const auto h = block_header(data, *pos);
    // As the token reader: a dimension of 0 to 3, and no more nodes than bytes left / 2.
    if (!h || h->dim < 0 || h->dim > kVolumeDim || h->count > (data.size() - h->fields_end) / 2)
      return false;
    const int skipped = h->third != 0 ? h->dim : 0;
    const auto tags_end = after_lines(lines, h->next, h->count);
    const auto xyz_end = tags_end ? after_lines(lines, *tags_end, h->count) : std::nullopt;
    if (!xyz_end) return false;
    const LineRange tags{h->next, *tags_end}, xyz{*tags_end, *xyz_end};
    if (!holds_fields(tags, h->count) ||
        !holds_fields(xyz, h->count * (3 + static_cast<std::uint64_t>(skipped))))
      return false;
    entities.emplace_back(h->dim, h->entity);
    blocks.push_back({static_cast<std::size_t>(nodes), skipped});
    ranges.push_back(tags);
    ranges.push_back(xyz);
    nodes += h->count;
    if (too_many_blocks(blocks.size(), nodes)) return false;
    last = *h;
    *pos = *xyz_end;
  }
  if (nodes != header.total) return false;
  const std::size_t first = mesh.node_tags.size();
  mesh.node_tags.resize(first + nodes);
  mesh.coordinates.resize(first + nodes);
  std::size_t end = 0;
  const bool read = parse_units(
      lines, cut_into_units(lines, ranges),
      [&](std::size_t r, std::uint64_t i, LineFields& f) {
        const Block& block = blocks[r / 2];
        const std::size_t node = first + block.first + i;
        if (r % 2 == 0) {
          std::uint64_t tag = 0;
          if (!f.next(tag) || !in_range(tag, header)) return false;
          mesh.node_tags[node] = tag;
          return true;
        }
        for (double& c : mesh.coordinates[node])
          if (!f.next(c) || !std::isfinite(c)) return false;
        double parametric = 0;
        for (int p = 0; p < block.skipped; ++p)
          if (!f.next(parametric)) return false;
        return true;
      },
      end);
  if (!read) {
    mesh.node_tags.resize(first);
    mesh.coordinates.resize(first);
    return false;
  }
  in.seek(section_end(last.fields_end, last.count, end));
  mesh.blocks_read_by_lines += blocks.size();
  mesh.entities.insert(entities.begin(), entities.end());
  return true;
}

bool read_element_section_by_lines(MshCursor& in, RawMesh& mesh, const BlocksHeader& header,
                                   const LineIndex& lines) {
  const std::string_view data = in.data();
  auto pos = next_line_start(data, in.position());
  if (!pos || header.blocks == 0) return false;
  struct Block {
    const GmshElementType* type;
    std::size_t count;
    std::size_t first;  // its first element's place among the section's of its type
    std::pair<BulkVector<std::size_t>, BulkVector<std::size_t>>* kept = nullptr;  // tetrahedra
  };
  std::vector<Block> blocks;
  std::vector<LineRange> ranges;    // one per block
  std::map<int, std::size_t> kept;  // tetrahedron type -> elements of it in the section
  std::uint64_t read = 0;
  BlockHeaderLine last;
  for (std::uint64_t b = 0; b < header.blocks; ++b) {
    const auto h = block_header(data, *pos);
    if (!h) return false;
    const GmshElementType* t = nullptr;
    try {
      t = &element_type(in, h->third);
    } catch (const InputError&) {  // the token reader fails there too, naming the line
      return false;
    }
    if (refused_element_block(mesh, h->dim, h->entity, *t)) return false;  // as above
    if (h->count > header.total - read) return false;
    read += h->count;
    const auto range_end = after_lines(lines, h->next, h->count);
    if (!range_end) return false;
    const LineRange range{h->next, *range_end};
    if (!holds_fields(range, h->count * (1 + static_cast<std::uint64_t>(t->num_nodes))))
      return false;
    std::size_t first = 0;
    if (is_tetrahedron(*t)) {
      std::size_t& of_type = kept[t->type];
      first = of_type;
      of_type += static_cast<std::size_t>(h->count);
    }
    blocks.push_back({t, static_cast<std::size_t>(h->count), first});
    ranges.push_back(range);
    if (too_many_blocks(blocks.size(), read)) return false;
    last = *h;
    *pos = *range_end;
  }
  if (read != header.total) return false;
  // Room for the tetrahedra (the mesh has none yet: a file has one $Elements section).
  for (const auto& [type, count] : kept) {
    auto& [tags, nodes] = mesh.tetrahedra[type];
    tags.resize(count);
    nodes.resize(count * static_cast<std::size_t>(gmsh_element_type(type)->num_nodes));
  }
  for (Block& block : blocks)
    if (is_tetrahedron(*block.type)) block.kept = &mesh.tetrahedra.find(block.type->type)->second;
  std::size_t end = 0;
  const bool parsed = parse_units(
      lines, cut_into_units(lines, ranges),
      [&](std::size_t r, std::uint64_t i, LineFields& f) {
        const Block& block = blocks[r];
        const std::size_t nodes = static_cast<std::size_t>(block.type->num_nodes);
        auto* const out = block.kept;
        const std::size_t e = block.first + i;
        std::uint64_t tag = 0;
        if (!f.next(tag) || !in_range(tag, header)) return false;
        if (out) out->first[e] = tag;
        for (std::size_t k = 0; k < nodes; ++k) {
          std::uint64_t node = 0;
          if (!f.next(node)) return false;
          const std::size_t index = mesh.index->find(node);
          if (index == kNone) return false;
          if (out) out->second[e * nodes + k] = index;
        }
        return true;
      },
      end);
  if (!parsed) {
    mesh.tetrahedra.clear();
    return false;
  }
  for (const Block& block : blocks) count_other_element(*block.type, mesh, block.count);
  in.seek(section_end(last.fields_end, last.count, end));
  mesh.blocks_read_by_lines += blocks.size();
  return true;
}

}  // namespace bzg::msh
