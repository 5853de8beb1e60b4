#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "base/transverse_mercator.hpp"
#include "glidepath/units.hpp"

using glidepath::GeoPoint;
using glidepath::kDegToRad;
using glidepath::PlanePoint;
using glidepath::TransverseMercator;

namespace {
constexpr double kA = 6378137.0, kInvF = 298.257223563;
}

TEST_CASE("the projection origin maps to (0, 0)") {
    for (double lat0 : {-64.0, 0.0, 10.0, 48.25, 55.0, 70.0}) {
        const TransverseMercator tm(lat0, -51.0, kA, kInvF, 1.0);
        const PlanePoint origin = tm.forward(GeoPoint{lat0, -51.0});
        CHECK(std::fabs(origin.x_m) < 1e-6);
        CHECK(std::fabs(origin.y_m) < 1e-6);
    }
}

TEST_CASE("forward then inverse returns the point to well under a millimetre across 600 km") {
    for (double lat0 : {-64.0, 0.0, 48.25, 55.0, 70.0}) {
        const TransverseMercator tm(lat0, 113.0, kA, kInvF, 1.0);
        double worst_m = 0.0;
        for (double x = -300e3; x <= 300e3; x += 25e3) {
            for (double y = -300e3; y <= 300e3; y += 25e3) {
                const GeoPoint geo = tm.inverse(PlanePoint{x, y});
                const PlanePoint back = tm.forward(geo);
                worst_m = std::fmax(worst_m, std::hypot(back.x_m - x, back.y_m - y));
            }
        }
        CAPTURE(lat0);
        CHECK(worst_m < 1e-6);
    }
}

TEST_CASE("x is odd in longitude offset and y increases northward") {
    const TransverseMercator tm(48.0, -51.0, kA, kInvF, 1.0);
    const PlanePoint east = tm.forward(GeoPoint{48.5, -50.0});
    const PlanePoint west = tm.forward(GeoPoint{48.5, -52.0});
    CHECK(east.x_m == doctest::Approx(-west.x_m).epsilon(1e-12));
    CHECK(east.y_m == doctest::Approx(west.y_m).epsilon(1e-12));
    CHECK(tm.forward(GeoPoint{48.6, -51.0}).y_m > tm.forward(GeoPoint{48.5, -51.0}).y_m);
}

TEST_CASE("the projection is conformal: equal scale east and north") {
    const TransverseMercator tm(53.0, -55.0, kA, kInvF, 1.0);
    for (double lat : {51.0, 53.0, 55.0}) {
        for (double lon : {-58.0, -55.0, -52.0}) {
            const double step = 1e-5;
            const PlanePoint p = tm.forward(GeoPoint{lat, lon});
            const PlanePoint pn = tm.forward(GeoPoint{lat + step, lon});
            const PlanePoint pe = tm.forward(GeoPoint{lat, lon + step});
            // Ellipsoid metres per degree north and east at this latitude.
            const double phi = lat * kDegToRad, e2 = (2 - 1 / kInvF) / kInvF;
            const double w = std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
            const double m_north = kA * (1 - e2) / (w * w * w) * kDegToRad * step;
            const double m_east = kA / w * std::cos(phi) * kDegToRad * step;
            const double k_north = std::hypot(pn.x_m - p.x_m, pn.y_m - p.y_m) / m_north;
            const double k_east = std::hypot(pe.x_m - p.x_m, pe.y_m - p.y_m) / m_east;
            CHECK(k_north == doctest::Approx(k_east).epsilon(1e-6));
            // Scale grows with distance from the central meridian: 1 + x^2 / 2R^2.
            CHECK(k_north == doctest::Approx(1.0 + p.x_m * p.x_m / (2 * 6.38e6 * 6.38e6)).epsilon(2e-5));
        }
    }
}

TEST_CASE("longitudes are wrapped: -247 and 113 project to the same place") {
    const TransverseMercator tm(-64.1, 113.1, kA, kInvF, 1.0);
    const PlanePoint a = tm.forward(GeoPoint{-64.0, -247.0});
    const PlanePoint b = tm.forward(GeoPoint{-64.0, 113.0});
    CHECK(a.x_m == doctest::Approx(b.x_m).epsilon(1e-12));
    CHECK(a.y_m == doctest::Approx(b.y_m).epsilon(1e-12));
    CHECK(tm.inverse(a).lon_deg == doctest::Approx(113.0).epsilon(1e-12));
}
