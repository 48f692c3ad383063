#pragma once
// Always-on invariant checks for bugs (never for bad input, which throws a named error).

#include <cstdio>
#include <cstdlib>

namespace faultbench::base::internal {
[[noreturn]] inline void check_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "faultbench: internal check failed: %s (%s:%d)\n", expr, file, line);
  std::abort();
}
}  // namespace faultbench::base::internal

// FB_CHECK(cond): aborts with the expression and location when cond is false, in every build.
#define FB_CHECK(cond)                                                                  \
  do {                                                                                  \
    if (!(cond)) ::faultbench::base::internal::check_failed(#cond, __FILE__, __LINE__); \
  } while (false)
