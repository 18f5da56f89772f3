// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading .msh through the Gmsh SDK (library bzg_gmsh_io, which links libgmsh): for meshes
// Gmsh holds in memory (tests that mesh with the SDK, `bzg render`), and as the second reader
// the native one (msh_file.h) is compared with. bzg-certify does not use it.
#pragma once

#include <string>

#include "certify/io/msh_file.h"

namespace bzg {

// RAII for gmsh::initialize / finalize, quiet by default. Sessions nest: only the outermost
// initializes and finalizes.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

// Reads the current Gmsh model (after gmsh::open or after meshing in memory). Throws
// InputError (naming `name`) for a NaN or infinite coordinate and for a repeated node tag.
// Caveat (from review): for a partitioned mesh with ghost cells, Gmsh's model holds the ghost
// entities' elements too, so they are counted again here; the native reader reads each
// element of the file once. Comparisons between the two use meshes without ghost cells.
MshFile current_gmsh_model(const std::string& name);

// Opens the file with Gmsh and reads its model. Throws InputError as read_msh does (the
// messages differ). Not thread safe: the Gmsh SDK is one global state. Inside an open
// GmshSession it replaces the current model; otherwise it opens and closes a session of its own.
MshFile read_msh_with_gmsh(const std::string& path);

}  // namespace bzg
