// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_lines.h"

#include <algorithm>

namespace bzg {

namespace {
// Newlines are skipped this many bytes at a time by the vectorized count (count_newlines)
// before the byte that ends the n-th line is looked for: a byte-by-byte scan of the up to two
// chunks after_lines reads cost about 50 us a block, 1 ms for a section of 20 blocks.
constexpr std::size_t kSkipBytes = 1024;

// Just past the n-th newline in [pos, stop), or nullopt with n lowered by those found.
std::optional<std::size_t> scan_to(std::string_view data, std::size_t pos, std::size_t stop,
                                   std::uint64_t& n) {
  while (pos < stop) {
    const std::size_t piece = std::min(stop, pos + kSkipBytes);
    const std::uint32_t found = count_newlines(data.data() + pos, piece - pos);
    if (found < n) {
      n -= found;
      pos = piece;
      continue;
    }
    for (;; ++pos)
      if (data[pos] == '\n' && --n == 0) return pos + 1;
  }
  return std::nullopt;
}

// Newlines in [from, to) of the data, whole chunks by their counts.
std::uint64_t newlines_between(const LineIndex& index, std::size_t from, std::size_t to) {
  std::uint64_t n = 0;
  const char* data = index.data.data();
  while (from < to) {
    const std::size_t chunk = from / kLineChunk;
    const std::size_t chunk_end = std::min(to, (chunk + 1) * kLineChunk);
    const std::size_t chunk_start = chunk * kLineChunk;
    const bool whole_to_end = chunk_end == std::min(index.data.size(), (chunk + 1) * kLineChunk);
    if (whole_to_end && from - chunk_start < (chunk_end - chunk_start) / 2)
      // Nearer the chunk's start: its count less the few newlines before `from`.
      n += (*index.newlines_per_chunk)[chunk] -
           count_newlines(data + chunk_start, from - chunk_start);
    else
      n += count_newlines(data + from, chunk_end - from);
    from = chunk_end;
  }
  return n;
}
}  // namespace

std::optional<std::size_t> after_lines(const LineIndex& index, std::size_t pos, std::uint64_t n) {
  const std::string_view data = index.data;
  if (n == 0) return pos;
  const std::size_t start = pos;
  // Whole chunks are skipped by their newline counts, so at most two chunks are scanned: a
  // serial pass over a 20 MB file's lines cost as much as parsing them on two threads.
  const std::size_t first_chunk_end = std::min(data.size(), (pos / kLineChunk + 1) * kLineChunk);
  if (const auto hit = scan_to(data, pos, first_chunk_end, n)) return hit;
  pos = first_chunk_end;
  while (pos < data.size() && (*index.newlines_per_chunk)[pos / kLineChunk] < n) {
    n -= (*index.newlines_per_chunk)[pos / kLineChunk];
    pos = std::min(data.size(), pos + kLineChunk);
  }
  if (const auto hit = scan_to(data, pos, std::min(data.size(), pos + kLineChunk), n)) return hit;
  if (n > 1) return std::nullopt;
  // The n-th line is the data's last, without a newline (if it holds anything).
  const std::size_t last_newline = data.rfind('\n');
  const std::size_t line_start =
      last_newline == std::string_view::npos || last_newline < start ? start : last_newline + 1;
  if (line_start < data.size()) return data.size();
  return std::nullopt;
}

std::vector<LineUnit> cut_into_units(const LineIndex& index, const std::vector<LineRange>& ranges) {
  const std::string_view data = index.data;
  std::vector<LineUnit> units;
  for (std::size_t r = 0; r < ranges.size(); ++r) {
    const LineRange& range = ranges[r];
    if (range.begin == range.end) continue;
    LineUnit unit{r, range.begin, range.end, 0};
    // A unit starts at the first line start at or after each chunk boundary inside the range:
    // just there when the byte before it is a newline, else after the next newline.
    for (std::size_t boundary = (range.begin / kLineChunk + 1) * kLineChunk; boundary < range.end;
         boundary += kLineChunk) {
      if (boundary <= unit.begin) continue;  // a line longer than a chunk
      std::size_t line_start = boundary;
      if (data[boundary - 1] != '\n') {
        const std::size_t newline = data.find('\n', boundary);
        if (newline == std::string_view::npos || newline + 1 >= range.end) break;
        line_start = newline + 1;
      }
      const std::uint64_t lines = newlines_between(index, unit.begin, line_start);
      unit.end = line_start;
      units.push_back(unit);
      unit = LineUnit{r, line_start, range.end, unit.first_line + lines};
    }
    units.push_back(unit);
  }
  return units;
}

}  // namespace bzg
