// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading a large MSH 4.1 ASCII section ($Nodes or $Elements) on several threads (issue 14:
// the certifier's reading was serial, so two threads could not reach 1.7x one on the whole
// process). The section's block headers are read first, on one thread, each block's lines
// found from the newline counts (after_lines); then the lines of all its blocks, cut into
// units, are parsed on the reader's team (part_team.h), every line holding exactly the
// record's number of fields. Gmsh's files are written that way, but the format only asks for
// whitespace between values: where any line does not hold exactly one record (a blank line,
// a record spread over two lines, a bad value), the caller reads the section again with its
// token reader (msh_cursor.h), which gives the same values whenever every line holds one
// record, and names the error otherwise. So the values read, and the errors, never depend on
// the number of threads.
#pragma once

#include <atomic>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "certify/io/file_data.h"
#include "certify/io/part_team.h"

namespace bzg {

// Below this many records (nodes or elements) a section is read on one thread.
constexpr std::uint64_t kMinParallelLines = 4096;

// The fields of one line, read in order, from its start up to its newline (or the end of the
// part). Whitespace is the token reader's: space, tab, \r, and the newline ends the line.
class LineFields {
 public:
  LineFields(const char* start, const char* end) : pos_(start), end_(end), last_(start) {}

  // The next field on the line as a T (std::from_chars, as the token reader), or false.
  template <class T>
  bool next(T& value) {
    skip_space();
    if (pos_ == end_ || *pos_ == '\n') return false;
    const auto [stop, ec] = std::from_chars(pos_, end_, value);
    if (ec != std::errc() || (stop != end_ && !is_space(*stop) && *stop != '\n')) return false;
    pos_ = last_ = stop;
    return true;
  }
  // No field left on the line.
  bool done() {
    skip_space();
    return pos_ == end_ || *pos_ == '\n';
  }
  // Just after the last field read: where the token reader would stand.
  const char* end_of_fields() const { return last_; }
  // The start of the next line (once done()).
  const char* next_line() const { return pos_ == end_ ? end_ : pos_ + 1; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void skip_space() {
    while (pos_ != end_ && is_space(*pos_)) ++pos_;
  }
  const char* pos_;
  const char* end_;
  const char* last_;
};

// A file's data with its newlines counted per kLineChunk bytes (FileData::newlines_per_chunk),
// and the team its sections may be parsed on.
struct LineIndex {
  std::string_view data;
  const std::vector<std::uint32_t>* newlines_per_chunk = nullptr;  // covers all of data
  PartTeam* team = nullptr;
  // Sections may be read line by line: several threads and newlines counted.
  bool parallel() const {
    return team != nullptr && team->size() > 1 && newlines_per_chunk != nullptr &&
           !newlines_per_chunk->empty();
  }
};

// Just past the n-th line from pos: after its newline, or at the end of the data for a last
// line without one (pos itself for n = 0). nullopt when the data holds fewer lines.
std::optional<std::size_t> after_lines(const LineIndex& index, std::size_t pos, std::uint64_t n);

// The lines of one block's records: bytes [begin, end), each line starting in them one record.
struct LineRange {
  std::size_t begin = 0, end = 0;
};

// A piece of a range for one thread: the lines that start in [begin, end), the first of them
// line `first_line` of range `range` (lines counted from 0 at the range's begin).
struct LineUnit {
  std::size_t range = 0, begin = 0, end = 0;
  std::uint64_t first_line = 0;
};

// The ranges (in order, each as after_lines found it) cut into units at the first line start
// from each kLineChunk boundary on: a few tens of microseconds of parsing each, many more
// units than threads, so the threads share the work by claiming units (part_team.h).
std::vector<LineUnit> cut_into_units(const LineIndex& index, const std::vector<LineRange>& ranges);

// Parses the units' lines on the index's team: parse_line(range, i, fields) for line i of the
// range, returning false when the line is not one record. Returns false when any line failed;
// otherwise true, with `end` just past the last field of the last unit's last line (unchanged
// when there are no units). An exception in a part reaches the caller.
template <class ParseLine>
bool parse_units(const LineIndex& index, const std::vector<LineUnit>& units, ParseLine&& parse_line,
                 std::size_t& end) {
  const std::string_view data = index.data;
  std::atomic<bool> failed{false};
  std::size_t last_end = end;
  index.team->run(units.size(), [&](std::size_t u) {
    if (failed.load(std::memory_order_relaxed)) return;
    const LineUnit& unit = units[u];
    const char* at = data.data() + unit.begin;
    const char* const stop = data.data() + unit.end;
    const char* fields_end = at;
    for (std::uint64_t i = unit.first_line; at != stop; ++i) {
      LineFields fields(at, stop);
      if (!parse_line(unit.range, i, fields) || !fields.done()) {
        failed.store(true, std::memory_order_relaxed);
        return;
      }
      fields_end = fields.end_of_fields();
      at = fields.next_line();
    }
    // Written once, by the one unit that ends the last range (the team's run() publishes it).
    if (u + 1 == units.size()) last_end = static_cast<std::size_t>(fields_end - data.data());
  });
  if (failed.load()) return false;
  end = last_end;
  return true;
}

}  // namespace bzg
