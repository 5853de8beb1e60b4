// Ellipsoidal transverse Mercator (Krueger series to n^6, after Karney 2011),
// the local metric frame of a tile: x east, y north, metres, origin at
// (lat0, lon0). Agrees with PROJ's "+proj=tmerc" to millimetres within a few
// hundred km of the origin. No heap, no PROJ.
#pragma once

#include <cmath>

namespace glidepath {

struct GeoPoint {
    double lat_deg = 0.0;
    double lon_deg = 0.0;
};

struct PlanePoint {
    double x_m = 0.0;
    double y_m = 0.0;
};

// Straight-line distance in the plane, metres.
// (sqrt of the sum of squares, not std::hypot: plane distances are far from
// overflow, and hypot's care costs several times as much on the search's path.)
inline double distance(PlanePoint a, PlanePoint b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    return std::sqrt(dx * dx + dy * dy);
}

// A vector's geographic components (e.g. a current in m/s east and north).
struct EastNorth {
    double east = 0.0, north = 0.0;
};

// Unit vectors of geographic east and north in the plane at one point. The
// projection is conformal, so the two are orthonormal to rounding.
struct EastNorthBasis {
    double east_x = 1.0, east_y = 0.0, north_x = 0.0, north_y = 1.0;
    // An east/north vector (e.g. a current in m/s) in plane x/y.
    PlanePoint to_plane(double east, double north) const {
        return PlanePoint{east * east_x + north * north_x, east * east_y + north * north_y};
    }
    // A plane x/y vector as east/north.
    EastNorth to_east_north(double x, double y) const {
        return EastNorth{x * east_x + y * east_y, x * north_x + y * north_y};
    }
};

class TransverseMercator {
public:
    // Sets up the projection; a_m > 0, inv_f > 1, |lat0| < 90, k0 > 0.
    TransverseMercator(double lat0_deg, double lon0_deg, double a_m, double inv_f, double k0);

    // Geographic (degrees, any longitude) to local plane (metres).
    PlanePoint forward(GeoPoint point) const;
    // Local plane (metres) to geographic; longitude in [-180, 180).
    GeoPoint inverse(PlanePoint point) const;

    // East and north at `point`, by a 1e-5 degree finite difference.
    EastNorthBasis east_north_basis(GeoPoint point) const;

    double lat0_deg() const { return lat0_deg_; }
    double lon0_deg() const { return lon0_deg_; }

private:
    double lat0_deg_, lon0_deg_;
    double k0_a_rect_;  // k0 times the rectifying radius A
    double e_;          // eccentricity
    double alpha_[6] = {};   // forward series coefficients
    double beta_[6] = {};    // inverse series coefficients
    double y0_m_;       // northing of (lat0, lon0) before the shift to the origin
};

}  // namespace glidepath
