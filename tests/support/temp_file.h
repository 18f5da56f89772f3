// SPDX-License-Identifier: AGPL-3.0-or-later
// A test's temporary file, removed when the object ends: kept as a function's static, one
// file per process (ctest runs a file's test cases side by side, each in its own process),
// removed as the process ends, also when a REQUIRE stops a test case before its own remove.
#pragma once

#include <filesystem>
#include <system_error>

namespace bzg::test {

struct TempFile {
  std::filesystem::path path;
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
};

}  // namespace bzg::test
