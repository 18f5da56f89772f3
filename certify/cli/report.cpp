// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/cli/report.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace bzg::certify {

namespace {

std::string point_text(const Witness& w) {
  return "(" + w.point[0].get_str() + ", " + w.point[1].get_str() + ", " + w.point[2].get_str() +
         ")";
}

// As the other checks' verdicts: failed (a crossing pair proven), ok, or not-checked (not run,
// or pairs left undecided); it was a boolean or a string (from review).
const char* embedding_verdict(const BoundaryCheck& b) {
  if (!b.crossing.empty()) return "failed";
  if (!b.checked) return "not-checked";
  return b.embedded ? "ok" : "failed";
}

// The irregular elements neither tangled nor inverted, when there are any (Irregularity).
std::string other_kinds(const MeshRegularity& m) {
  std::string out;
  if (m.degenerate > 0)
    out += ", " + std::to_string(m.degenerate) +
           " degenerate: det J = 0 at a point, nowhere found < 0";
  if (m.negative > 0)
    out += ", " + std::to_string(m.negative) + " negative: det J < 0 at a point, nowhere found > 0";
  return out;
}

std::string orders_text(const std::vector<int>& orders) {
  std::string s;
  for (int o : orders) s += (s.empty() ? "" : ", ") + std::to_string(o);
  return s;
}

// Signed volumes (approximate) and their exact signs: > 0 outer surface, < 0 cavity.
nlohmann::ordered_json component_volumes(const BoundaryCheck& b) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < b.component_volumes.size(); ++i)
    out.push_back({{"approx", b.component_volumes[i]}, {"sign", b.component_signs[i]}});
  return out;
}

nlohmann::ordered_json failure_json(const ElementFailure& f) {
  nlohmann::ordered_json witness;
  if (f.result.witness) {
    const Witness& w = *f.result.witness;
    witness = {{"point", {w.point[0].get_str(), w.point[1].get_str(), w.point[2].get_str()}},
               {"det_j", w.det_j.get_str()},
               {"det_j_approx", w.det_j.get_d()}};
  } else {
    witness = {{"reason", f.result.reason},
               {"depth", f.result.depth},
               {"subdomains", f.result.subdomains},
               {"min_det_j_lower_bound", f.result.min_lower_bound},
               {"min_det_j_upper_bound", f.result.min_upper_bound}};
  }
  nlohmann::ordered_json j = {
      {"element", f.tag}, {"check", "regularity"}, {"verdict", to_string(f.result.verdict)}};
  if (f.result.verdict == Verdict::Irregular) j["kind"] = to_string(f.result.kind);
  j["witness"] = witness;
  return j;
}

// How overlaps were excluded or found: the pairwise test's counts, or the certificate.
std::string overlaps_detail(const MeshCheckResult& m) {
  if (m.overlaps_by_certificate)
    return "excluded by the injectivity certificate; " + std::to_string(m.pairwise_elements) +
           " straight elements, no pairwise test needed";
  const OverlapStats& s = m.overlap_stats;
  std::string text =
      std::to_string(m.pairwise_elements) + " straight or linear elements tested pairwise; " +
      std::to_string(s.pairs) + " candidate pairs, " + std::to_string(s.filter_decided) +
      " decided by the filter, " + std::to_string(s.exact_axes) + " axes tested exactly";
  if (s.stopped)
    text += "; testing stopped at " + std::to_string(m.overlaps.size()) + " overlapping pairs";
  return text;
}

}  // namespace

void set_mesh_checks(CertifyReport& r, MeshCheckResult mesh) {
  r.checks.facet_errors = mesh.facets.failures.empty() ? "ok" : "failed";
  if (!mesh.overlaps.empty() ||
      (mesh.boundary.checked && mesh.boundary.closed && !mesh.boundary.embedded))
    r.checks.overlaps = "failed";
  else if (mesh.injectivity == "certified")  // no assumption left: the boundary was checked
    r.checks.overlaps = "ok";
  else
    r.checks.overlaps = "not-checked";
  r.mesh = std::move(mesh);
}

bool certified(const CertifyReport& r) {
  const auto failed = [](const std::string& s) { return s != "ok" && s != "not-checked"; };
  return r.regularity.regular == r.regularity.elements && r.checks.facet_errors == "ok" &&
         r.checks.overlaps == "ok" && !failed(r.checks.conformance);
}

void write_summary(std::ostream& out, const CertifyReport& r) {
  const MeshRegularity& m = r.regularity;
  out << "mesh           " << r.input << '\n'
      << "elements       " << m.elements << " tetrahedra of order " << orders_text(m.orders) << '\n'
      << "regular        " << m.regular << '\n'
      << "irregular      " << m.irregular << " (" << m.tangled << " tangled: det J of both signs, "
      << m.inverted << " inverted: det J < 0 everywhere" << other_kinds(m) << ")\n"
      << "inconclusive   " << m.inconclusive << '\n'
      << "filter         decided " << m.by_filter << " of " << m.elements
      << " elements; the others by exact Bernstein bounds and subdivision\n"
      << "facets         " << r.checks.facet_errors << " (" << r.mesh.facets.interior
      << " interior, " << r.mesh.facets.boundary.size() << " boundary)\n"
      << "overlaps       " << r.checks.overlaps << " (" << overlaps_detail(r.mesh) << ")\n"
      << "injectivity    " << r.mesh.injectivity << '\n'
      << "conformance    " << r.checks.conformance << '\n'
      << "time           " << r.seconds << " s (read " << r.stages.read << ", regularity "
      << r.stages.regularity << ", facets " << r.stages.facets << ", boundary " << r.stages.boundary
      << ")\n";
  std::string skipped;
  for (const auto& [type, count] : m.skipped)
    skipped += (skipped.empty() ? "" : ", ") + std::to_string(count) + " " + type;
  if (certified(r) && !skipped.empty()) {
    out << "verdict        CERTIFIED (tetrahedra only; not checked: " << skipped
        << "): every tetrahedron is regular, facets conform, no overlaps (exact)\n";
  } else if (certified(r)) {
    out << "verdict        CERTIFIED: every element is regular, facets conform, no overlaps "
           "(exact)\n";
  } else {
    out << "verdict        NOT CERTIFIED: " << m.irregular << " irregular, " << m.inconclusive
        << " inconclusive, " << r.mesh.facets.failures.size() << " facet errors, "
        << (r.mesh.overlap_stats.stopped ? "at least " : "") << r.mesh.overlaps.size()
        << " overlapping pairs";
    const std::string prefix = "not certified: ";
    if (r.mesh.injectivity.rfind(prefix, 0) == 0)
      out << "; " << r.mesh.injectivity.substr(prefix.size());
    out << '\n';
  }
  for (std::size_t i = 0; i < r.mesh.facets.failures.size() && i < kMaxSummaryFailures; ++i) {
    const FacetFailure& f = r.mesh.facets.failures[i];
    out << "  elements " << f.element << " and " << f.other << ": " << f.what << '\n';
  }
  for (std::size_t i = 0; i < r.conformance_problems.size() && i < kMaxSummaryFailures; ++i)
    out << "  conformance: " << r.conformance_problems[i] << '\n';
  for (std::size_t i = 0; i < r.mesh.overlaps.size() && i < kMaxSummaryFailures; ++i)
    out << "  elements " << r.mesh.overlaps[i].first << " and " << r.mesh.overlaps[i].second
        << ": interiors intersect\n";
  if (r.mesh.nodes_sharing_a_position > 0)
    out << "  note: " << r.mesh.nodes_sharing_a_position
        << " node tags lie at the position of another node tag: one node here (facets are "
           "matched by position), two to a solver that connects elements by node tags (a "
           "crack)\n";
  if (m.inverted > 0)
    out << "  note: " << m.inverted
        << " inverted elements (det J < 0 everywhere) usually mean a node-order or orientation "
           "convention that differs from Gmsh's, not a bad shape\n";
  std::size_t shown = 0;
  for (const ElementFailure& f : m.failures) {
    if (shown++ == kMaxSummaryFailures) {
      out << "  ... " << m.failures.size() - kMaxSummaryFailures << " more in the JSON report\n";
      break;
    }
    out << "  element " << f.tag << ": " << to_string(f.result.verdict);
    if (f.result.verdict == Verdict::Irregular) out << " (" << to_string(f.result.kind) << ")";
    if (f.result.witness)
      out << ", det J = " << f.result.witness->det_j.get_d()
          << " at (u, v, w) = " << point_text(*f.result.witness)
          << " (exact value in the JSON report)";
    else
      out << ", " << f.result.reason;
    out << '\n';
  }
}

void write_json(std::ostream& out, const CertifyReport& r) {
  const MeshRegularity& m = r.regularity;
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.failures.size() && failures.size() < kMaxReportedFailures; ++i)
    failures.push_back(failure_json(m.failures[i]));
  for (const FacetFailure& f : r.mesh.facets.failures)
    if (failures.size() < kMaxReportedFailures)
      failures.push_back(
          {{"element", f.element},
           {"check", "facet"},
           {"witness", {{"other_element", f.other}, {"facet", f.facet}, {"problem", f.what}}}});
  for (const std::string& what : r.conformance_problems)
    if (failures.size() < kMaxReportedFailures)
      failures.push_back(
          {{"element", nullptr}, {"check", "conformance"}, {"witness", {{"problem", what}}}});
  for (const OverlapPair& p : r.mesh.overlaps)
    if (failures.size() < kMaxReportedFailures)
      failures.push_back(
          {{"element", p.first},
           {"check", "overlap"},
           {"witness", {{"other_element", p.second}, {"problem", "interiors intersect"}}}});
  const nlohmann::ordered_json j = {
      {"input", r.input},
      {"elements", m.elements},
      {"degree", m.orders.size() == 1 ? nlohmann::ordered_json(m.orders.front())
                                      : nlohmann::ordered_json(m.orders)},
      {"regular", m.regular},
      {"irregular", m.irregular},
      {"tangled", m.tangled},
      {"inverted", m.inverted},
      {"degenerate", m.degenerate},
      {"negative", m.negative},
      {"inconclusive", m.inconclusive},
      {"decided_by_filter", m.by_filter},
      {"facet_errors", r.checks.facet_errors},
      {"overlaps", r.checks.overlaps},
      {"conformance", r.checks.conformance},
      {"interior_facets", r.mesh.facets.interior},
      {"boundary_facets", r.mesh.facets.boundary.size()},
      {"nodes_sharing_a_position", r.mesh.nodes_sharing_a_position},
      {"pairwise_checked", r.mesh.pairwise_elements},
      {"overlap_pairs_tested", r.mesh.overlap_stats.pairs},
      {"overlap_pairs_by_filter", r.mesh.overlap_stats.filter_decided},
      {"overlap_axes_exact", r.mesh.overlap_stats.exact_axes},
      {"overlaps_excluded_by_certificate", r.mesh.overlaps_by_certificate},
      {"overlap_pairs_found", r.mesh.overlaps.size()},
      {"overlap_pairs_stopped_at_limit", r.mesh.overlap_stats.stopped},
      {"injectivity",
       {{"verdict", r.mesh.injectivity},
        {"boundary_closed", r.mesh.boundary.closed},
        {"boundary_components", r.mesh.boundary.components},
        {"boundary_planar", r.mesh.boundary.planar},
        {"boundary_pairs_tested", r.mesh.boundary.pairs_tested},
        {"boundary_pairs_by_filter", r.mesh.boundary.pairs_by_filter},
        {"boundary_facets_exact", r.mesh.boundary.exact_facets},
        {"boundary_pairs_crossing", r.mesh.boundary.crossing.size()},
        {"boundary_crossing_stopped_at_limit", r.mesh.boundary.stopped},
        {"boundary_pairs_undecided", r.mesh.boundary.undecided.size()},
        {"boundary_component_volumes", component_volumes(r.mesh.boundary)},
        {"boundary_embedded", embedding_verdict(r.mesh.boundary)}}},
      {"certified", certified(r)},
      {"seconds",
       {{"read", r.stages.read},
        {"regularity", r.stages.regularity},
        {"facets", r.stages.facets},
        {"boundary", r.stages.boundary},
        {"total", r.seconds}}},
      {"failures", failures}};
  // A path or message that is not UTF-8 (a Linux file name can hold any bytes) is written with
  // U+FFFD in its place; JSON must be UTF-8, and the default handler throws (from review).
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace bzg::certify
