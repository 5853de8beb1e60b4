// A tile file loaded on the host through the onboard reader, owning its
// memory; failures become InputError messages naming the file and section.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tile_reader.hpp"

namespace glidepath {

struct LoadedTile {
    std::vector<std::uint8_t> bytes;
    std::vector<std::int64_t> times_utc_s;
    std::vector<float> depths_m;
    std::vector<std::uint8_t> valid_levels;
    std::vector<std::int16_t> samples;
    tile::Tile tile;
};

// Describes a reader error for a user: "tile_crc_mismatch in block 3".
std::string describe_tile_error(const tile::TileError& error);

// Reads and validates `path`; throws InputError naming it and the fault.
LoadedTile load_tile_file(const std::string& path);
// The same, from bytes already in memory (`name` used in messages).
LoadedTile load_tile_bytes(std::vector<std::uint8_t> bytes, const std::string& name);

}  // namespace glidepath
