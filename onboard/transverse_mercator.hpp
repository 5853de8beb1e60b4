// Ellipsoidal transverse Mercator (Krueger series to n^6, after Karney 2011),
// the local metric frame of a tile: x east, y north, metres, origin at
// (lat0, lon0). Agrees with PROJ's "+proj=tmerc" to millimetres within a few
// hundred km of the origin. No heap, no PROJ.
#pragma once

namespace glidepath {

struct GeoPoint {
    double lat_deg = 0.0;
    double lon_deg = 0.0;
};

struct PlanePoint {
    double x_m = 0.0;
    double y_m = 0.0;
};

class TransverseMercator {
public:
    // Sets up the projection; a_m > 0, inv_f > 1, |lat0| < 90, k0 > 0.
    TransverseMercator(double lat0_deg, double lon0_deg, double a_m, double inv_f, double k0);

    // Geographic (degrees, any longitude) to local plane (metres).
    PlanePoint forward(GeoPoint point) const;
    // Local plane (metres) to geographic; longitude in [-180, 180).
    GeoPoint inverse(PlanePoint point) const;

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
