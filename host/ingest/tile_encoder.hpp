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

// The header fields every version shares (magic to source label, not the
// sections, not the CRC), written into the kHeaderSizeBytes at `header`.
void write_common_header(std::uint8_t* header, const TileContent& content, std::uint16_t format_version);
// The axes section of `content` (times, then depths).
std::vector<std::uint8_t> tile_axes_section(const TileContent& content);
// The run-length coded levels section of per-cell level counts.
std::vector<std::uint8_t> tile_levels_section(const std::vector<std::uint8_t>& valid_levels);

}  // namespace glidepath
