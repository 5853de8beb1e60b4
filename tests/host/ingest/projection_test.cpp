#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "ingest/proj_transform.hpp"
#include "base/transverse_mercator.hpp"

using namespace glidepath;

TEST_CASE("the onboard transverse Mercator agrees with PROJ to under 1 m across a 600 km tile") {
    struct Centre {
        double lat, lon;
    };
    // Newfoundland shelf, Labrador, Washington, Southern Ocean at -247 E, equator.
    for (const Centre centre : {Centre{48.25, -51.0}, Centre{53.35, -55.75}, Centre{48.1, -125.4}, Centre{-64.1, 113.1},
                                Centre{0.0, 0.0}, Centre{70.0, 20.0}}) {
        const ProjTransverseMercator proj(centre.lat, centre.lon);
        const TransverseMercator onboard(centre.lat, centre.lon, kWgs84SemiMajorAxisM, kWgs84InverseFlattening, 1.0);
        double worst_forward_m = 0.0, worst_inverse_deg = 0.0;
        for (double x = -300e3; x <= 300e3; x += 20e3) {
            for (double y = -300e3; y <= 300e3; y += 20e3) {
                double lat, lon;
                proj.inverse(x, y, lat, lon);
                const PlanePoint p = onboard.forward(GeoPoint{lat, lon});
                worst_forward_m = std::fmax(worst_forward_m, std::hypot(p.x_m - x, p.y_m - y));
                const GeoPoint g = onboard.inverse(PlanePoint{x, y});
                double dlon = std::fabs(g.lon_deg - lon);
                if (dlon > 180) dlon = 360 - dlon;
                worst_inverse_deg = std::fmax(worst_inverse_deg, std::fmax(std::fabs(g.lat_deg - lat), dlon));
            }
        }
        CAPTURE(centre.lat);
        CAPTURE(centre.lon);
        MESSAGE("worst forward difference from PROJ: " << worst_forward_m * 1000 << " mm");
        CHECK(worst_forward_m < 1.0);
        CHECK(worst_forward_m < 0.001);  // in fact millimetre agreement
        CHECK(worst_inverse_deg < 1e-8);  // about a millimetre
    }
}
