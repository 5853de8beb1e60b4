// The second error channel, as F Prime has it: Status (status.hpp) for what
// input can cause, and GLIDEPATH_ASSERT for a broken invariant of our own
// (a bug). A failed assert calls the installed handler with the place and
// the expression, counts it, and then runs the caller's recovery, so that on
// board the replan is abandoned cleanly with an internal_error status
// instead of reading past an array; no exceptions, no heap, no abort unless
// the handler chooses to.
//
//   GLIDEPATH_ASSERT(count <= capacity, return internal_error_result());
#pragma once

#include <cstdint>

namespace glidepath {

// Called for each failed assert (file, line, the expression as written).
using AssertHandler = void (*)(const char* file, int line, const char* expression);

// Installs `handler` (nullptr: the default, which writes one line to stderr);
// returns the previous one.
AssertHandler set_assert_handler(AssertHandler handler);

// What the failed-assert path calls; counts the failure, then the handler.
void assert_failed(const char* file, int line, const char* expression);

// Failed asserts since the program started (or the last reset).
std::uint32_t assert_failure_count();
void reset_assert_failure_count();

}  // namespace glidepath

#define GLIDEPATH_ASSERT(condition, recovery)                                    \
    do {                                                                         \
        if (!(condition)) {                                                      \
            ::glidepath::assert_failed(__FILE__, __LINE__, #condition);          \
            recovery;                                                            \
        }                                                                        \
    } while (false)
