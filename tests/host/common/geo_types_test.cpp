// Geographic helpers: longitude unwrapping and the great-circle distance
// used to size planning areas, against values worked by hand.
#include <doctest/doctest.h>

#include "common/geo_types.hpp"

using namespace glidepath;

TEST_CASE("great-circle distances on the mean sphere: a degree of latitude, a quarter meridian, across 180") {
    CHECK(great_circle_km({48.0, -51.0}, {49.0, -51.0}) == doctest::Approx(111.195).epsilon(1e-4));  // pi R / 180
    CHECK(great_circle_km({0.0, 0.0}, {90.0, 0.0}) == doctest::Approx(10007.54).epsilon(1e-5));     // pi R / 2
    CHECK(great_circle_km({0.0, 179.5}, {0.0, -179.5}) == doctest::Approx(111.195).epsilon(1e-4));
    CHECK(great_circle_km({10.0, 20.0}, {10.0, 20.0}) == 0.0);
}

TEST_CASE("longitudes unwrap to within 180 degrees of the centre") {
    CHECK(unwrap_longitude(350.0, 0.0) == doctest::Approx(-10.0));
    CHECK(unwrap_longitude(-179.0, 179.0) == doctest::Approx(181.0));
    CHECK(unwrap_longitude(10.0, 10.0) == doctest::Approx(10.0));
}
