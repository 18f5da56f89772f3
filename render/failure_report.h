// SPDX-License-Identifier: AGPL-3.0-or-later
// The elements a bzg-certify JSON report (--report) names: every "element" and every
// witness "other_element" of its "failures" array (regularity, facet and overlap failures;
// conformance failures name no element).
#pragma once

#include <cstddef>
#include <set>
#include <string>

namespace bzg::render {

// Throws InputError (one line, naming the file) when the file cannot be read, is not JSON,
// or has no "failures" array.
std::set<std::size_t> reported_elements(const std::string& path);

}  // namespace bzg::render
