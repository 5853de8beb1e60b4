// A forecast for a mission as a tile: a tile file read as it is, or netCDF
// files converted on the fly for the mission's area (its region, or the
// start-goal box grown by the margin, clipped to the forecast).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geo_types.hpp"
#include "ingest/tile_file.hpp"

namespace glidepath {

// The area, depths and grid a mission wants converted from netCDF.
struct ForecastArea {
    std::optional<GeoBox> region;             // explicit; else the start-goal box grown by margin_km
    std::optional<GeoPosition> start, goal;
    double margin_km = 50.0;
    double tile_spacing_m = 2000.0;
    double depth_max_m = 1000.0;
    std::optional<std::size_t> realization;  // the member of an ensemble file (its realization dimension)
};

// True if the file starts with the tile magic.
bool is_tile_file(const std::string& path);
// Throws InputError naming the file and what is wrong.
LoadedTile load_forecast(const std::vector<std::string>& inputs, const std::string& u_name, const std::string& v_name,
                         const ForecastArea& area);

}  // namespace glidepath
