// A tile file loaded on the host through the onboard reader, owning its
// memory; failures become InputError messages naming the file and section.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tiles/tile_reader.hpp"

namespace glidepath {

struct LoadedTile {
    std::vector<std::uint8_t> bytes;    // the file
    std::vector<std::uint8_t> storage;  // the decoded tile (tile_storage.hpp), viewed by `tile`
    tile::Tile tile;
};

// The decoded content of a whole loaded tile (for re-encoding it: a
// budgeted tile made from a full one, an update against it).
struct TileContent;
TileContent content_of(const LoadedTile& loaded);

// Describes a reader error for a user: "tile_crc_mismatch in block 3".
std::string describe_tile_error(const tile::TileError& error);

// Reads and validates `path`; throws InputError naming it and the fault.
LoadedTile load_tile_file(const std::string& path);
// The same, from bytes already in memory (`name` used in messages).
LoadedTile load_tile_bytes(std::vector<std::uint8_t> bytes, const std::string& name);

}  // namespace glidepath
