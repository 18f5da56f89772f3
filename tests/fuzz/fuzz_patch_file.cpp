// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer harness for the patch file readers (certify/io/patch_file.h): any bytes are either
// read or refused with an InputError; a crash, a sanitizer report, a hang or another exception
// is a bug. Both formats read the same bytes (.bv BezierView, .bpt Newell).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "certify/io/input_error.h"
#include "certify/io/patch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    bzg::parse_bv(text, "fuzz.bv");
  } catch (const bzg::InputError&) {
  }
  try {
    bzg::parse_bpt(text, "fuzz.bpt");
  } catch (const bzg::InputError&) {
  }
  return 0;
}
