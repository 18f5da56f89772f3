// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading a large MSH 4.1 ASCII block on several threads (issue 14: the certifier's reading
// was serial, so two threads could not reach 1.7x one on the whole process). The block's
// lines are cut into parts at line starts and each part is parsed line by line, every line
// holding exactly the record's number of fields. Gmsh's files are written that way, but the
// format only asks for whitespace between values: where any line does not hold exactly one
// record (a blank line, a record spread over two lines, a bad value), the caller reads the
// block again with its token reader (msh_cursor.h), which gives the same values whenever
// every line holds one record, and names the error otherwise. So the values read, and the
// errors, never depend on the number of threads.
#pragma once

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
#include "certify/io/run_parts.h"

namespace bzg {

// Below this many lines a block is read on one thread (a thread's start costs more).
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
// and the threads its blocks may be parsed on.
struct LineIndex {
  std::string_view data;
  const std::vector<std::uint32_t>* newlines_per_chunk = nullptr;  // covers all of data
  unsigned threads = 1;
  // Blocks may be read line by line: several threads and newlines counted.
  bool parallel() const {
    return threads > 1 && newlines_per_chunk != nullptr && !newlines_per_chunk->empty();
  }
};

// The next `lines` lines of the data from pos, cut into parts (index.threads of them, one when
// there are fewer lines): parts + 1 positions, part k being lines [k * lines / parts,
// (k + 1) * lines / parts), the last position just past the last line. nullopt when the data
// holds fewer lines (the token reader then says why).
std::optional<std::vector<std::size_t>> split_lines(const LineIndex& index, std::size_t pos,
                                                    std::uint64_t lines);

// Parses the lines of a split: parse_line(i, fields) for line i (counted from the split's
// start), returning false when the line is not one record. Parts run on their own threads
// (an exception in one reaches the caller). Returns false when any line failed; otherwise
// true, with `end` just past the last field of the last line.
template <class ParseLine>
bool parse_split_lines(std::string_view data, const std::vector<std::size_t>& split,
                       std::uint64_t lines, ParseLine&& parse_line, std::size_t& end) {
  const std::size_t parts = split.size() - 1;
  std::vector<char> ok(parts, 0);
  std::vector<std::exception_ptr> failures(parts);
  std::size_t last_end = 0;
  // Each part writes what it shares with the others once, at its end: the last part writing
  // last_end on every line put it in the cache line of what the other parts read on every
  // line, and two threads parsed no faster than one (issue 14).
  const auto run = [&](std::size_t k) {
    try {
      const char* stop = data.data() + split[k + 1];
      const char* at = data.data() + split[k];
      const char* fields_end = at;
      for (std::uint64_t i = k * lines / parts; at != stop; ++i) {
        LineFields fields(at, stop);
        if (!parse_line(i, fields) || !fields.done()) return;
        fields_end = fields.end_of_fields();
        at = fields.next_line();
      }
      if (k + 1 == parts) last_end = static_cast<std::size_t>(fields_end - data.data());
      ok[k] = 1;
    } catch (...) {
      failures[k] = std::current_exception();
    }
  };
  run_parts(parts, run);
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  for (char k : ok)
    if (!k) return false;
  end = last_end;
  return true;
}

}  // namespace bzg
