// The host's current model with the paper's full set of methods: nearest,
// bilinear or bicubic in x/y; nearest, linear, cubic or Akima in depth and in
// time. It interpolates a floating-point grid in the tile's frame, filled
// either from a tile (dequantised) or straight from netCDF (resampled by the
// converter, never quantised). Same edge rules as the onboard model
// (onboard/ocean/tile_current_model.hpp); with bilinear/linear/linear on a tile it
// gives the onboard model's answers.
#pragma once

#include <cstdint>
#include <vector>

#include "common/interpolation_methods.hpp"
#include "base/current_field.hpp"
#include "ingest/gridded_currents.hpp"

namespace glidepath {

struct HostInterpolation {
    ResampleMethod horizontal = ResampleMethod::bilinear;
    AxisMethod depth = AxisMethod::linear;
    AxisMethod time = AxisMethod::linear;
};

class GriddedCurrentModel final : public CurrentField {
public:
    GriddedCurrentModel(const GriddedCurrents& grid, HostInterpolation methods);
    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override;
    double first_time_utc_s() const override { return grid_.times_utc_s.front(); }
    double last_time_utc_s() const override { return grid_.times_utc_s.back(); }
    // The grid's largest speed times what each axis's interpolation can
    // overshoot by (Keys: 1.25 per axis; cubic and Akima: see the .cpp).
    double speed_bound_m_s() const override { return speed_bound_m_s_; }
    bool varies_with_depth() const override { return grid_.depths_m.size() > 1; }

private:
    // x/y interpolation of component `c` on level z at step t.
    double horizontal(std::size_t t, std::size_t z, std::size_t c, double fx, double fy, std::size_t ix,
                      std::size_t iy) const;
    double value(std::size_t t, std::size_t z, std::size_t y, std::size_t x, std::size_t c) const;

    const GriddedCurrents& grid_;
    HostInterpolation methods_;
    double speed_bound_m_s_ = 0.0;
};

}  // namespace glidepath
