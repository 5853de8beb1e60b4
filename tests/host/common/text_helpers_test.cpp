// The host's small text helpers: CSV cells as RFC 4180 quotes them.
#include <doctest/doctest.h>

#include "common/text_helpers.hpp"

using namespace glidepath;

TEST_CASE("a CSV cell is quoted exactly when it holds a comma, a quote or a line break") {
    CHECK(csv_cell("tidal.toml") == "tidal.toml");
    CHECK(csv_cell("") == "");
    // A closed-loop pair's description (results.csv's member column).
    CHECK(csv_cell("labrador bias seed 0 (bias=0.0989286,0.0864588)") == "\"labrador bias seed 0 (bias=0.0989286,0.0864588)\"");
    CHECK(csv_cell("a \"b\"") == "\"a \"\"b\"\"\"");
    CHECK(csv_cell("two\nlines") == "\"two\nlines\"");
}
