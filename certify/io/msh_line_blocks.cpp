// SPDX-License-Identifier: AGPL-3.0-or-later
// MSH 4.1 ASCII node and element blocks read line by line on several threads (msh_lines.h).
// Each line is checked as the token reader (msh_file.cpp) checks the same values: tag ranges,
// finite coordinates, element nodes that are in the file. Any refusal leaves the block to
// the token reader, which then names the error.
#include <cmath>
#include <optional>

#include "certify/io/msh_lines.h"
#include "certify/io/msh_raw_mesh.h"

namespace bzg::msh {

namespace {
// The start of the line after a block header ending at pos, if nothing but whitespace
// follows it on its line.
std::optional<std::size_t> next_line_start(std::string_view data, std::size_t pos) {
  while (pos < data.size() && (data[pos] == ' ' || data[pos] == '\t' || data[pos] == '\r')) ++pos;
  if (pos >= data.size() || data[pos] != '\n') return std::nullopt;
  return pos + 1;
}

// Room in the split's bytes for `fields` values, each a character and a separator (the last
// perhaps without its newline, at the end of the file): a block that passes this check asks
// for no more memory than its values need (8 bytes each, 4 per byte of file).
bool holds_fields(const std::vector<std::size_t>& split, std::uint64_t fields) {
  return split.back() - split.front() + 1 >= 2 * fields;
}

bool in_range(std::uint64_t tag, const BlocksHeader& range) {
  return tag >= range.min_tag && tag <= range.max_tag;
}
}  // namespace

bool read_node_block_by_lines(MshCursor& in, RawMesh& mesh, std::uint64_t count, int skipped,
                              const BlocksHeader& range, const LineIndex& lines) {
  const std::string_view data = in.data();
  const auto start = next_line_start(data, in.position());
  if (!start) return false;
  const auto tag_lines = split_lines(lines, *start, count);
  if (!tag_lines) return false;
  const auto xyz_lines = split_lines(lines, tag_lines->back(), count);
  if (!xyz_lines || !holds_fields(*xyz_lines, count * static_cast<std::uint64_t>(3 + skipped)))
    return false;
  const std::size_t first = mesh.node_tags.size();
  mesh.node_tags.resize(first + count);
  mesh.coordinates.resize(first + count);
  std::size_t end = 0;
  const bool read =
      parse_split_lines(
          data, *tag_lines, count,
          [&](std::uint64_t i, LineFields& f) {
            std::uint64_t tag = 0;
            if (!f.next(tag) || !in_range(tag, range)) return false;
            mesh.node_tags[first + i] = tag;
            return true;
          },
          end) &&
      parse_split_lines(
          data, *xyz_lines, count,
          [&](std::uint64_t i, LineFields& f) {
            for (double& c : mesh.coordinates[first + i])
              if (!f.next(c) || !std::isfinite(c)) return false;
            double parametric = 0;
            for (int p = 0; p < skipped; ++p)
              if (!f.next(parametric)) return false;
            return true;
          },
          end);
  if (!read) {
    mesh.node_tags.resize(first);
    mesh.coordinates.resize(first);
    return false;
  }
  in.seek(end);
  ++mesh.blocks_read_by_lines;
  return true;
}

bool read_element_block_by_lines(MshCursor& in, const GmshElementType& t, RawMesh& mesh,
                                 std::uint64_t count, const BlocksHeader& range, const LineIndex& lines) {
  const std::string_view data = in.data();
  const auto start = next_line_start(data, in.position());
  if (!start) return false;
  const auto split = split_lines(lines, *start, count);
  const auto nodes = static_cast<std::size_t>(t.num_nodes);
  if (!split || !holds_fields(*split, count * (1 + nodes))) return false;
  auto* kept = is_tetrahedron(t) ? &mesh.tetrahedra[t.type] : nullptr;
  const std::size_t first = kept ? kept->first.size() : 0;
  if (kept) {
    kept->first.resize(first + count);
    kept->second.resize((first + count) * nodes);
  }
  std::size_t end = 0;
  const bool read = parse_split_lines(
      data, *split, count,
      [&](std::uint64_t i, LineFields& f) {
        std::uint64_t tag = 0;
        if (!f.next(tag) || !in_range(tag, range)) return false;
        if (kept) kept->first[first + i] = tag;
        for (std::size_t k = 0; k < nodes; ++k) {
          std::uint64_t node = 0;
          if (!f.next(node)) return false;
          const std::size_t index = mesh.index->find(node);
          if (index == kNone) return false;
          if (kept) kept->second[(first + i) * nodes + k] = index;
        }
        return true;
      },
      end);
  if (!read) {
    if (kept) {
      kept->first.resize(first);
      kept->second.resize(first * nodes);
    }
    return false;
  }
  count_other_element(t, mesh, count);
  in.seek(end);
  ++mesh.blocks_read_by_lines;
  return true;
}

}  // namespace bzg::msh
