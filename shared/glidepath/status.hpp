// Status codes shared by the onboard library and the host tools.
// Expected failures are returned as a Status; broken invariants are asserts.
#pragma once

#include <cstdint>

namespace glidepath {

enum class Status : std::uint8_t {
    ok = 0,
    // Tile file problems (reader).
    tile_bad_magic,
    tile_unsupported_version,
    tile_truncated,
    tile_crc_mismatch,
    tile_inconsistent_sizes,
    tile_corrupt_block,
    capacity_too_small,
    invalid_parameters,
};

// Which part of a tile file a tile_* status refers to.
enum class TileSection : std::uint8_t {
    none = 0,
    header,
    axes,
    levels,
    directory,
    block,  // a version-1 block, or a version-2 chunk (its directory index)
    basis,  // version 2: knots, frequencies, depth modes
};

// Returns a stable lower-case identifier for the status (never null).
const char* status_name(Status status);

// Returns a stable lower-case identifier for the section (never null).
const char* tile_section_name(TileSection section);

}  // namespace glidepath
