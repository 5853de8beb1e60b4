// Reads and validates a glidepath tile file (shared/glidepath/tile_format.hpp,
// versions 1 and 2) into caller-provided memory, whole or a window of its
// cells and time steps. No heap, no exceptions: every failure is a TileError
// naming the status and the section (and block) at fault.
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
    // Version 2 (budgeted) only; zero in version 1.
    std::uint32_t basis_offset = 0, basis_size = 0, basis_crc = 0;
    std::uint16_t knot_count = 0;
    std::uint8_t mode_count = 0;
    std::uint8_t frequency_count = 0;
    std::uint8_t spatial_factor = 0;
    double coefficient_step_m_s = 0.0;
    // Where a decoded window sits in the file's grid (0 for a whole tile),
    // the file's grid and its forecast's last time (set by the loaders).
    std::uint32_t window_x0 = 0, window_y0 = 0;
    std::uint16_t window_t0 = 0;
    std::uint32_t file_nx = 0, file_ny = 0;
    std::uint16_t file_nt = 0;
    std::int64_t forecast_end_utc_s = 0;

    bool budgeted() const { return format_version == kBudgetedFormatVersion; }
    // A window short of the file along x, y or time (loaded headers only).
    bool cut_in_x() const { return nx < file_nx; }
    bool cut_in_y() const { return ny < file_ny; }
    bool cut_after() const { return static_cast<std::uint32_t>(window_t0) + nt < file_nt; }
    bool cut_before() const { return window_t0 > 0; }
    std::size_t terms_per_knot() const { return term_count(frequency_count); }
    // Chunks of the file: blocks (version 1) or blocks x knots (version 2).
    std::size_t chunk_count() const { return static_cast<std::size_t>(block_count()) * (budgeted() ? knot_count : 1u); }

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

// The part of a file's grid to decode: cells [x0, x0+nx) x [y0, y0+ny) and
// time steps [t0, t0+nt).
struct TileWindow {
    std::uint32_t x0 = 0, y0 = 0, nx = 0, ny = 0;
    std::uint16_t t0 = 0, nt = 0;

    std::size_t cell_count() const { return static_cast<std::size_t>(nx) * ny; }
};

// The whole grid of `header`.
TileWindow whole_tile_window(const TileHeader& header);

// The smallest window of the file holding every cell whose centre lies within
// one cell of [x_min, x_max] x [y_min, y_max] (plane metres) and the steps
// bracketing [t_min, t_max] (UTC s), clipped to the file. `bytes` holds at
// least the axes section (parse_tile_header checked its bounds).
TileWindow tile_window_covering(const TileHeader& header, const std::uint8_t* bytes, double x_min_m, double y_min_m,
                                double x_max_m, double y_max_m, double t_min_utc_s, double t_max_utc_s);

// Scratch bytes the decoder needs for `header` beside the decoded window:
// the file's level counts, one block's ring of two steps (version 1), or the
// basis and two knots of one block's coefficients (version 2).
std::size_t tile_scratch_bytes(const TileHeader& header);

// Memory the caller hands over for one decoded tile or window. Sizes come
// from TileHeader and TileWindow (tile_storage.hpp sizes and carves them).
struct TileStorage {
    std::int64_t* times_utc_s = nullptr;
    std::size_t time_capacity = 0;
    float* depths_m = nullptr;
    std::size_t depth_capacity = 0;
    std::uint8_t* valid_levels = nullptr;
    std::size_t cell_capacity = 0;
    std::int16_t* samples = nullptr;
    std::size_t sample_capacity = 0;
    std::uint8_t* scratch = nullptr;  // tile_scratch_bytes(), 8-byte aligned
    std::size_t scratch_capacity = 0;
};

// A decoded tile or window: its header (for a window, the window's grid:
// nx, ny, nt, origin, and window_x0/y0/t0 its place in the file) plus views
// into the caller's TileStorage.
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

// Validates the header, axes, levels, basis and directory, checks and decodes
// only the chunks `window` needs, into `storage` sized for the window; on
// success `tile` is the window. Version 1 chunks before the window's first
// step are decoded too (each step is coded against the previous one) but
// not kept; version 2 decodes only the knots around the window's steps.
[[nodiscard]] TileError load_tile_window(const std::uint8_t* bytes, std::size_t size_bytes, const TileWindow& window,
                                         const TileStorage& storage, Tile& tile);

// Checks every chunk's bounds and CRC and decodes it (into the caller's
// scratch, nothing kept): what an update is verified with before it
// replaces a tile.
[[nodiscard]] TileError verify_tile(const std::uint8_t* bytes, std::size_t size_bytes, const TileStorage& storage);

// Decodes one version-1 block's bit stream (already CRC-checked by the
// caller) into `samples` (sized header.sample_count()), using the tile's
// valid_levels.
[[nodiscard]] TileError decode_tile_block(const TileHeader& header, const std::uint8_t* valid_levels,
                                          std::uint32_t block_index, const std::uint8_t* block_bytes,
                                          std::size_t block_size_bytes, std::int16_t* samples);

}  // namespace glidepath::tile
