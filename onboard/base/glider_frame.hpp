// A Slocum's own x/y axes, in which it reports its depth-averaged current
// (m_water_vx/vy) and measures its dead reckoning's miss: UTM grid east and
// north at its position, turned back by the magnetic variation its GPS
// reports (m_gps_mag_var, radians as logged). A vector's components along
// them are its true east/north components turned counter-clockwise by the
// grid convergence less m_gps_mag_var. Found from two
// real gliders' files (docs/glider-data.md): the DAC recomputed in these
// axes matches the glider's own to 0.05 mm/s, against 2-3 mm/s taking
// them as true east/north.
#pragma once

#include "base/transverse_mercator.hpp"

namespace glidepath {

// UTM's scale on its central meridian.
inline constexpr double kUtmScaleFactor = 0.9996;

// The central meridian of the standard 6-degree UTM zone holding lon_deg
// (the Norway and Svalbard exceptions are not made).
double utm_central_meridian_deg(double lon_deg);

// The UTM grid convergence at a point, radians: the angle from true north
// to grid north, positive where grid north lies clockwise of it.
double utm_grid_convergence_rad(double lat_deg, double lon_deg);

// The angle, radians counter-clockwise, that turns a vector's true
// east/north components into its components along the glider's axes.
double glider_axes_turn_rad(double lat_deg, double lon_deg, double gps_mag_var_rad);

// A vector along the glider's axes (e.g. m_water_vx/vy) as true east/north,
// and back.
EastNorth glider_axes_to_east_north(double lat_deg, double lon_deg, double gps_mag_var_rad, double x, double y);
EastNorth east_north_to_glider_axes(double lat_deg, double lon_deg, double gps_mag_var_rad, double east, double north);

}  // namespace glidepath
