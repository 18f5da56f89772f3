// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg-certify's exit when exact arithmetic runs out of memory (certify/cli/out_of_memory.h):
// one line on stderr and exit code 3, where GMP would abort (exit 134). Each case
// runs in a child process under an address-space limit, since the process ends.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <gmp.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstddef>
#include <fstream>
#include <new>
#include <string>

#include "certify/cli/out_of_memory.h"

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer maps terabytes of shadow memory and reports a failed allocation itself
// (it does not return null to the handler): nothing to check in that build.
#define BZG_TEST_OUT_OF_MEMORY 0
#else
#define BZG_TEST_OUT_OF_MEMORY 1
#endif

#if BZG_TEST_OUT_OF_MEMORY
namespace {

constexpr int kLimitReached = 3;
constexpr rlim_t kMargin = rlim_t{1} << 30;  // 1 GiB beyond what the process maps: 8 GB cannot fit
constexpr mp_bitcnt_t kHugeBits = mp_bitcnt_t{1} << 36;

// The address space this process maps now (/proc/self/statm: its size in pages).
rlim_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  rlim_t pages = 0;
  statm >> pages;
  return pages * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

struct Outcome {
  bool exited = false;  // false: killed by a signal (an abort)
  int code = 0;
  std::string stderr_text;
};

// Runs body() in a child with the handler installed (or not) and the limit set.
template <class Body>
Outcome in_child(bool install, Body&& body) {
  int pipe_fds[2];
  REQUIRE(::pipe(pipe_fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::signal(SIGABRT, SIG_DFL);  // not doctest's crash handler, inherited from the parent
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, STDOUT_FILENO);
    ::dup2(pipe_fds[1], STDERR_FILENO);
    ::close(pipe_fds[0]);
    // The parent's whole address space came along (threads' arenas, the test runner): the
    // limit is what is mapped now plus the margin.
    rlimit limit{mapped_bytes() + kMargin, mapped_bytes() + kMargin};
    ::setrlimit(RLIMIT_AS, &limit);
    if (install) bzg::certify::exit_when_out_of_memory("probe", kLimitReached);
    body();
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  Outcome out;
  char buffer[512];
  for (ssize_t got; (got = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    out.stderr_text.append(buffer, static_cast<std::size_t>(got));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  out.exited = WIFEXITED(status);
  out.code = out.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  return out;
}

void huge_gmp_number() {
  mpz_t z;
  mpz_init(z);
  mpz_realloc2(z, kHugeBits);
  mpz_clear(z);
}

// A number grown past what fits: GMP's reallocation function.
void huge_grown_gmp_number() {
  mpz_t z;
  mpz_init_set_ui(z, 1);
  mpz_mul_2exp(z, z, kHugeBits);
  mpz_clear(z);
}

constexpr std::size_t kHugeBytes = std::size_t{1} << 33;  // 8 GB

// operator new called directly: a new-expression paired with its delete may be elided.
void huge_new_block() {
  void* volatile block = ::operator new(kHugeBytes);
  ::operator delete(block);
}

}  // namespace

TEST_CASE("without the handler GMP aborts when a number does not fit (what the handler fixes)") {
  const Outcome o = in_child(false, huge_gmp_number);
  CHECK_FALSE(o.exited);
  MESSAGE("GMP alone: " << o.stderr_text);
}

TEST_CASE("with the handler, a GMP number made or grown, or new[], that does not fit exits 3") {
  for (const auto body : {huge_gmp_number, huge_grown_gmp_number, huge_new_block}) {
    const Outcome o = in_child(true, body);
    CHECK(o.exited);
    CHECK(o.code == kLimitReached);
    CHECK(o.stderr_text == "probe: out of memory\n");
  }
}

TEST_CASE("with the handler, numbers that fit are made and freed as before") {
  const Outcome o = in_child(true, [] {
    mpz_t z;
    mpz_init_set_ui(z, 3);
    mpz_pow_ui(z, z, 1000);
    mpz_t square;
    mpz_init(square);
    mpz_mul(square, z, z);
    const std::size_t bits = mpz_sizeinbase(square, 2);
    const bool right = bits == 2 * mpz_sizeinbase(z, 2) - 1 || bits == 2 * mpz_sizeinbase(z, 2);
    mpz_clear(square);
    mpz_clear(z);
    ::_exit(right ? 0 : 1);
  });
  CHECK(o.exited);
  CHECK(o.code == 0);
  CHECK(o.stderr_text.empty());
}
#endif
