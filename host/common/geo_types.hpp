// Small geographic value types every host stage passes around: a position,
// a lon/lat box (possibly across the antimeridian), longitude unwrapping.
#pragma once

namespace glidepath {

struct GeoPosition {
    double lat_deg = 0.0, lon_deg = 0.0;
};

struct GeoBox {
    double south_deg = 0.0, west_deg = 0.0, north_deg = 0.0, east_deg = 0.0;
    // Centre longitude, handling boxes that cross the antimeridian (east < west).
    double centre_lon_deg() const;
    double centre_lat_deg() const { return 0.5 * (south_deg + north_deg); }
    // East edge unwrapped to lie within [west, west + 360).
    double east_unwrapped_deg() const;
};

// Longitude shifted by a multiple of 360 to lie within 180 degrees of centre.
double unwrap_longitude(double lon_deg, double centre_lon_deg);

// Great-circle distance on the mean Earth sphere (haversine), km: for sizing
// areas, not for navigation (that is the tile frame's, by PROJ).
double great_circle_km(GeoPosition a, GeoPosition b);

}  // namespace glidepath
