#include "base/glider_frame.hpp"

#include <cmath>

#include "glidepath/units.hpp"

namespace glidepath {

namespace {

// (x, y) turned counter-clockwise by `angle_rad`.
EastNorth turned(double x, double y, double angle_rad) {
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    return EastNorth{c * x - s * y, s * x + c * y};
}

}  // namespace

double utm_central_meridian_deg(double lon_deg) {
    const double wrapped = lon_deg - 360.0 * std::floor((lon_deg + 180.0) / 360.0);  // [-180, 180)
    return 6.0 * std::floor((wrapped + 180.0) / 6.0) - 180.0 + 3.0;
}

double utm_grid_convergence_rad(double lat_deg, double lon_deg) {
    double from_meridian_deg = lon_deg - utm_central_meridian_deg(lon_deg);
    from_meridian_deg -= 360.0 * std::floor((from_meridian_deg + 180.0) / 360.0);
    // The sphere's convergence; the ellipsoid's terms change it by under 0.01
    // degree within a zone.
    return std::atan(std::tan(from_meridian_deg * kDegToRad) * std::sin(lat_deg * kDegToRad));
}

double glider_axes_turn_rad(double lat_deg, double lon_deg, double gps_mag_var_rad) {
    return utm_grid_convergence_rad(lat_deg, lon_deg) - gps_mag_var_rad;
}

EastNorth glider_axes_to_east_north(double lat_deg, double lon_deg, double gps_mag_var_rad, double x, double y) {
    return turned(x, y, -glider_axes_turn_rad(lat_deg, lon_deg, gps_mag_var_rad));
}

EastNorth east_north_to_glider_axes(double lat_deg, double lon_deg, double gps_mag_var_rad, double east, double north) {
    return turned(east, north, glider_axes_turn_rad(lat_deg, lon_deg, gps_mag_var_rad));
}

}  // namespace glidepath
