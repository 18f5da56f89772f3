// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier as the test oracle for reference/ (DEVELOPERS.md: "each lemma gets a property
// test that uses the certifier as the oracle"). Only tests include both sides.
#pragma once

#include "certify/checks/regularity.h"
#include "reference/core/bezier_tet.h"

namespace bzg::test {

inline certify::ElementNet to_certify(const BezierTet& h) {
  certify::ElementNet e{h.degree(), {}};
  for (const Vec3& p : h.points()) e.points.push_back(RawPoint{p.x, p.y, p.z});
  return e;
}

inline certify::Verdict certified_verdict(const BezierTet& h) {
  return certify::certify_regularity(to_certify(h)).verdict;
}

}  // namespace bzg::test
