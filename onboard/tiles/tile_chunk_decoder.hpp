// Version-2 (budgeted) chunk decoding and reconstruction: the part of the
// tile reader that turns a block's knot coefficients into int16 samples of
// a window. Internal to the tile reader (tile_reader.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "tiles/tile_reader.hpp"

namespace glidepath::tile {

// Scratch bytes (beyond the file's level counts) version 2 decoding needs.
std::size_t budgeted_scratch_bytes(const TileHeader& header);

// Checks the basis section's values (knots ascending and covering the
// times, frequencies positive, modes finite); bytes hold the whole file.
TileError check_basis(const TileHeader& header, const std::uint8_t* bytes);

// Decodes the chunks `window` needs into `samples` (window-sized, layout of
// tile::sample_index over the window), using the file's `valid_levels` and
// `scratch` (budgeted_scratch_bytes). The directory is already CRC-checked.
TileError decode_budgeted_window(const TileHeader& header, const std::uint8_t* bytes, std::size_t size_bytes,
                                 const std::uint8_t* valid_levels, const std::int64_t* times_utc_s,
                                 const TileWindow& window, std::int16_t* samples, std::uint8_t* scratch,
                                 std::size_t scratch_bytes);

// Checks and decodes every chunk (nothing kept): verify_tile for version 2.
TileError verify_budgeted_chunks(const TileHeader& header, const std::uint8_t* bytes, std::size_t size_bytes,
                                 const std::uint8_t* valid_levels, std::uint8_t* scratch, std::size_t scratch_bytes);

}  // namespace glidepath::tile
