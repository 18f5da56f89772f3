// SPDX-License-Identifier: AGPL-3.0-or-later
// The mesh-level checks that turn per-element verdicts into a certificate (Certifier II):
// facet conformity, pairwise overlaps of straight elements and linear versions (Sec. 4.6),
// and the injectivity certificate (proofs_notes/injectivity_certificate.md).
#pragma once

#include <string>
#include <vector>

#include "certify/checks/boundary_check.h"
#include "certify/checks/facets.h"
#include "certify/checks/overlaps.h"

namespace bzg::certify {

struct MeshCheckResult {
  FacetCheck facets;
  std::vector<OverlapPair> overlaps;  // linear versions whose interiors intersect
  std::size_t pairwise_elements = 0;  // elements in the pairwise test
  OverlapStats overlap_stats;         // how the pairwise test was decided
  bool pairwise_deferred = false;     // left to finish_overlaps (PairwiseTest::when_needed)
  bool overlaps_by_certificate = false;  // not tested pairwise: the certificate excludes them
  BoundaryCheck boundary;
  std::size_t nodes_sharing_a_position = 0;  // .msh: MshView::nodes_sharing_a_position
  // The injectivity certificate: "certified" (every hypothesis checked), or "not certified:
  // <first failed or unchecked hypothesis>".
  std::string injectivity;
  double facet_seconds = 0;     // facet conformity and the pairwise test
  double boundary_seconds = 0;  // closedness, embedding, enclosed volumes
  bool ok() const;              // no facet error, no overlap, and the certificate holds
};

class MeshView;
// Every check on a mesh view (mesh_view.h): filters first, exact conversion only where they
// cannot decide.
MeshCheckResult check_mesh(const MeshView& mesh, bool all_regular, unsigned threads = 1);

// check_mesh in two steps, so that the checks can run beside the regularity check (they do
// not need its result): the facet, overlap and boundary checks, with `injectivity` left
// empty; then the injectivity verdict from them and the regularity result.
MeshCheckResult check_mesh_geometry(const MeshView& mesh, unsigned threads = 1);
void set_injectivity(MeshCheckResult& r, const MeshView& mesh, bool all_regular);

// The pairwise overlap test at once (run), or only where the injectivity certificate leaves it
// something to find (when_needed). when_needed is for views whose pairwise elements are all
// straight (MshView): a straight element is its own linear version, so an overlapping pair
// contradicts the injective mesh map that the certificate proves
// (proofs_notes/injectivity_certificate.md). With a certificate the test adds nothing; without
// one it finds the witnesses. It took 1.25 of the 1.3 s of an 89,323-element linear sphere.
// (In the exact format a linear version of a curved element can overlap where the elements do
// not: run.)
enum class PairwiseTest { run, when_needed };
MeshCheckResult check_mesh_geometry(const MeshView& mesh, Workers& workers,
                                    PairwiseTest pairwise = PairwiseTest::run);
// After set_injectivity, for PairwiseTest::when_needed: the pairwise test when the
// certificate does not hold, otherwise overlaps_by_certificate. Nothing for run.
void finish_overlaps(MeshCheckResult& r, const MeshView& mesh, Workers& workers);

// The same on exact nets. pairwise[i]: element i takes part in the pairwise overlap test
// (straight elements, and in the exact format every element's linear version).
MeshCheckResult check_mesh(const std::vector<ElementNet>& elements,
                           const std::vector<std::size_t>& tags, const std::vector<bool>& pairwise,
                           bool all_regular, unsigned threads = 1);

// "element T facet f and element U facet g", for a pair of indices into facets.boundary.
std::string facet_pair_text(const MeshCheckResult& r, const std::vector<std::size_t>& tags,
                            const std::pair<std::size_t, std::size_t>& pair);

}  // namespace bzg::certify
