// Tiles built in memory for tests, without netCDF or the encoder: the field is
// given as a function of plane position, depth and time, in m/s along the
// tile's x/y axes, quantised as the converter would.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "analytic_flow.hpp"
#include "tiles/tile_reader.hpp"
#include "tile_test_support.hpp"

namespace glidepath::test {

struct PlaneCurrent {
    double u_m_s = 0.0, v_m_s = 0.0;
    bool water = true;
};

using PlaneField = std::function<PlaneCurrent(double x_m, double y_m, double depth_m, double t_s)>;

struct SyntheticTile {
    std::vector<std::int64_t> times;
    std::vector<float> depths;
    std::vector<std::uint8_t> levels;
    std::vector<std::int16_t> samples;
    tile::Tile tile;
};

// nx x ny cells of `spacing_m` centred on the frame origin (lat0, lon0);
// times are start_utc_s + k * step_s; t_s passed to `field` is since start.
inline SyntheticTile make_synthetic_tile(std::uint32_t nx, std::uint32_t ny, double spacing_m,
                                         const std::vector<float>& depths, std::int64_t start_utc_s, std::int64_t step_s,
                                         std::size_t steps, const PlaneField& field, double lat0 = 48.25,
                                         double lon0 = -51.0) {
    SyntheticTile s;
    tile::TileHeader& h = s.tile.header;
    h.format_version = tile::kFormatVersion;
    h.nx = nx;
    h.ny = ny;
    h.nz = static_cast<std::uint16_t>(depths.size());
    h.nt = static_cast<std::uint16_t>(steps);
    h.block_cells = 16;
    h.spacing_m = spacing_m;
    h.origin_x_m = -0.5 * (nx - 1) * spacing_m;
    h.origin_y_m = -0.5 * (ny - 1) * spacing_m;
    h.projection_lat0_deg = lat0;
    h.projection_lon0_deg = lon0;
    h.ellipsoid_a_m = 6378137.0;
    h.ellipsoid_inv_f = 298.257223563;
    h.projection_k0 = 1.0;
    h.velocity_step_m_s = 1.0 / 512.0;
    s.depths = depths;
    for (std::size_t t = 0; t < steps; ++t) s.times.push_back(start_utc_s + static_cast<std::int64_t>(t) * step_s);
    s.levels.assign(static_cast<std::size_t>(nx) * ny, 0);
    s.samples.assign(h.sample_count(), tile::kNoDataSample);
    for (std::size_t y = 0; y < ny; ++y) {
        for (std::size_t x = 0; x < nx; ++x) {
            const double px = h.origin_x_m + x * spacing_m, py = h.origin_y_m + y * spacing_m;
            std::size_t wet = 0;
            while (wet < depths.size() && field(px, py, depths[wet], 0.0).water) ++wet;
            s.levels[y * nx + x] = static_cast<std::uint8_t>(wet);
            for (std::size_t t = 0; t < steps; ++t) {
                for (std::size_t z = 0; z < wet; ++z) {
                    const PlaneCurrent c = field(px, py, depths[z], static_cast<double>(t * step_s));
                    s.samples[tile::sample_index(t, z, y, x, 0, nx, ny, h.nz)] =
                        static_cast<std::int16_t>(std::lround(c.u_m_s / h.velocity_step_m_s));
                    s.samples[tile::sample_index(t, z, y, x, 1, nx, ny, h.nz)] =
                        static_cast<std::int16_t>(std::lround(c.v_m_s / h.velocity_step_m_s));
                }
            }
        }
    }
    s.tile.times_utc_s = s.times.data();
    s.tile.depths_m = s.depths.data();
    s.tile.valid_levels = s.levels.data();
    s.tile.samples = s.samples.data();
    return s;
}

// The plane field of an analytic flow: its east/north current at the plane
// point's lat/lon, rotated into the frame's axes.
inline PlaneField plane_field_of(const fixtures::AnalyticFlow& flow, double lat0 = 48.25, double lon0 = -51.0) {
    const TransverseMercator tm(lat0, lon0, 6378137.0, 298.257223563, 1.0);
    // The projection of the last point asked about: make_synthetic_tile asks
    // about one cell for every level and step in turn.
    struct Cache {
        double x = NAN, y = NAN;
        GeoPoint where;
        double ex = 0, ey = 0, nx = 0, ny = 0;  // plane components of unit east and north
    };
    auto cache = std::make_shared<Cache>();
    return [flow, tm, cache](double x, double y, double depth, double t) {
        Cache& c = *cache;
        if (x != c.x || y != c.y) {
            c.x = x;
            c.y = y;
            c.where = tm.inverse(PlanePoint{x, y});
            east_north_to_plane(tm, c.where, 1.0, 0.0, c.ex, c.ey);
            east_north_to_plane(tm, c.where, 0.0, 1.0, c.nx, c.ny);
        }
        PlaneCurrent current;
        current.water = flow.is_water(c.where.lat_deg, c.where.lon_deg, depth);
        const fixtures::EastNorth en = flow.at(c.where.lat_deg, c.where.lon_deg, depth, t);
        current.u_m_s = en.east_m_s * c.ex + en.north_m_s * c.nx;
        current.v_m_s = en.east_m_s * c.ey + en.north_m_s * c.ny;
        return current;
    };
}

}  // namespace glidepath::test
