// What every fuzz target shares: an invariant check that stops the run (a
// finding) when a reader accepts input it should not, or hands back values
// it promised never to.
#pragma once

#include <cstdio>
#include <cstdlib>

// Aborts with the failed condition; libFuzzer saves the input as a crash.
#define FUZZ_CHECK(condition)                                                                    \
    do {                                                                                         \
        if (!(condition)) {                                                                      \
            std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                        \
        }                                                                                        \
    } while (0)
