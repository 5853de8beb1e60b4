#include "common/geo_types.hpp"

#include <algorithm>
#include <cmath>

#include "glidepath/units.hpp"

namespace glidepath {

double great_circle_km(GeoPosition a, GeoPosition b) {
    constexpr double kMeanEarthRadiusKm = 6371.0088;
    const double p1 = a.lat_deg * kDegToRad, p2 = b.lat_deg * kDegToRad;
    const double dp = p2 - p1, dl = (b.lon_deg - a.lon_deg) * kDegToRad;
    const double h = std::sin(dp / 2) * std::sin(dp / 2) + std::cos(p1) * std::cos(p2) * std::sin(dl / 2) * std::sin(dl / 2);
    return 2 * kMeanEarthRadiusKm * std::asin(std::min(1.0, std::sqrt(h)));
}

double unwrap_longitude(double lon_deg, double centre_lon_deg) {
    double delta = std::fmod(lon_deg - centre_lon_deg + 180.0, 360.0);
    if (delta < 0.0) delta += 360.0;
    return centre_lon_deg + delta - 180.0;
}

double GeoBox::east_unwrapped_deg() const {
    double east = east_deg;
    while (east < west_deg) east += 360.0;
    while (east >= west_deg + 360.0) east -= 360.0;
    return east;
}

double GeoBox::centre_lon_deg() const {
    const double centre = 0.5 * (west_deg + east_unwrapped_deg());
    return unwrap_longitude(centre, 0.0);
}

}  // namespace glidepath
