// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/cli/out_of_memory.h"

#include <gmp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

namespace bzg::certify {

namespace {

constexpr std::size_t kMaxMessage = 256;

// Set once in main() before any thread starts, read-only afterwards: the whole line, so that
// two threads running out at once each write it in one piece.
struct Exhaustion {
  char message[kMaxMessage] = "out of memory\n";
  std::size_t length = std::strlen("out of memory\n");
  int exit_code = 1;
};
Exhaustion& exhaustion() {
  static Exhaustion e;
  return e;
}

// write(2) and _exit(2) only: another thread may hold malloc's lock, and nothing made since
// the last check may be trusted to be written out.
[[noreturn]] void out_of_memory() {
  const Exhaustion& e = exhaustion();
  const ssize_t ignored = ::write(STDERR_FILENO, e.message, e.length);
  static_cast<void>(ignored);
  ::_exit(e.exit_code);
}

void* allocate(std::size_t n) {
  void* p = std::malloc(n);
  if (p == nullptr && n != 0) out_of_memory();
  return p;
}

void* reallocate(void* p, std::size_t n) {
  void* q = std::realloc(p, n);
  if (q == nullptr && n != 0) out_of_memory();
  return q;
}

void* gmp_reallocate(void* p, std::size_t, std::size_t n) {
  return reallocate(p, n);
}
void gmp_free(void* p, std::size_t) {
  std::free(p);
}

}  // namespace

void exit_when_out_of_memory(const char* program, int exit_code) {
  Exhaustion& e = exhaustion();
  constexpr char kSuffix[] = ": out of memory\n";
  const std::size_t name = std::min(std::strlen(program), kMaxMessage - sizeof kSuffix);
  std::memcpy(e.message, program, name);
  std::memcpy(e.message + name, kSuffix, sizeof kSuffix - 1);
  e.length = name + sizeof kSuffix - 1;
  e.exit_code = exit_code;
  mp_set_memory_functions(allocate, gmp_reallocate, gmp_free);
  std::set_new_handler(out_of_memory);
}

}  // namespace bzg::certify
