#include <doctest/doctest.h>

#include "flight/dive_profiles.hpp"

using namespace glidepath;

TEST_CASE("dive profiles pair every climb-to and dive-to level with enough amplitude") {
    DiveProfileParameters p;  // 0..200 m, climb-to up to 100 m, amplitude >= 50 m, 3 x 4 levels
    DiveProfileSet set;
    REQUIRE(set.build(p) == Status::ok);
    // climb-to {0, 50, 100} x dive-to {50, 100, 150, 200}, amplitude >= 50:
    // 4 + 3 + 2 profiles.
    REQUIRE(set.size() == 9);
    CHECK(set[0].climb_to_m == 0.0);
    CHECK(set[0].dive_to_m == 50.0);
    CHECK(set[3].dive_to_m == 200.0);
    CHECK(set[8].climb_to_m == 100.0);
    CHECK(set[8].dive_to_m == 200.0);
    for (std::size_t i = 0; i < set.size(); ++i) CHECK(set[i].amplitude_m() >= 50.0);
}

TEST_CASE("one level each gives the single full-amplitude profile") {
    DiveProfileParameters p;
    p.climb_to_levels = 1;
    p.dive_to_levels = 1;
    DiveProfileSet set;
    REQUIRE(set.build(p) == Status::ok);
    REQUIRE(set.size() == 1);
    CHECK(set[0].climb_to_m == 0.0);
    CHECK(set[0].dive_to_m == 200.0);
}

TEST_CASE("inconsistent profile parameters and too many profiles are refused") {
    DiveProfileSet set;
    DiveProfileParameters p;
    p.max_depth_m = 40.0;  // below min_depth + min_amplitude
    CHECK(set.build(p) == Status::invalid_parameters);
    CHECK(set.size() == 0);
    p = DiveProfileParameters{};
    p.climb_to_levels = 0;
    CHECK(set.build(p) == Status::invalid_parameters);
    p = DiveProfileParameters{};
    p.climb_to_levels = 20;
    p.dive_to_levels = 20;
    p.min_amplitude_m = 1.0;
    CHECK(set.build(p) == Status::capacity_too_small);
}
