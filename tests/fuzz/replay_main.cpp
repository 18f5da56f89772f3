// SPDX-License-Identifier: AGPL-3.0-or-later
// Replays files through a libFuzzer harness without libFuzzer (any compiler): the regression
// test for inputs the fuzzers found, and a check that the harnesses build and refuse bad input
// cleanly in the normal build. Usage: replay FILE...; exit 0 when every file went through.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::ifstream f(argv[i], std::ios::binary);
    if (!f) {
      std::cerr << "replay: cannot open " << argv[i] << '\n';
      return 2;
    }
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << "replayed " << argc - 1 << " files\n";
  return 0;
}
