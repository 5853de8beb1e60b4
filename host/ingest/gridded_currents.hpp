// Currents on a tile's grid in floating point: dequantised from a tile, or
// resampled from netCDF by the tile converter without quantisation. What the
// host's interpolating current model (model/gridded_current_model.hpp) reads.
#pragma once

#include <cstdint>
#include <vector>

#include "tiles/tile_reader.hpp"

namespace glidepath {

struct ForecastSource;
struct TileRequest;

// Currents on the tile grid in m/s along x/y, NaN where no data.
struct GriddedCurrents {
    std::uint32_t nx = 0, ny = 0;
    double origin_x_m = 0.0, origin_y_m = 0.0, spacing_m = 0.0;
    std::vector<double> depths_m, times_utc_s;
    std::vector<std::uint8_t> valid_levels;
    std::vector<float> values_m_s;  // tile::sample_index layout
};

// The tile's currents, dequantised.
GriddedCurrents gridded_currents_from_tile(const tile::Tile& tile);
// Resamples the forecast as `request` says but keeps full precision.
GriddedCurrents gridded_currents_from_forecast(const ForecastSource& source, TileRequest request);

}  // namespace glidepath
