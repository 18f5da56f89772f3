// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier's public interface, for tools that link bzg::certify (find_package(bzg)).
//
//   certify_element:   exact regularity of one Bezier tetrahedron from its control points;
//   certify_mesh_file: exact regularity of every tetrahedron of a Gmsh .msh file.
//
// Control points are exact rationals (RawPoint = std::array<mpq_class, 3>), in storage order:
// layer by layer (k = 0 first), each layer row-ascending (j outer, i inner), i.e. p_000, p_100,
// ..., p_n00, p_010, ..., last p_00n. Verdicts are Regular, Irregular (with a witness point and
// the exact value of det J there) or Inconclusive (a depth or budget limit was reached).
#pragma once

#include <string>
#include <vector>

#include "certify/checks/element.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/checks/regularity.h"

namespace bzg::certify {

// Throws std::invalid_argument when the number of points does not match the degree or the
// degree is outside 1..kMaxCertifyDegree.
inline RegularityResult certify_element(int degree, const std::vector<RawPoint>& control_points,
                                        const RegularityOptions& options = {}) {
  return certify_regularity(ElementNet{degree, control_points}, options);
}

// Throws bzg::InputError for unreadable files and std::invalid_argument for unsupported
// element types.
inline MeshRegularity certify_mesh_file(const std::string& path,
                                        const MeshRegularityOptions& options = {}) {
  return certify_mesh_regularity(read_msh(path), options);
}

}  // namespace bzg::certify
