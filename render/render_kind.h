// SPDX-License-Identifier: AGPL-3.0-or-later
// The kinds `bzg render` colours, named by the physical groups of a .msh file (README,
// "Pictures"). Kinds are the element kinds of Sec. 4 of the paper: face elements (Sec. 4.2) on
// the +n and -n side of a patch, edge elements (Sec. 4.3) at inner and at boundary edges, and
// straight elements (Sec. 4.4). Display only: no geometry here.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace bzg::render {

enum class RenderKind {
  FacePlus,      // face element on the +n side
  FaceMinus,     // face element on the -n side
  InnerEdge,     // edge element at an inner edge
  BoundaryEdge,  // auxiliary element at a boundary edge
  Straight,      // straight (linear) element
  Other,         // no kind named: a mesh from another tool
  Failure,       // named by a certifier report (--highlight-failures)
};
constexpr std::size_t kRenderKinds = 7;

constexpr std::size_t index(RenderKind k) {
  return static_cast<std::size_t>(k);
}

// The kind a physical-group name names. Case-insensitive words, split at spaces, '-', '_',
// '.', digits and lower-to-upper case changes ("InnerEdge", "inner-edge", "INNER_EDGE"):
// "face", "inner edge", "boundary edge", "straight". The side is a "+n" or "-n" (or U+2212
// "−n") in the name; a face element without "-n" is on the +n side. Other for any other name.
RenderKind kind_from_group_name(std::string_view name);

// The words of --kinds, as the README lists them: face (both sides), inner-edge,
// boundary-edge, straight, other.
using KindSelection = std::array<bool, kRenderKinds>;

// Parses a comma-separated --kinds list; nullopt and the offending word in `bad` for an
// unknown word or an empty list. Failure is always selected: highlighted elements show.
std::optional<KindSelection> parse_kind_list(std::string_view list, std::string& bad);

// "face +n", "inner edge", ...: how the summary and the legend name a kind.
std::string kind_label(RenderKind k);

}  // namespace bzg::render
