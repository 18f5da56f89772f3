// SPDX-License-Identifier: AGPL-3.0-or-later
// The certificate report of bzg-certify: a human summary and the JSON report.
#pragma once

#include <iosfwd>
#include <string>

#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"

namespace bzg::certify {

// What the mesh-level checks found; "not-checked" until Certifier II fills them in.
struct MeshChecks {
  std::string facet_errors = "not-checked";
  std::string overlaps = "not-checked";
  std::string conformance = "not-checked";
};

struct CertifyReport {
  std::string input;
  MeshRegularity regularity;
  MeshChecks checks;
  MeshCheckResult mesh;  // facets, overlaps, boundary, injectivity
  std::vector<std::string> conformance_problems;
  double seconds = 0;  // total wall time
  // Wall time by stage: reading (and the exact conversion for the mesh checks), regularity,
  // facets (conformity and the pairwise test), boundary (closed, embedded, volumes).
  struct Stages {
    double read = 0, regularity = 0, facets = 0, boundary = 0;
  } stages;
};

// Fills checks.facet_errors and checks.overlaps from mesh: "ok" or "failed"; overlaps is
// "not-checked" when the injectivity certificate cannot be established for another reason
// (an irregular element, an open boundary), since pairwise tests alone do not cover curved
// elements.
void set_mesh_checks(CertifyReport& r, MeshCheckResult mesh);

// Certified: every element regular and no mesh-level check failed.
bool certified(const CertifyReport& r);

void write_summary(std::ostream& out, const CertifyReport& r);
void write_json(std::ostream& out, const CertifyReport& r);

// The report's first failures, at most this many in the JSON and the summary.
constexpr std::size_t kMaxReportedFailures = 100;
constexpr std::size_t kMaxSummaryFailures = 10;

}  // namespace bzg::certify
