// SPDX-License-Identifier: AGPL-3.0-or-later
// Regularity of every tetrahedron of a mesh from any tool: Lagrange nodes -> exact Bezier
// control points (lagrange.h), then certify_regularity per element, on K threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "certify/checks/lagrange.h"
#include "certify/checks/regularity.h"
#include "certify/io/msh_file.h"

namespace bzg::certify {

struct ElementFailure {
  std::size_t tag = 0;  // the element's tag in the input file
  RegularityResult result;
};

struct MeshRegularity {
  std::size_t elements = 0;
  std::vector<int> orders;  // distinct element orders present
  std::size_t regular = 0, irregular = 0, inconclusive = 0;
  // Of the irregular ones, by Irregularity.
  std::size_t inverted = 0, tangled = 0, degenerate = 0, negative = 0;
  std::size_t by_filter = 0;              // decided by the floating-point filter alone
  std::vector<ElementFailure> failures;   // every non-regular element, in file order
  // 3-D elements that are not tetrahedra, not checked (only with tetrahedra_only): type, count.
  std::vector<std::pair<std::string, std::size_t>> skipped;
};

struct MeshRegularityOptions {
  RegularityOptions element;
  unsigned threads = 1;
  // Certify the tetrahedra of a mesh that also has other 3-D elements (reported as skipped);
  // without it such a mesh is refused (std::invalid_argument naming the types and counts).
  bool tetrahedra_only = false;
  // Called now and then with (done, total), from one thread at a time (certify_nets: the
  // calling thread; certify_mesh_regularity and certify_msh: any of the check's); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

// Throws std::invalid_argument for element types that are not complete Lagrange tetrahedra
// (serendipity types) or whose order exceeds kMaxCertifyDegree, naming the Gmsh type, and for
// 3-D elements other than tetrahedra unless options.tetrahedra_only. Exceptions thrown while
// checking (in any worker thread, std::bad_alloc included) reach the caller.
MeshRegularity certify_mesh_regularity(const MshFile& mesh, const MeshRegularityOptions& options);

// certify_mesh_regularity in pieces (issue 14, speed), for a team's background work
// (workers.h): piece() checks the next few elements, on any thread, and returns false once
// none is left (or once a piece has thrown); after a piece, options.progress gets (elements
// done, all elements) at most once a second, from one thread at a time. result() once every
// piece has run; before, it throws std::logic_error (an element not checked is never
// counted). The constructor makes the refusals of check_certifiable.
// certify_mesh_regularity is this on a team of its own.
class MeshRegularityRun {
 public:
  // With the blocks' conversions when the caller has them already (lagrange_conversions).
  MeshRegularityRun(const MshFile& mesh, const MeshRegularityOptions& options,
                    SharedConversions conversions = {});
  ~MeshRegularityRun();
  MeshRegularityRun(const MeshRegularityRun&) = delete;
  MeshRegularityRun& operator=(const MeshRegularityRun&) = delete;
  bool piece();
  MeshRegularity result() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The refusals above on their own, before any work (cheap: the element types and degrees):
// made before any check starts (MeshRegularityRun's constructor, and bzg-certify for the
// nets of a .bzg before its mesh checks start beside them), so that a refused input is
// refused at once.
void check_certifiable(const MshFile& mesh, const MeshRegularityOptions& options);
void check_certifiable(const std::vector<ElementNet>& nets, const std::vector<std::size_t>& tags);

// Every tetrahedron of the mesh as an exact Bezier net, with its tag (same order).
std::vector<ElementNet> exact_nets(const MshFile& mesh, std::vector<std::size_t>& tags);

// The same regularity report for nets given directly (the exact mesh format). Throws
// std::invalid_argument, naming the element tag, for a degree outside 1..kMaxCertifyDegree
// or a wrong number of control points, before any work starts.
MeshRegularity certify_nets(const std::vector<ElementNet>& nets,
                            const std::vector<std::size_t>& tags,
                            const MeshRegularityOptions& options);

}  // namespace bzg::certify
