#include "glidepath/assert.hpp"

#include <atomic>
#include <cstdio>

namespace glidepath {

namespace {

void write_to_stderr(const char* file, int line, const char* expression) {
    (void)std::fprintf(stderr, "glidepath: internal error: assertion '%s' failed at %s:%d\n", expression, file, line);
}

std::atomic<AssertHandler> g_handler{write_to_stderr};
std::atomic<std::uint32_t> g_failures{0};

}  // namespace

AssertHandler set_assert_handler(AssertHandler handler) {
    return g_handler.exchange(handler != nullptr ? handler : write_to_stderr);
}

void assert_failed(const char* file, int line, const char* expression) {
    g_failures.fetch_add(1);
    g_handler.load()(file, line, expression);
}

std::uint32_t assert_failure_count() { return g_failures.load(); }
void reset_assert_failure_count() { g_failures.store(0); }

}  // namespace glidepath
