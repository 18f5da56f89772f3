// SPDX-License-Identifier: AGPL-3.0-or-later
// A read position in a .msh file held in memory, for the native reader (msh_file.cpp): ASCII
// tokens (std::from_chars, so every double is the correctly rounded value of its decimal, as
// Gmsh's own reader gets it) and raw binary values, each read failing with an InputError that
// names the file and the line (ASCII) or byte offset (binary) instead of running past the end.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "certify/io/input_error.h"

namespace bzg {

// `text` without the spaces, tabs and carriage returns at its end.
inline std::string_view without_trailing_blanks(std::string_view text) {
  const std::size_t last = text.find_last_not_of(" \t\r");
  return text.substr(0, last == std::string_view::npos ? 0 : last + 1);
}

// Gmsh 4.8 reads the lines of its section loop with fgets into 1,024 bytes: a longer line comes
// in pieces, and a piece that starts with "$" is a section line to it (from review: a section
// end hidden at byte 1,023 of a comment line). Lines the certifier scans for section markers
// are refused above this length, which leaves room for the newline.
inline constexpr std::size_t kGmshLineLimit = 1022;

class MshCursor {
 public:
  MshCursor(std::string path, std::string_view data) : path_(std::move(path)), data_(data) {}

  const std::string& path() const { return path_; }
  std::string_view data() const { return data_; }
  std::size_t position() const { return pos_; }
  // Moves the read position (to where a block read line by line ended, msh_lines.h).
  void seek(std::size_t pos) { pos_ = std::min(pos, data_.size()); }
  // Bytes left after the read position: a bound on how many values a count may claim.
  std::size_t remaining() const { return data_.size() - std::min(pos_, data_.size()); }
  bool at_end() { return skip_space() == data_.size(); }
  // A binary file: errors name the byte offset (line numbers mean nothing there).
  void set_binary(bool binary) { binary_ = binary; }
  void set_section(std::string section) { section_ = std::move(section); }

  // The next line, without its end of line; the cursor moves past it.
  std::string_view line() {
    std::string_view out = raw_line();
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    return out;
  }

  // The next line without its newline, a carriage return before it kept: Gmsh compares a
  // section's end line with its opening line's text, carriage return included.
  std::string_view raw_line() {
    if (pos_ >= data_.size()) truncated();
    const std::size_t end = std::min(data_.find('\n', pos_), data_.size());
    const std::string_view out = data_.substr(pos_, end - pos_);
    pos_ = std::min(end + 1, data_.size());
    return out;
  }

  // A line scanned for section markers, within Gmsh's line length (kGmshLineLimit).
  std::string_view marker_line() {
    const std::size_t at = pos_;
    const std::string_view out = raw_line();
    // Binary data has no lines; Gmsh reads the sections it knows there by their structure.
    if (!binary_ && out.size() > kGmshLineLimit) {
      pos_ = at;
      fail("a line of more than " + std::to_string(kGmshLineLimit) +
           " characters where Gmsh looks for section lines (it reads such a line in pieces)");
    }
    return out;
  }

  // The read position starts a line: Gmsh reads a section line only with its "$" in the first
  // column (from review: an indented "$EndNodes" made Gmsh skip to the end of the file).
  bool at_line_start() const { return pos_ == 0 || data_[pos_ - 1] == '\n'; }

  // The next whitespace-separated token.
  std::string_view token() {
    const std::size_t start = skip_space();
    if (start == data_.size()) truncated();
    std::size_t end = start;
    while (end < data_.size() && !is_space(data_[end])) ++end;
    pos_ = end;
    return data_.substr(start, end - start);
  }

  // An ASCII number; `what` names it in the error for anything else.
  template <class T>
  T number(const char* what) {
    const std::size_t start = skip_space();
    if (start == data_.size()) truncated();
    T value{};
    const auto [end, ec] = std::from_chars(data_.data() + start, data_.data() + data_.size(), value);
    if (ec != std::errc() || (end != data_.data() + data_.size() && !is_space(*end))) {
      std::size_t stop = start;
      while (stop < data_.size() && !is_space(data_[stop]) && stop - start < kQuoted) ++stop;
      fail("expected " + std::string(what) + ", found '" +
           std::string(data_.substr(start, stop - start)) + "'" +
           (ec == std::errc::result_out_of_range ? " (out of range)" : ""));
    }
    pos_ = static_cast<std::size_t>(end - data_.data());
    return value;
  }

  // ASCII: nothing but blanks from the read position to the end of its line.
  bool at_line_end() {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) ++pos_;
    return pos_ == data_.size() || data_[pos_] == '\n' || data_[pos_] == '\r';
  }

  // A raw value of the file's byte order (checked to be this machine's by the caller).
  template <class T>
  T binary() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (data_.size() - pos_ < sizeof(T)) truncated();
    T value;
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  // A raw value in a binary section, an ASCII number otherwise.
  template <class T>
  T value(bool in_binary, const char* what) {
    return in_binary ? binary<T>() : number<T>(what);
  }

  // Moves just past the next line equal to `marker` (a section end, its carriage return
  // included if any); every line on the way within Gmsh's length. At the end of the file
  // without it: false where `end_may_follow` (Gmsh, looking for it, reads no more: after the
  // mesh is read that is no loss), else fails as truncated.
  bool skip_past_line(std::string_view marker, bool end_may_follow = false) {
    std::size_t last_line = pos_;
    while (pos_ < data_.size()) {
      last_line = pos_;
      if (marker_line() == marker) return true;
    }
    if (end_may_follow) return false;
    pos_ = last_line;  // the error names the file's last line
    truncated();
  }

  // The next line (blank lines skipped) is `marker` but for its trailing blanks.
  bool next_line_differs_in_blanks(std::string_view marker) {
    const std::size_t start = pos_;
    skip_space();
    const std::string_view found = pos_ < data_.size() ? raw_line() : std::string_view();
    pos_ = start;
    return found != marker && without_trailing_blanks(found) == without_trailing_blanks(marker);
  }

  // How an end line must match its marker (msh_file.cpp, section_end).
  enum class Blanks { exact, trailing_allowed };

  // The next line must be `marker` (its carriage return included if any), with trailing
  // blanks where `blanks` allows them. Whitespace before it is skipped (blank lines, a binary
  // block's newline), but the marker must start a line, or follow binary data directly.
  void expect_line(std::string_view marker, Blanks blanks = Blanks::exact) {
    const std::size_t start = pos_;
    skip_space();
    const std::size_t at = pos_;
    const std::string_view found = marker_line();
    const std::string_view name = without_trailing_blanks(marker);
    pos_ = at;
    if (!at_line_start() && !(binary_ && at == start))
      fail("expected " + std::string(name) +
           (without_trailing_blanks(found) == name
                ? " at the start of a line (Gmsh reads no indented section line)"
                : ""));
    if ((blanks == Blanks::exact ? found : without_trailing_blanks(found)) != marker) {
      if (blanks == Blanks::exact && without_trailing_blanks(found) == name)
        fail("expected " + std::string(name) +
             " with the trailing blanks of its opening line (spaces, tabs, a carriage return: " +
             std::to_string(marker.size() - name.size()) + "), found " +
             std::to_string(found.size() - name.size()) +
             " (Gmsh then skips to the end of the file)");
      fail("expected " + std::string(name));
    }
    marker_line();
  }

  [[noreturn]] void truncated() const {
    fail("truncated file: it ends inside " + (section_.empty() ? std::string("the header") : section_));
  }

  [[noreturn]] void fail(const std::string& message) const {
    if (binary_) throw InputError(path_, 0, message + " (byte " + std::to_string(pos_) + ")");
    std::size_t line = 1;
    for (std::size_t i = 0; i < pos_ && i < data_.size(); ++i) line += data_[i] == '\n';
    throw InputError(path_, line, message);
  }

 private:
  static constexpr std::size_t kQuoted = 24;  // characters of a bad token shown in the error
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  std::size_t skip_space() {
    while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_;
    return pos_;
  }

  std::string path_;
  std::string_view data_;
  std::size_t pos_ = 0;
  bool binary_ = false;
  std::string section_;
};

}  // namespace bzg
