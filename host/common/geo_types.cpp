#include "common/geo_types.hpp"

#include <cmath>

namespace glidepath {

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
