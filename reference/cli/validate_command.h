// SPDX-License-Identifier: AGPL-3.0-or-later
// `bzg validate INPUT [--json] [--max-depth D]`: the input conditions of Sec. 3.2, one line
// per problem naming the patches (index, record, line, group), the check and the location.
// Exit 0 valid, 1 invalid, 3 inconclusive, 2 unreadable.
#pragma once

#include <iosfwd>
#include <string>

#include "certify/io/exit_code.h"

namespace bzg {

struct ValidateOptions {
  std::string input;
  bool json = false;
  int max_depth = 6;
};

ExitCode run_validate(const ValidateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace bzg
