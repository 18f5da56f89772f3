// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/render_kind.h"

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

namespace bzg::render {

namespace {

bool is_letter(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0;
}
bool is_lower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool is_upper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}

std::vector<std::string> words(std::string_view name) {
  std::vector<std::string> out;
  std::string word;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool split = !is_letter(c) || (i > 0 && is_lower(name[i - 1]) && is_upper(c));
    if (split && !word.empty()) out.push_back(std::exchange(word, std::string()));
    if (is_letter(c)) word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (!word.empty()) out.push_back(word);
  return out;
}

bool has_pair(const std::vector<std::string>& w, std::string_view a, std::string_view b) {
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if (w[i] == a && w[i + 1] == b) return true;
  return false;
}

bool has_word(const std::vector<std::string>& w, std::string_view a) {
  for (const std::string& x : w)
    if (x == a) return true;
  return false;
}

// "-n", "- n" or "−n" (U+2212, UTF-8 E2 88 92), then no further letter.
bool names_minus_side(std::string_view name) {
  for (std::size_t i = 0; i < name.size(); ++i) {
    std::size_t j = i;
    if (name[i] == '-')
      j = i + 1;
    else if (name.substr(i, 3) == "\xE2\x88\x92")
      j = i + 3;
    else
      continue;
    while (j < name.size() && name[j] == ' ') ++j;
    if (j < name.size() && (name[j] == 'n' || name[j] == 'N') &&
        (j + 1 == name.size() || !is_letter(name[j + 1])))
      return true;
  }
  return false;
}

}  // namespace

RenderKind kind_from_group_name(std::string_view name) {
  const std::vector<std::string> w = words(name);
  if (has_pair(w, "boundary", "edge")) return RenderKind::BoundaryEdge;
  if (has_pair(w, "inner", "edge")) return RenderKind::InnerEdge;
  if (has_word(w, "straight")) return RenderKind::Straight;
  if (has_word(w, "face"))
    return names_minus_side(name) ? RenderKind::FaceMinus : RenderKind::FacePlus;
  return RenderKind::Other;
}

std::optional<KindSelection> parse_kind_list(std::string_view list, std::string& bad) {
  KindSelection selected{};
  selected[index(RenderKind::Failure)] = true;
  bool any = false;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view word = list.substr(start, comma - start);
    start = comma + 1;
    if (word == "face") {
      selected[index(RenderKind::FacePlus)] = selected[index(RenderKind::FaceMinus)] = true;
    } else if (word == "inner-edge") {
      selected[index(RenderKind::InnerEdge)] = true;
    } else if (word == "boundary-edge") {
      selected[index(RenderKind::BoundaryEdge)] = true;
    } else if (word == "straight") {
      selected[index(RenderKind::Straight)] = true;
    } else if (word == "other") {
      selected[index(RenderKind::Other)] = true;
    } else {
      bad = std::string(word);
      return std::nullopt;
    }
    any = true;
  }
  if (!any) return std::nullopt;
  return selected;
}

std::string kind_label(RenderKind k) {
  switch (k) {
    case RenderKind::FacePlus:
      return "face +n";
    case RenderKind::FaceMinus:
      return "face -n";
    case RenderKind::InnerEdge:
      return "inner edge";
    case RenderKind::BoundaryEdge:
      return "boundary edge";
    case RenderKind::Straight:
      return "straight";
    case RenderKind::Other:
      return "other";
    case RenderKind::Failure:
      return "highlighted";
  }
  return "other";
}

}  // namespace bzg::render
