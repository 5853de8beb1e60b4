// Compares a decoded tile with the analytic flow it was made from: the
// oracle of the round-trip tests (onboard and host alike).
#pragma once

#include <algorithm>
#include <cmath>

#include "analytic_flow.hpp"
#include "onboard/tile_test_support.hpp"
#include "glidepath/units.hpp"

namespace glidepath::test {

// True if a land or seabed edge lies within 1.5 source cells: there the
// resampler extends the field from wet neighbours only, and the analytic
// value is not what a wet-only interpolation gives.
inline bool near_boundary(const fixtures::AnalyticFlow& flow, double lat, double lon, double depth,
                          double source_resolution_deg) {
    const double r = 1.5 * source_resolution_deg;
    const bool centre_wet = flow.is_water(lat, lon, depth);
    for (int k = 0; k < 16; ++k) {
        const double a = k * kPi / 8;
        const bool wet = flow.is_water(lat + r * std::sin(a), lon + r * std::cos(a) / std::cos(lat * kDegToRad), depth);
        if (wet != centre_wet) return true;
    }
    return false;
}

struct FlowComparison {
    double worst_m_s = 0.0;
    double sum_squares = 0.0;
    std::size_t compared = 0;
    double rms_m_s() const { return compared ? std::sqrt(sum_squares / (2.0 * compared)) : 0.0; }
};

// Compares every valid sample away from boundaries with the analytic flow
// (times taken relative to the tile's first step).
inline FlowComparison compare_with_flow(const tile::Tile& t, const fixtures::AnalyticFlow& flow,
                                        double source_resolution_deg) {
    const tile::TileHeader& h = t.header;
    const TransverseMercator tm = projection_of(h);
    FlowComparison result;
    for (std::size_t y = 0; y < h.ny; ++y) {
        for (std::size_t x = 0; x < h.nx; ++x) {
            const GeoPoint where = tm.inverse(PlanePoint{h.origin_x_m + x * h.spacing_m, h.origin_y_m + y * h.spacing_m});
            for (std::size_t z = 0; z < t.valid_levels[y * h.nx + x]; ++z) {
                if (near_boundary(flow, where.lat_deg, where.lon_deg, t.depths_m[z], source_resolution_deg)) continue;
                for (std::size_t s = 0; s < h.nt; ++s) {
                    const double t_s = static_cast<double>(t.times_utc_s[s] - t.times_utc_s[0]);
                    const fixtures::EastNorth c = flow.at(where.lat_deg, where.lon_deg, t.depths_m[z], t_s);
                    double px, py;
                    east_north_to_plane(tm, where, c.east_m_s, c.north_m_s, px, py);
                    const double su = t.samples[tile::sample_index(s, z, y, x, 0, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                    const double sv = t.samples[tile::sample_index(s, z, y, x, 1, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                    result.worst_m_s = std::max({result.worst_m_s, std::fabs(su - px), std::fabs(sv - py)});
                    result.sum_squares += (su - px) * (su - px) + (sv - py) * (sv - py);
                    ++result.compared;
                }
            }
        }
    }
    return result;
}

}  // namespace glidepath::test
