// The host's current model with the paper's full set of methods: nearest,
// bilinear or bicubic in x/y; nearest, linear, cubic or Akima in depth and in
// time. It interpolates a floating-point grid in the tile's frame, filled
// either from a tile (dequantised) or straight from netCDF (resampled by the
// converter, never quantised). Same edge rules as the onboard model
// (onboard/tile_current_model.hpp); with bilinear/linear/linear on a tile it
// gives the onboard model's answers.
#pragma once

#include <cstdint>
#include <vector>

#include "ingest/axis_interpolation.hpp"
#include "current_field.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_file.hpp"

namespace glidepath {

struct HostInterpolation {
    ResampleMethod horizontal = ResampleMethod::bilinear;
    AxisMethod depth = AxisMethod::linear;
    AxisMethod time = AxisMethod::linear;
};

// Currents on the tile grid in m/s along x/y, NaN where no data.
struct GriddedCurrents {
    std::uint32_t nx = 0, ny = 0;
    double origin_x_m = 0.0, origin_y_m = 0.0, spacing_m = 0.0;
    std::vector<double> depths_m, times_utc_s;
    std::vector<std::uint8_t> valid_levels;
    std::vector<float> values;  // tile::sample_index layout

    static GriddedCurrents from_tile(const tile::Tile& tile);
    // Resamples the forecast as `request` says but keeps full precision.
    static GriddedCurrents from_forecast(const ForecastSource& source, TileRequest request);
};

class GriddedCurrentModel final : public CurrentField {
public:
    GriddedCurrentModel(const GriddedCurrents& grid, HostInterpolation methods);
    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override;
    double first_time_utc_s() const override { return grid_.times_utc_s.front(); }
    double last_time_utc_s() const override { return grid_.times_utc_s.back(); }

private:
    // x/y interpolation of component `c` on level z at step t.
    double horizontal(std::size_t t, std::size_t z, std::size_t c, double fx, double fy, std::size_t ix,
                      std::size_t iy) const;
    double value(std::size_t t, std::size_t z, std::size_t y, std::size_t x, std::size_t c) const;

    const GriddedCurrents& grid_;
    HostInterpolation methods_;
};

}  // namespace glidepath
