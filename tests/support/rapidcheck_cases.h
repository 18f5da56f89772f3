// SPDX-License-Identifier: AGPL-3.0-or-later
// How many cases a costly property runs (each doctest case runs in its own process under
// ctest, so this is per property): RapidCheck reads RC_PARAMS once, on the first check, so the
// count must be set before it. A user's RC_PARAMS (a seed to reproduce a failure, or a larger
// max_success) wins.
#pragma once

#include <cstdlib>
#include <string>

namespace bzg::test {

inline void limit_rapidcheck_cases(int cases) {
  const std::string params = "max_success=" + std::to_string(cases);
  ::setenv("RC_PARAMS", params.c_str(), 0);
}

}  // namespace bzg::test
