// SPDX-License-Identifier: AGPL-3.0-or-later
#include "render/failure_report.h"

#include <nlohmann/json.hpp>

#include <fstream>

#include "certify/io/input_error.h"

namespace bzg::render {

namespace {

void add_tag(const nlohmann::json& value, std::set<std::size_t>& out) {
  if (value.is_number_unsigned()) out.insert(value.get<std::size_t>());
}

}  // namespace

std::set<std::size_t> reported_elements(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the certifier report");
  nlohmann::json report;
  try {
    report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, "not a JSON certifier report (byte " + std::to_string(e.byte) + ")");
  }
  if (!report.is_object() || !report.contains("failures") || !report["failures"].is_array())
    throw InputError(path, 0, "not a bzg-certify report: no \"failures\" array");
  std::set<std::size_t> out;
  for (const nlohmann::json& f : report["failures"]) {
    if (!f.is_object()) continue;
    if (f.contains("element")) add_tag(f["element"], out);
    if (f.contains("witness") && f["witness"].is_object() && f["witness"].contains("other_element"))
      add_tag(f["witness"]["other_element"], out);
  }
  return out;
}

}  // namespace bzg::render
