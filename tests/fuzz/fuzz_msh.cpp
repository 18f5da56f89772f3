// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer harness for the .msh path (certify/io/msh_file.h): the bytes go to a file, which
// read_msh (the native reader) reads as bzg-certify does; read or refused with an InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "certify/io/input_error.h"
#include "certify/io/msh_file.h"

namespace {

// The fuzzer's one file, removed as the process ends.
struct TempFile {
  std::string path;
  ~TempFile() { std::remove(path.c_str()); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const TempFile file{"/tmp/bzg_fuzz_" + std::to_string(getpid()) + ".msh"};
  const std::string& path = file.path;
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    bzg::read_msh(path);
  } catch (const bzg::InputError&) {
  }
  return 0;
}
