// Reads and validates a glidepath tile file (shared/glidepath/tile_format.hpp)
// into caller-provided memory. No heap, no exceptions: every failure is a
// TileError naming the status and the section (and block) at fault.
#pragma once

#include <cstddef>
#include <cstdint>

#include "glidepath/status.hpp"
#include "glidepath/tile_format.hpp"

namespace glidepath::tile {

// The parsed, validated header of a tile file.
struct TileHeader {
    std::uint16_t format_version = 0;
    std::uint32_t nx = 0;
    std::uint32_t ny = 0;
    std::uint16_t nz = 0;
    std::uint16_t nt = 0;
    std::uint16_t block_cells = 0;
    double origin_x_m = 0.0;
    double origin_y_m = 0.0;
    double spacing_m = 0.0;
    ProjectionKind projection_kind = ProjectionKind::transverse_mercator;
    double projection_lat0_deg = 0.0;
    double projection_lon0_deg = 0.0;
    double ellipsoid_a_m = 0.0;
    double ellipsoid_inv_f = 0.0;
    double projection_k0 = 1.0;
    double velocity_step_m_s = 0.0;
    double max_quantisation_error_m_s = 0.0;
    double rms_quantisation_error_m_s = 0.0;
    std::int64_t created_utc_s = 0;
    std::uint32_t axes_offset = 0, axes_size = 0, axes_crc = 0;
    std::uint32_t levels_offset = 0, levels_size = 0, levels_crc = 0;
    std::uint32_t directory_offset = 0, directory_size = 0, directory_crc = 0;
    std::uint32_t file_size = 0;
    char source_label[kSourceLabelBytes + 1] = {};

    std::uint32_t blocks_x() const { return (nx + block_cells - 1u) / block_cells; }
    std::uint32_t blocks_y() const { return (ny + block_cells - 1u) / block_cells; }
    std::uint32_t block_count() const { return blocks_x() * blocks_y(); }
    std::size_t cell_count() const { return static_cast<std::size_t>(nx) * ny; }
    // Number of int16 samples a decoded tile needs (u and v interleaved).
    std::size_t sample_count() const { return cell_count() * nz * nt * 2u; }
};

// What went wrong, where: status plus section, and the block for block errors.
struct TileError {
    Status status = Status::ok;
    TileSection section = TileSection::none;
    std::uint32_t block_index = 0;

    bool ok() const { return status == Status::ok; }
};

// Memory the caller hands over for one decoded tile. Sizes come from
// TileHeader (nt, nz, cell_count(), sample_count()).
struct TileStorage {
    std::int64_t* times_utc_s = nullptr;
    std::size_t time_capacity = 0;
    float* depths_m = nullptr;
    std::size_t depth_capacity = 0;
    std::uint8_t* valid_levels = nullptr;
    std::size_t cell_capacity = 0;
    std::int16_t* samples = nullptr;
    std::size_t sample_capacity = 0;
};

// A decoded tile: the header plus views into the caller's TileStorage.
struct Tile {
    TileHeader header;
    const std::int64_t* times_utc_s = nullptr;
    const float* depths_m = nullptr;
    const std::uint8_t* valid_levels = nullptr;
    const std::int16_t* samples = nullptr;
};

// Parses and checks the header alone (magic, version, CRC, sizes, section
// bounds against size_bytes). Needs only the first kHeaderSizeBytes bytes to
// be valid, but checks section bounds against the whole size_bytes given.
[[nodiscard]] TileError parse_tile_header(const std::uint8_t* bytes, std::size_t size_bytes, TileHeader& header);

// Validates the whole file and decodes it into `storage`; on success `tile`
// views the storage. Fails with capacity_too_small if storage is too small.
[[nodiscard]] TileError load_tile(const std::uint8_t* bytes, std::size_t size_bytes, const TileStorage& storage,
                                  Tile& tile);

// Decodes one block's bit stream (already CRC-checked by the caller) into
// `samples` (sized header.sample_count()), using the tile's valid_levels.
// This is how a replaced block from a forecast update is applied.
[[nodiscard]] TileError decode_tile_block(const TileHeader& header, const std::uint8_t* valid_levels,
                                          std::uint32_t block_index, const std::uint8_t* block_bytes,
                                          std::size_t block_size_bytes, std::int16_t* samples);

}  // namespace glidepath::tile
