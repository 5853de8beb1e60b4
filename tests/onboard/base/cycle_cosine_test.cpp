// The table cosine and sine against libm over many cycles, large phases
// (UTC seconds over a tidal period) and negative ones.
#include <doctest/doctest.h>

#include <cmath>

#include "base/cycle_cosine.hpp"

using namespace glidepath;

TEST_CASE("the table cosine and sine of a phase in cycles are within 7.6e-5 of libm") {
    double worst = 0.0;
    for (int k = -20000; k <= 20000; ++k) {
        const double cycles = k * 0.000731 + 0.5e-3 * std::sin(k);
        const CosineSine c = cycle_cosine_sine(cycles);
        const double radians = 2.0 * 3.14159265358979323846 * cycles;
        worst = std::fmax(worst, std::fmax(std::fabs(c.cos - std::cos(radians)), std::fabs(c.sin - std::sin(radians))));
    }
    MESSAGE("worst difference " << worst);
    CHECK(worst < 7.6e-5);
    // Exact at the table's points, the quarter cycles included.
    for (const double q : {0.0, 0.25, 0.5, 0.75, 1.0, -0.25, 3.0}) {
        const CosineSine c = cycle_cosine_sine(q);
        CHECK(c.cos == doctest::Approx(std::cos(2.0 * 3.14159265358979323846 * q)).epsilon(1e-12).scale(1.0));
        CHECK(c.sin == doctest::Approx(std::sin(2.0 * 3.14159265358979323846 * q)).epsilon(1e-12).scale(1.0));
    }
    // A UTC time over the M2 period (38 000 cycles): the fraction keeps its precision.
    const double t_utc_s = 1704067200.0 + 1234.5, period_s = 12.4206 * 3600.0;
    const CosineSine c = cycle_cosine_sine(t_utc_s / period_s);
    const double radians = 2.0 * 3.14159265358979323846 * std::fmod(t_utc_s / period_s, 1.0);
    CHECK(std::fabs(c.cos - std::cos(radians)) < 7.6e-5);
    CHECK(std::fabs(c.sin - std::sin(radians)) < 7.6e-5);
}
