// Encodes a TileContent into the version-1 tile file bytes
// (shared/glidepath/tile_format.hpp): fixed-point samples, per-block
// predictive Rice coding, CRC-32 on every section.
#pragma once

#include <cstdint>
#include <vector>

#include "ingest/tile_content.hpp"

namespace glidepath {

// Returns the file bytes; throws std::invalid_argument on inconsistent content.
std::vector<std::uint8_t> encode_tile(const TileContent& content);

}  // namespace glidepath
