// The glider's axes: the UTM grid convergence against the grid itself (the
// turn of grid north along a meridian, by the transverse Mercator of the
// zone), the zone's meridian, and the turn to and from the glider's axes.
#include <doctest/doctest.h>

#include <cmath>

#include "base/glider_frame.hpp"
#include "glidepath/units.hpp"

using namespace glidepath;

namespace {

// Grid north's angle clockwise from true north at a point, measured on the
// zone's own projection: a short step due north runs that far
// counter-clockwise of grid north there.
double measured_convergence_rad(double lat_deg, double lon_deg) {
    const TransverseMercator utm(0.0, utm_central_meridian_deg(lon_deg), 6378137.0, 298.257223563, kUtmScaleFactor);
    const PlanePoint a = utm.forward(GeoPoint{lat_deg - 1e-4, lon_deg}), b = utm.forward(GeoPoint{lat_deg + 1e-4, lon_deg});
    return std::atan2(-(b.x_m - a.x_m), b.y_m - a.y_m);
}

}  // namespace

TEST_CASE("the UTM zone's central meridian, wrapped longitudes included") {
    CHECK(utm_central_meridian_deg(-90.6) == doctest::Approx(-93.0));
    CHECK(utm_central_meridian_deg(129.9) == doctest::Approx(129.0));
    CHECK(utm_central_meridian_deg(0.0) == doctest::Approx(3.0));
    CHECK(utm_central_meridian_deg(-180.0) == doctest::Approx(-177.0));
    CHECK(utm_central_meridian_deg(179.9) == doctest::Approx(177.0));
    CHECK(utm_central_meridian_deg(270.0) == doctest::Approx(-87.0));
}

TEST_CASE("the grid convergence is the turn of a meridian on the zone's projection, to 0.01 degree") {
    double worst_deg = 0.0;
    for (double lat = -75.0; lat <= 75.0; lat += 7.5) {
        for (double lon = -179.5; lon < 180.0; lon += 4.25) {
            const double measured = measured_convergence_rad(lat, lon);
            worst_deg = std::fmax(worst_deg, std::fabs(utm_grid_convergence_rad(lat, lon) - measured) / kDegToRad);
        }
    }
    MESSAGE("worst " << worst_deg << " degrees");
    CHECK(worst_deg < 0.01);
    // modena's and osu684's dives (docs/glider-data.md).
    CHECK(utm_grid_convergence_rad(27.6, -90.6) / kDegToRad == doctest::Approx(1.108).epsilon(0.01));
    CHECK(utm_grid_convergence_rad(20.3, 129.9) / kDegToRad == doctest::Approx(0.312).epsilon(0.02));
    CHECK(utm_grid_convergence_rad(40.0, 3.0) == doctest::Approx(0.0).scale(1.0));
}

TEST_CASE("a vector along the glider's axes turns back to true east/north by the convergence less the GPS variation") {
    const double lat = 20.3, lon = 129.9, mag_var = 3.1 * kDegToRad;
    const double turn = glider_axes_turn_rad(lat, lon, mag_var);
    CHECK(turn == doctest::Approx(utm_grid_convergence_rad(lat, lon) - mag_var));
    // True north along axes turned by -2.79 degrees: north a little east.
    const EastNorth axes = east_north_to_glider_axes(lat, lon, mag_var, 0.0, 0.1);
    CHECK(axes.east == doctest::Approx(-0.1 * std::sin(turn)));
    CHECK(axes.north == doctest::Approx(0.1 * std::cos(turn)));
    CHECK(axes.east > 0.0);
    const EastNorth back = glider_axes_to_east_north(lat, lon, mag_var, axes.east, axes.north);
    CHECK(back.east == doctest::Approx(0.0).scale(1.0));
    CHECK(back.north == doctest::Approx(0.1));
    // Lengths are kept.
    const EastNorth v = glider_axes_to_east_north(lat, lon, mag_var, 0.3, -0.4);
    CHECK(std::hypot(v.east, v.north) == doctest::Approx(0.5));
}
