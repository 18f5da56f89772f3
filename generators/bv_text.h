// SPDX-License-Identifier: AGPL-3.0-or-later
// BezierView .bv text of generated patches (header-only, bzg::generators), exact: every
// coordinate as GMP writes a canonical rational ("3/4", "-2"), so reading the file back gives
// the same numbers. And malformed variants of such text, one defect each, for readers' tests.
#pragma once

#include <string>
#include <vector>

#include "generators/patch_net.h"

namespace bzg::patchgen {

// Kind 3 (triangle, "3 n") and kind 4 (tensor square, "4 d") records; points one a line. An
// optional comment goes first as a Group line naming what the file is.
inline std::string bv_text(const std::vector<RawPatch>& records, const std::string& group = "") {
  std::string out;
  if (!group.empty()) out += "Group 1 " + group + '\n';
  for (const RawPatch& r : records) {
    out += std::to_string(static_cast<int>(r.kind)) + ' ' + std::to_string(r.degree_u) + '\n';
    for (const Point& p : r.points)
      out += p[0].get_str() + ' ' + p[1].get_str() + ' ' + p[2].get_str() + '\n';
  }
  return out;
}

inline std::string bv_text(const std::vector<Triangle>& patches, const std::string& group = "") {
  std::vector<RawPatch> records;
  for (const Triangle& t : patches) records.push_back(to_raw_patch(t));
  return bv_text(records, group);
}

// One defect in otherwise good .bv text, and the words the reader's one-line error must contain.
struct TextDefect {
  std::string name;      // "truncated", "letters", ...
  std::string text;      // the malformed file
  std::string expected;  // a fixed substring of the reader's message
};

inline const std::vector<std::string>& text_defect_names() {
  static const std::vector<std::string> names{"truncated",    "letters",     "zero-denominator",
                                              "nan",          "infinity",    "degree-zero",
                                              "unknown-kind", "huge-degree", "binary"};
  return names;
}

// Precondition: `good` is bv_text of at least one record without a Group line, and
// which < text_defect_names().size(). `pick` chooses the place (a line of a point).
inline TextDefect text_defect(const std::string& good, std::size_t which, std::size_t pick) {
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < good.size();) {
    const std::size_t end = good.find('\n', at);
    lines.push_back(good.substr(at, end - at));
    at = end + 1;
  }
  // A point line of the first record: lines 1 .. (first record's point count).
  std::size_t points = 1;
  while (points < lines.size() && lines[points].find(' ') != lines[points].rfind(' ')) ++points;
  const std::size_t line = 1 + pick % (points - 1);
  const auto join = [&] {
    std::string s;
    for (const std::string& l : lines) s += l + '\n';
    return s;
  };
  const auto replace_first_number = [&](const std::string& with) {
    lines[line] = with + lines[line].substr(lines[line].find(' '));
    return join();
  };
  const std::string name = text_defect_names()[which];
  const std::string header_degree = lines[0].substr(0, lines[0].find(' '));
  if (name == "truncated") {
    // Cut in the middle of the last record's points: the count says more must follow.
    std::string s = join();
    return {name, s.substr(0, s.rfind('\n', s.size() - 2) + 1), "unexpected end of file"};
  }
  if (name == "letters")
    return {name, replace_first_number("one"), "expected a number, found 'one'"};
  if (name == "zero-denominator") return {name, replace_first_number("1/0"), "zero denominator"};
  if (name == "nan") return {name, replace_first_number("nan"), "NaN is not a coordinate"};
  if (name == "infinity")
    return {name, replace_first_number("-inf"), "an infinity is not a coordinate"};
  if (name == "degree-zero") {
    lines[0] = header_degree + " 0";
    return {name, join(), "must be at least 1"};
  }
  if (name == "unknown-kind") {
    lines[0] = "7" + lines[0].substr(lines[0].find(' '));
    return {name, join(), "unknown patch kind 7"};
  }
  if (name == "huge-degree") {
    lines[0] = header_degree + " 1000000";
    return {name, join(), "exceeds the supported maximum"};
  }
  lines[line] += std::string(" \x01\x02", 3);  // binary: control bytes in a number line
  return {name, join(), "not a text file"};
}

}  // namespace bzg::patchgen
