// Debug-only precondition checks: compiled out in release builds (NDEBUG), so accessors stay
// as cheap as raw array reads where it matters.
#pragma once

#include <cstdio>
#include <cstdlib>

#ifdef NDEBUG
#define CAUTERY_ASSERT(cond, msg) ((void)0)
#else
#define CAUTERY_ASSERT(cond, msg)                                                                \
    ((cond) ? (void)0                                                                            \
            : (std::fprintf(stderr, "%s:%d: precondition failed: %s (%s)\n", __FILE__, __LINE__, \
                            #cond, msg),                                                         \
               std::abort()))
#endif
