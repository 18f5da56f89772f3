// SPDX-License-Identifier: AGPL-3.0-or-later
// The curved layer as files: the exact format (.bzg, certify/io/exact_mesh.h) with the patch
// provenance of every face element's base facet, and Gmsh 4.1 (.msh, Lagrange nodes computed
// exactly, then rounded) with one physical group per kind: "Face +n", "Face -n", "InnerEdge",
// "BoundaryEdge", "BoundaryEdge auxiliary" (the names `bzg render` colours by). Both are
// written to temporary names and renamed at the end, so a failed run leaves no PREFIX.* that
// could pass for a result.
#pragma once

#include <string>
#include <vector>

#include "certify/io/exact_mesh.h"
#include "reference/elements/curved_layer.h"

namespace bzg {

// Elements tagged 1, 2, ... in layer order (face elements, then edge elements); facet 2 (the
// base, corners p_000, p_N00, p_0N0) of each face element is tagged with its input patch and
// the parameter points of those corners: the sub-patch's corners for the Positive side, and
// for the Negative side those of reverse(sub-patch), whose corners are (c0, c2, c1).
ExactMesh exact_layer(const CurvedLayer& layer, int degree);

// Removes PREFIX.bzg and PREFIX.msh (an old result must not pass for this run's), then writes
// both; throws std::runtime_error and leaves neither behind on failure.
void write_layer_files(const std::string& prefix, const CurvedLayer& layer, int degree);

// PREFIX.tmp-PID.ext for PREFIX.ext: where a file is written before it is renamed (the
// extension stays last, since Gmsh picks the format by it).
std::string temporary_path(const std::string& path);

// The paths write_layer_files writes.
std::vector<std::string> layer_file_paths(const std::string& prefix);
void remove_layer_files(const std::string& prefix);

}  // namespace bzg
