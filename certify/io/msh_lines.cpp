// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/msh_lines.h"

#include <algorithm>

namespace bzg {

namespace {
// Just past the n-th line from pos (n >= 1): after its newline, or at the end of the data
// for a last line without one. nullopt when the data holds fewer lines. Whole chunks are
// skipped by their newline counts, so at most two chunks are scanned: a serial pass over a
// 20 MB file's lines cost as much as parsing them on two threads (issue 14).
std::optional<std::size_t> after_lines(const LineIndex& index, std::size_t pos, std::uint64_t n) {
  const std::string_view data = index.data;
  if (n == 0) return pos;
  const std::size_t start = pos;
  const auto scan_to = [&](std::size_t stop) -> std::optional<std::size_t> {
    for (; pos < stop; ++pos)
      if (data[pos] == '\n' && --n == 0) return pos + 1;
    return std::nullopt;
  };
  if (const auto hit = scan_to(std::min(data.size(), (pos / kLineChunk + 1) * kLineChunk))) return hit;
  while (pos < data.size() && (*index.newlines_per_chunk)[pos / kLineChunk] < n) {
    n -= (*index.newlines_per_chunk)[pos / kLineChunk];
    pos = std::min(data.size(), pos + kLineChunk);
  }
  if (const auto hit = scan_to(std::min(data.size(), pos + kLineChunk))) return hit;
  if (n > 1) return std::nullopt;
  const std::size_t last_newline = data.rfind('\n');
  const std::size_t line_start =
      last_newline == std::string_view::npos || last_newline < start ? start : last_newline + 1;
  if (line_start < data.size()) return data.size();
  return std::nullopt;
}
}  // namespace

std::optional<std::vector<std::size_t>> split_lines(const LineIndex& index, std::size_t pos,
                                                    std::uint64_t lines) {
  const unsigned parts = lines < index.threads ? 1 : index.threads;
  std::vector<std::size_t> split{pos};
  std::uint64_t done = 0;
  for (unsigned k = 1; k <= parts; ++k) {
    const std::uint64_t cut = k * lines / parts;
    const auto next = after_lines(index, split.back(), cut - done);
    if (!next) return std::nullopt;
    split.push_back(*next);
    done = cut;
  }
  return split;
}

}  // namespace bzg
