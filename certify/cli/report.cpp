// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/cli/report.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace bzg::certify {

namespace {

std::string point_text(const Witness& w) {
  return "(" + w.point[0].get_str() + ", " + w.point[1].get_str() + ", " + w.point[2].get_str() + ")";
}

std::string orders_text(const std::vector<int>& orders) {
  std::string s;
  for (int o : orders) s += (s.empty() ? "" : ", ") + std::to_string(o);
  return s;
}

nlohmann::ordered_json failure_json(const ElementFailure& f) {
  nlohmann::ordered_json witness;
  if (f.result.witness) {
    const Witness& w = *f.result.witness;
    witness = {{"point", {w.point[0].get_str(), w.point[1].get_str(), w.point[2].get_str()}},
               {"det_j", w.det_j.get_str()},
               {"det_j_approx", w.det_j.get_d()}};
  } else {
    witness = {{"reason", f.result.reason}, {"depth", f.result.depth},
               {"subdomains", f.result.subdomains}};
  }
  return {{"element", f.tag}, {"check", "regularity"}, {"verdict", to_string(f.result.verdict)},
          {"witness", witness}};
}

}  // namespace

bool certified(const CertifyReport& r) {
  const auto failed = [](const std::string& s) { return s != "ok" && s != "not-checked"; };
  return r.regularity.regular == r.regularity.elements && !failed(r.checks.facet_errors) &&
         !failed(r.checks.overlaps) && !failed(r.checks.conformance);
}

void write_summary(std::ostream& out, const CertifyReport& r) {
  const MeshRegularity& m = r.regularity;
  out << "mesh           " << r.input << '\n'
      << "elements       " << m.elements << " tetrahedra of order " << orders_text(m.orders) << '\n'
      << "regular        " << m.regular << '\n'
      << "irregular      " << m.irregular << '\n'
      << "inconclusive   " << m.inconclusive << '\n'
      << "filter         decided " << m.by_filter << " of " << m.elements
      << " elements; the others by exact Bernstein bounds and subdivision\n"
      << "facets         " << r.checks.facet_errors << '\n'
      << "overlaps       " << r.checks.overlaps << '\n'
      << "conformance    " << r.checks.conformance << '\n'
      << "time           " << r.seconds << " s\n";
  if (certified(r)) {
    out << "verdict        CERTIFIED: every element is regular (exact)\n";
  } else {
    out << "verdict        NOT CERTIFIED: " << m.irregular << " irregular, " << m.inconclusive
        << " inconclusive\n";
  }
  std::size_t shown = 0;
  for (const ElementFailure& f : m.failures) {
    if (shown++ == kMaxSummaryFailures) {
      out << "  ... " << m.failures.size() - kMaxSummaryFailures << " more in the JSON report\n";
      break;
    }
    out << "  element " << f.tag << ": " << to_string(f.result.verdict);
    if (f.result.witness)
      out << ", det J = " << f.result.witness->det_j.get_d() << " at (u, v, w) = "
          << point_text(*f.result.witness) << " (exact value in the JSON report)";
    else
      out << ", " << f.result.reason;
    out << '\n';
  }
}

void write_json(std::ostream& out, const CertifyReport& r) {
  const MeshRegularity& m = r.regularity;
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.failures.size() && i < kMaxReportedFailures; ++i)
    failures.push_back(failure_json(m.failures[i]));
  const nlohmann::ordered_json j = {
      {"input", r.input},
      {"elements", m.elements},
      {"degree", m.orders.size() == 1 ? nlohmann::ordered_json(m.orders.front())
                                      : nlohmann::ordered_json(m.orders)},
      {"regular", m.regular},
      {"irregular", m.irregular},
      {"inconclusive", m.inconclusive},
      {"decided_by_filter", m.by_filter},
      {"facet_errors", r.checks.facet_errors},
      {"overlaps", r.checks.overlaps},
      {"conformance", r.checks.conformance},
      {"certified", certified(r)},
      {"seconds", r.seconds},
      {"failures", failures}};
  out << j.dump(2) << '\n';
}

}  // namespace bzg::certify
