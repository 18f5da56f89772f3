// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/check_mesher_certify.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "certify/certify.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_view.h"
#include "certify/io/exact_mesh.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_file.h"
#include "certify/io/patch_file.h"
#include "reference/cli/mesh_certificate.h"

namespace bzg {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string counts(std::size_t elements, std::size_t regular, std::size_t irregular,
                   std::size_t inconclusive) {
  return std::to_string(elements) + " elements, " + std::to_string(regular) + " regular, " +
         std::to_string(irregular) + " irregular, " + std::to_string(inconclusive) +
         " inconclusive";
}

// The patch facets of the mesh as sides: for each (patch, parameter triangle) how many elements
// carry it. A patch inside the meshed region has an element on both sides of each of its
// facets (the two facet lines match exactly, since facets conform); a patch bounding it (as with
// bzg mesh --interior-only) one everywhere. One side here and two there means the region has a
// hole or a cut at the input, e.g. a dropped element next to a patch, which the certificate,
// knowing nothing of the intended region, accepts. Exact: canonical rationals as keys.
std::string side_problem(const ExactMesh& mesh) {
  std::map<std::string, std::pair<std::size_t, const PatchFacet*>> sides;
  for (const PatchFacet& f : mesh.facets) {
    std::vector<std::string> corners;
    for (const auto& c : f.corners) {
      mpq_class u = c[0], v = c[1];
      u.canonicalize();
      v.canonicalize();
      corners.push_back(u.get_str() + "," + v.get_str());
    }
    std::sort(corners.begin(), corners.end());
    auto& entry =
        sides[std::to_string(f.patch) + ":" + corners[0] + ";" + corners[1] + ";" + corners[2]];
    ++entry.first;
    entry.second = &f;
  }
  const PatchFacet* one = nullptr;
  const PatchFacet* two = nullptr;
  for (const auto& [key, entry] : sides) {
    if (entry.first == 1 && !one) one = entry.second;
    if (entry.first == 2 && !two) two = entry.second;
    if (entry.first > 2)
      return "patch " + std::to_string(entry.second->patch) + " has " +
             std::to_string(entry.first) + " elements on one parameter triangle";
  }
  if (!one || !two) return {};
  return "the input is not consistently inside the mesh: patch " + std::to_string(one->patch) +
         " has an element on one side only at element " + std::to_string(one->element) + " facet " +
         std::to_string(one->facet) + " but on both sides elsewhere (a hole at the input)";
}

OutputCertificate exact_output(const std::string& output, const std::string& input,
                               unsigned threads) {
  const PatchFile patches = read_patch_file(input);
  const ExactMesh mesh = read_exact_mesh(output);
  const MeshCertificate c = certify_exact_mesh(mesh, patches, threads);
  OutputCertificate r;
  const std::string sides = side_problem(mesh);
  if (c.certified() && !sides.empty()) {
    r.summary = "CERTIFIED by the certifier, but " + sides;
    return r;
  }
  r.certified = c.certified();
  if (r.certified) {
    r.summary = "CERTIFIED: " + std::to_string(c.elements) +
                " elements regular, facets conform, no overlaps, injective, conforming to the "
                "input (exact)";
    return r;
  }
  std::string first;
  if (!c.problems.empty())
    first = c.problems.front();
  else if (c.injectivity != "certified")
    first = "injectivity " + c.injectivity;
  else if (c.conformance != "ok")
    first = "conformance " + c.conformance;
  else if (c.elements == 0)
    first = "no elements";
  r.summary = "NOT CERTIFIED: " + counts(c.elements, c.regular, c.irregular, c.inconclusive) +
              ", " + std::to_string(c.facet_failures) + " facet errors, " +
              std::to_string(c.overlapping_pairs) + " overlapping pairs, conformance " +
              c.conformance + (first.empty() ? "" : "; first problem: " + first);
  return r;
}

OutputCertificate rounded_output(const std::string& output, unsigned threads) {
  const MshFile mesh = read_msh(output);
  certify::MeshRegularityOptions options;
  options.threads = threads;
  const certify::MeshRegularity reg = certify::certify_mesh_regularity(mesh, options);
  const bool all_regular = reg.elements > 0 && reg.regular == reg.elements;
  const certify::MeshCheckResult checks =
      certify::check_mesh(certify::MshView(mesh, threads), all_regular, threads);
  OutputCertificate r;
  r.certified = all_regular && checks.ok();
  const std::string conformance = "conformance not-checked (.msh)";
  if (r.certified) {
    r.summary = "CERTIFIED: " + std::to_string(reg.elements) +
                " elements regular, facets conform, no overlaps, injective; " + conformance;
    return r;
  }
  std::string first;
  if (!reg.failures.empty())
    first = "element " + std::to_string(reg.failures.front().tag) + " is not regular";
  else if (!checks.facets.failures.empty())
    first = "element " + std::to_string(checks.facets.failures.front().element) + " facet " +
            std::to_string(checks.facets.failures.front().facet) + ": " +
            checks.facets.failures.front().what;
  else if (!checks.overlaps.empty())
    first = "elements " + std::to_string(checks.overlaps.front().first) + " and " +
            std::to_string(checks.overlaps.front().second) + " overlap";
  else
    first = "injectivity " + checks.injectivity;
  r.summary =
      "NOT CERTIFIED: " + counts(reg.elements, reg.regular, reg.irregular, reg.inconclusive) +
      ", " + std::to_string(checks.facets.failures.size()) + " facet errors, " +
      std::to_string(checks.overlaps.size()) + " overlapping pairs; first problem: " + first;
  return r;
}

}  // namespace

OutputCertificate certify_output(const std::string& output, const std::string& input,
                                 unsigned threads) {
  try {
    if (ends_with(output, ".bzg")) return exact_output(output, input, threads);
    return rounded_output(output, threads);
  } catch (const InputError& e) {
    return OutputCertificate{false, false, std::string("unreadable output: ") + e.what()};
  } catch (const std::invalid_argument& e) {
    return OutputCertificate{false, false, "unreadable output: " + output + ": " + e.what()};
  }
}

}  // namespace bzg
