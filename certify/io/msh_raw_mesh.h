// SPDX-License-Identifier: AGPL-3.0-or-later
// The native .msh reader's working state (msh_file.cpp, msh_line_blocks.cpp): what has been
// read so far, before it becomes an MshFile. Internal to the reader.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "certify/io/bulk_vector.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_cursor.h"
#include "certify/io/msh_element_types.h"
#include "certify/io/msh_lines.h"

namespace bzg::msh {

constexpr int kVolumeDim = 3;
constexpr int kSurfaceDim = 2;
constexpr std::size_t kNone = ~std::size_t{0};

// Node tag -> index into the coordinates: a table when the tags are dense (Gmsh numbers nodes
// 1..N), else a hash map. Tag 0 and repeated tags are refused: Gmsh itself would merge them.
// The table holds 32-bit indices (fewer nodes than that, or the map): the element lines are
// parsed on several threads, each looking up its nodes, and a table half the size is half
// the memory traffic between the cores (issue 14).
class NodeIndex {
 public:
  NodeIndex(const std::string& path, const BulkVector<std::size_t>& tags) {
    std::size_t max_tag = 0;
    for (std::size_t t : tags) max_tag = std::max(max_tag, t);
    dense_ = max_tag <= 2 * tags.size() + kSlack && tags.size() < kAbsent;
    if (dense_)
      table_.assign(max_tag + 1, kAbsent);
    else
      map_.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i) {
      if (tags[i] == 0)
        throw InputError(path, 0, "node tag 0 (outside the format: .msh node tags start at 1)");
      const bool fresh =
          dense_ ? std::exchange(table_[tags[i]], static_cast<std::uint32_t>(i)) == kAbsent
                 : map_.emplace(tags[i], i).second;
      if (!fresh) throw InputError(path, 0, "node tag " + std::to_string(tags[i]) + " occurs twice");
    }
  }
  // The index of the node with this tag, or kNone.
  std::size_t find(std::size_t tag) const {
    if (dense_) {
      const std::uint32_t i = tag < table_.size() ? table_[tag] : kAbsent;
      return i == kAbsent ? kNone : i;
    }
    const auto it = map_.find(tag);
    return it != map_.end() ? it->second : kNone;
  }

 private:
  static constexpr std::size_t kSlack = 16;
  static constexpr std::uint32_t kAbsent = ~std::uint32_t{0};
  bool dense_ = true;
  std::vector<std::uint32_t> table_;
  std::unordered_map<std::size_t, std::size_t> map_;
};

// The nodes and the elements kept; element nodes as indices (every node is known by then:
// $Nodes comes first).
struct RawMesh {
  BulkVector<std::size_t> node_tags;
  BulkVector<std::array<double, 3>> coordinates;
  std::optional<NodeIndex> index;  // once $Nodes is read
  // type -> tags, node indices
  std::map<int, std::pair<BulkVector<std::size_t>, BulkVector<std::size_t>>> tetrahedra;
  std::map<int, std::size_t> other_volume;  // type -> count
  std::size_t surface_triangles = 0;
  std::size_t blocks_read_by_lines = 0;
  // MSH 4.1: the entities (dimension, tag) an element block may name, those of $Entities or
  // $PartitionedEntities and of the node blocks (Gmsh 4.8 makes one for a node block that
  // names an unknown entity).
  std::set<std::pair<int, int>> entities;
};

// The first line of a 4.1 $Nodes or $Elements section: number of blocks, of items, smallest
// and largest tag.
struct BlocksHeader {
  std::uint64_t blocks, total, min_tag, max_tag;
};

// Counts `count` elements of type t if it is one of those counted but not kept: 3-D elements
// other than tetrahedra, surface triangles (nothing for a tetrahedron).
void count_other_element(const GmshElementType& t, RawMesh& mesh, std::size_t count);

bool is_tetrahedron(const GmshElementType& t);

// MSH 4.1: why Gmsh 4.8 refuses the file for an element block of type t in entity (dim, tag),
// or nothing. Its reader adds elements only to an entity that exists ("Unknown entity") and is
// of their own dimension ("Trying to add unsupported element"): a certificate of such a file
// would be of a mesh that Gmsh does not read.
std::optional<std::string> refused_element_block(const RawMesh& mesh, int dim, int tag,
                                                 const GmshElementType& t);

// Gmsh's element type `type`, if the certifier reads its elements: a Gmsh type, of a fixed
// number of nodes, not a one-node type; otherwise fails (InputError) naming the type.
const GmshElementType& element_type(MshCursor& in, int type);

// A 4.1 ASCII section read line by line on the index's team (msh_lines.h), the cursor just
// after its header line's values and, on success, just past its last value: the $Nodes or the
// $Elements section of that header. False, with nothing added and the cursor unmoved, when a
// line is not exactly one record or a value is refused: the caller then reads the section
// with the token reader, which names the error.
bool read_node_section_by_lines(MshCursor& in, RawMesh& mesh, const BlocksHeader& header,
                                const LineIndex& lines);
bool read_element_section_by_lines(MshCursor& in, RawMesh& mesh, const BlocksHeader& header,
                                   const LineIndex& lines);

}  // namespace bzg::msh
