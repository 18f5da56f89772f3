// SPDX-License-Identifier: AGPL-3.0-or-later
// A test shim, loaded with LD_PRELOAD: pthread_create fails (EAGAIN, as when a system is out
// of threads) from its BZG_FAIL_THREADS_AFTER-th call on, and each refusal appends a line to
// the file BZG_FAIL_THREADS_LOG, so that a test can tell the shim was in effect. The
// certifier must then work on the threads it has (tests/cli/check_thread_failure.sh).
#include <dlfcn.h>
#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attr, void* (*start)(void*),
                              void* arg) {
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const auto real = reinterpret_cast<Create>(dlsym(RTLD_NEXT, "pthread_create"));
  static std::atomic<int> calls{0};
  const char* after = std::getenv("BZG_FAIL_THREADS_AFTER");
  if (after != nullptr && calls++ >= std::atoi(after)) {
    if (const char* log = std::getenv("BZG_FAIL_THREADS_LOG")) {
      if (FILE* f = std::fopen(log, "a")) {
        std::fputs("refused\n", f);
        std::fclose(f);
      }
    }
    return EAGAIN;
  }
  return real(thread, attr, start, arg);
}
