#pragma once
// Invariant checks: active in Debug and sanitizer builds (LANDSITE_ENABLE_ASSERTS), free
// otherwise. A failed check is a bug in landsite, never a user error.

#include <cstdio>
#include <cstdlib>

#if defined(LANDSITE_ENABLE_ASSERTS)
#define LANDSITE_ASSERT(cond)                                                                    \
  do {                                                                                           \
    if (!(cond)) {                                                                               \
      std::fprintf(stderr, "%s:%d: landsite invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                              \
    }                                                                                            \
  } while (false)
#else
#define LANDSITE_ASSERT(cond) ((void)0)
#endif
