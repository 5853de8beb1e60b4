// Builds tile content from an opened forecast: chooses the region, depth
// layers and time window, projects a regular x/y grid onto the source with
// PROJ, resamples u/v at every cell (nearest, bilinear or bicubic), rotates
// them into the tile's x/y axes and quantises them. Streams one time step and
// level at a time; memory is bounded by the output, not the input.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/interpolation_methods.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/horizontal_locator.hpp"
#include "ingest/tile_content.hpp"

namespace glidepath {


struct TileRequest {
    std::optional<GeoBox> region;            // default: the forecast's coverage
    double depth_min_m = 0.0, depth_max_m = 1000.0;
    std::optional<std::int64_t> time_start_utc_s, time_end_utc_s;  // default: all
    double spacing_m = 2000.0;
    ResampleMethod method = ResampleMethod::bilinear;
    double velocity_step_m_s = 1.0 / 512.0;  // max quantisation error is half of it
    std::uint16_t block_cells = 16;
    std::string source_label;
    std::int64_t created_utc_s = 0;
    double memory_budget_bytes = 4.0 * 1073741824.0;  // source rows held at once (the window is read in strips), at most
    double max_source_points = 5.0e8;  // source points read per variable, time step and level, at most
    bool keep_plane_values = false;  // fill TileBuildReport::plane_values_m_s (benchmarks)
};

struct TileBuildReport {
    GeoBox region;
    std::size_t source_time_steps = 0, source_depth_levels = 0;
    std::size_t water_cells = 0;  // cells with at least one valid level
    double max_speed_m_s = 0.0;
    std::vector<std::string> notes;
    // The resampled x/y components before quantisation, laid out like the
    // tile's samples, NaN where no data; only if keep_plane_values.
    std::vector<float> plane_values_m_s;
};

TileContent build_tile(const ForecastSource& source, const TileRequest& request, TileBuildReport& report);

}  // namespace glidepath
