// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer harness for the exact mesh reader (.bzg, certify/io/exact_mesh.h): read or refused
// with an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "certify/io/exact_mesh.h"
#include "certify/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    bzg::parse_exact_mesh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bzg");
  } catch (const bzg::InputError&) {
  }
  return 0;
}
