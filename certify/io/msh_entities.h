// SPDX-License-Identifier: AGPL-3.0-or-later
// The sections of a .msh 4.1 file that come before $Nodes and that the certifier does not need
// ($PhysicalNames, $Entities, $PartitionedEntities), read by their structure as Gmsh reads them
// rather than skipped to their end marker: in a binary file the marker's bytes can occur inside
// the data (a physical tag), and skipping to them would read a different mesh than Gmsh does.
#pragma once

#include <set>
#include <utility>

#include "certify/io/msh_cursor.h"

namespace bzg {

// After the "$PhysicalNames" line: the count, then that many lines (ASCII in every file type).
void read_physical_names(MshCursor& in);

// After the "$Entities" (partitioned: "$PartitionedEntities") line of a 4.1 file; binary as the
// file is. Each entity's dimension and tag go into `entities`; the other values are dropped.
void read_entities(MshCursor& in, bool binary, bool partitioned,
                   std::set<std::pair<int, int>>& entities);

}  // namespace bzg
