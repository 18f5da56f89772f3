// SPDX-License-Identifier: AGPL-3.0-or-later
// The whole certificate of a Gmsh mesh: the regularity check of every element
// (mesh_regularity.h) and the mesh checks (mesh_checks.h) on one team of options.threads
// threads (issue 14, speed). The regularity check is the team's background work
// (workers.h): on two or more threads its elements fill what the mesh checks' steps leave
// idle, and the rest is done once they end; on one thread it runs first, then the checks.
// The verdicts do not depend on the number of threads.
#pragma once

#include <memory>

#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/checks/mesh_view.h"

namespace bzg::certify {

struct MshCertificate {
  MeshRegularity regularity;
  std::unique_ptr<MshView> view;
  MeshCheckResult checks;  // the injectivity verdict included (set_injectivity)
  // Wall seconds: from the start until the last element's regularity is known (beside the
  // mesh checks on two or more threads), and the view's node ids and straightness.
  double regularity_seconds = 0;
  double conversion_seconds = 0;
};

// Throws as certify_mesh_regularity (the refusals before any work) and MshView. Exceptions
// from any thread reach the caller, the regularity check's first when both parts fail (on
// any number of threads: the mesh checks' failure waits for the regularity check's end).
MshCertificate certify_msh(const MshFile& mesh, const MeshRegularityOptions& options);

}  // namespace bzg::certify
