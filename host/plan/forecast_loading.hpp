// A forecast for a mission as a tile: a tile file read as it is, or netCDF
// files converted on the fly for the mission's area (its region, or the
// start-goal box grown by the margin, clipped to the forecast).
#pragma once

#include <string>
#include <vector>

#include "plan/mission.hpp"
#include "ingest/tile_file.hpp"

namespace glidepath {

// True if the file starts with the tile magic.
bool is_tile_file(const std::string& path);
// Throws InputError naming the file and what is wrong.
LoadedTile load_forecast(const std::vector<std::string>& inputs, const std::string& u_name, const std::string& v_name,
                         const Mission& mission);

}  // namespace glidepath
