// Human-readable description of a tile file: header, coverage, axes, land,
// currents and quantisation error. What `glidepath info` prints.
#pragma once

#include <string>

#include "ingest/tile_file.hpp"

namespace glidepath {

std::string summarise_tile(const LoadedTile& loaded, const std::string& name);

}  // namespace glidepath
