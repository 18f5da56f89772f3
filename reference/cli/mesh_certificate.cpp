// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/cli/mesh_certificate.h"

#include <chrono>

#include "certify/certify.h"
#include "certify/checks/conformance.h"
#include "certify/checks/mesh_checks.h"

namespace bzg {

MeshCertificate certify_exact_mesh(const ExactMesh& mesh, const PatchFile& patches, unsigned threads) {
  const auto t0 = std::chrono::steady_clock::now();
  MeshCertificate c;
  std::vector<certify::ElementNet> nets;
  std::vector<std::size_t> tags;
  for (const ExactElement& e : mesh.elements) {
    nets.push_back(certify::ElementNet{mesh.degree, e.points});
    tags.push_back(e.tag);
  }
  certify::MeshRegularityOptions options;
  options.threads = threads;
  const auto reg = certify::certify_nets(nets, tags, options);
  c.elements = reg.elements;
  c.regular = reg.regular;
  c.irregular = reg.irregular;
  c.inconclusive = reg.inconclusive;
  for (const auto& f : reg.failures)
    if (c.problems.size() < 10) c.problems.push_back("element " + std::to_string(f.tag) + " is not regular");
  const auto checks =
      certify::check_mesh(nets, tags, std::vector<bool>(nets.size(), true), c.regular == c.elements, threads);
  c.facet_failures = checks.facets.failures.size();
  for (const auto& f : checks.facets.failures)
    if (c.problems.size() < 10)
      c.problems.push_back("element " + std::to_string(f.element) + " facet " + std::to_string(f.facet) + ": " + f.what);
  c.overlapping_pairs = checks.overlaps.size();
  for (const auto& o : checks.overlaps)
    if (c.problems.size() < 10)
      c.problems.push_back("elements " + std::to_string(o.first) + " and " + std::to_string(o.second) + " overlap");
  c.injectivity = checks.injectivity;
  const auto conformance = certify::check_conformance(mesh, nets, certify::patch_triangles(patches));
  c.conformance = conformance.verdict;
  for (const std::string& p : conformance.problems)
    if (c.problems.size() < 10) c.problems.push_back("conformance: " + p);
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

RoundedCertificate certify_rounded_msh(const std::string& path, unsigned threads) {
  certify::MeshRegularityOptions options;
  options.threads = threads;
  const auto r = certify::certify_mesh_file(path, options);
  RoundedCertificate out{r.elements, r.regular, {}};
  for (const auto& f : r.failures) out.not_regular.push_back(f.tag);
  return out;
}

}  // namespace bzg
