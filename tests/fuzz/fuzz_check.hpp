#pragma once
// What every harness checks, and how a broken invariant is reported: FUZZ_CHECK prints the
// condition and aborts, which libFuzzer records as a crash with the input that caused it.

#include <cstdio>
#include <cstdlib>

#include "landsite/expected.hpp"

#define FUZZ_CHECK(cond)                                                                \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)

namespace landsite::fuzz {

/// An error of a reader: a reason is given, and the message stays short whatever the input
/// (readers quote at most a bounded piece of it).
inline void check_error(const Error& e) {
  FUZZ_CHECK(!e.detail.empty());
  FUZZ_CHECK(e.message().size() <= 1000);
}

}  // namespace landsite::fuzz
