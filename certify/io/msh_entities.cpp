// SPDX-License-Identifier: AGPL-3.0-or-later
// Gmsh reference manual, "MSH file format" (version 4.1): $Entities and $PartitionedEntities.
#include "certify/io/msh_entities.h"

#include <array>
#include <cstdint>
#include <string>

namespace bzg {

namespace {
using Size = std::uint64_t;
constexpr int kBoxDoubles = 6;    // min x y z, max x y z of a curve, surface or volume
constexpr int kPointDoubles = 3;  // x y z of a point entity

// A count of 4-byte integers that follow, checked against what is left of the file.
Size int_count(MshCursor& in, bool binary, const char* what) {
  const auto count = in.value<Size>(binary, what);
  if (count > in.remaining()) in.fail(std::string(what) + " claims more values than the file holds");
  return count;
}

void ints(MshCursor& in, bool binary, Size count, const char* what) {
  for (Size i = 0; i < count; ++i) in.value<std::int32_t>(binary, what);
}

void doubles(MshCursor& in, bool binary, int count) {
  for (int i = 0; i < count; ++i) in.value<double>(binary, "an entity coordinate");
}
}  // namespace

void read_physical_names(MshCursor& in) {
  const auto count = in.number<std::uint64_t>("the number of physical names");
  in.line();  // the rest of the count's line
  for (std::uint64_t i = 0; i < count; ++i) in.line();
}

void read_entities(MshCursor& in, bool binary, bool partitioned,
                   std::set<std::pair<int, int>>& entities) {
  if (partitioned) {
    in.value<Size>(binary, "the number of partitions");
    const Size ghosts = int_count(in, binary, "the number of ghost entities");
    ints(in, binary, 2 * ghosts, "a ghost entity");  // tag and partition of each
  }
  std::array<Size, 4> counts{};
  for (Size& c : counts) c = int_count(in, binary, "a number of entities");
  for (int dim = 0; dim < 4; ++dim)
    for (Size e = 0; e < counts[static_cast<std::size_t>(dim)]; ++e) {
      entities.emplace(dim, in.value<std::int32_t>(binary, "an entity tag"));
      if (partitioned) {
        ints(in, binary, 2, "a parent entity");  // dimension and tag
        ints(in, binary, int_count(in, binary, "a number of partitions"), "a partition tag");
      }
      doubles(in, binary, dim == 0 ? kPointDoubles : kBoxDoubles);
      ints(in, binary, int_count(in, binary, "a number of physical tags"), "a physical tag");
      if (dim > 0) ints(in, binary, int_count(in, binary, "a number of bounding entities"), "a bounding entity");
    }
}

}  // namespace bzg
