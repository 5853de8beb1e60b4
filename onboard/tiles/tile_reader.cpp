#include "tiles/tile_reader.hpp"

#include <cmath>

#include "tiles/bit_reader.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "tiles/tile_chunk_decoder.hpp"
#include "tiles/tile_chunks.hpp"

namespace glidepath::tile {

namespace {

TileError fail(Status status, TileSection section, std::uint32_t block_index = 0) {
    return tile_failure(status, section, block_index);
}


// True when [offset, offset+size) lies inside [kHeaderSizeBytes, limit).
bool section_fits(std::uint32_t offset, std::uint32_t size, std::uint64_t limit) {
    return offset >= kHeaderSizeBytes && static_cast<std::uint64_t>(offset) + size <= limit;
}

TileError check_section(std::uint32_t offset, std::uint32_t size, std::uint32_t crc, const std::uint8_t* bytes,
                        std::size_t size_bytes, TileSection section) {
    if (!section_fits(offset, size, size_bytes)) return fail(Status::tile_truncated, section);
    if (crc32(bytes + offset, size) != crc) return fail(Status::tile_crc_mismatch, section);
    return {};
}

// Expands the run-length coded levels section into one count per cell.
TileError decode_levels(const std::uint8_t* section, std::size_t size, const TileHeader& header,
                        std::uint8_t* valid_levels) {
    const std::size_t cells = header.cell_count();
    std::size_t pos = 0, cell = 0;
    while (pos < size) {
        std::uint64_t run = 0;
        unsigned shift = 0;
        std::uint8_t byte = 0x80;
        while ((byte & 0x80u) != 0u) {
            if (pos >= size || shift > 28) return fail(Status::tile_inconsistent_sizes, TileSection::levels);
            byte = section[pos++];
            run |= static_cast<std::uint64_t>(byte & 0x7Fu) << shift;
            shift += 7;
        }
        if (pos >= size || run == 0 || run > cells - cell) return fail(Status::tile_inconsistent_sizes, TileSection::levels);
        const std::uint8_t levels = section[pos++];
        if (levels > header.nz) return fail(Status::tile_inconsistent_sizes, TileSection::levels);
        for (std::uint64_t k = 0; k < run; ++k) valid_levels[cell++] = levels;
    }
    if (cell != cells) return fail(Status::tile_inconsistent_sizes, TileSection::levels);
    return {};
}

// Where a version-1 decoder puts sample (t, z, y, x, c): the whole tile's
// array, or one block's ring of `ring` steps (ring 0: no ring).
struct SampleLayout {
    std::int16_t* base = nullptr;
    std::size_t x0 = 0, y0 = 0, row_cells = 0, level_stride = 0, time_stride = 0, ring = 0;

    std::int16_t& at(std::size_t t, std::size_t z, std::size_t y, std::size_t x, std::size_t c) const {
        const std::size_t slot = ring != 0 ? t % ring : t;
        return base[slot * time_stride + z * level_stride + (((y - y0) * row_cells + (x - x0)) << 1) + c];
    }
};

// One block's ring of two steps in the scratch (8-byte aligned).
SampleLayout block_ring(const TileHeader& header, const BlockCells& cells, std::uint8_t* scratch) {
    SampleLayout ring;
    ring.base = reinterpret_cast<std::int16_t*>(scratch);
    ring.x0 = cells.x0;
    ring.y0 = cells.y0;
    ring.row_cells = cells.width();
    ring.level_stride = 2u * cells.count();
    ring.time_stride = ring.level_stride * header.nz;
    ring.ring = 2;
    return ring;
}

// Decodes a version-1 block's steps 0..last_step into `layout`, calling
// step_done(t) after each step. The whole stream must be consumed when
// last_step is the tile's last step.
template <class StepDone>
TileError decode_block_steps(const TileHeader& header, const std::uint8_t* valid_levels, std::uint32_t block_index,
                             const std::uint8_t* block_bytes, std::size_t block_size_bytes, const SampleLayout& layout,
                             std::size_t last_step, StepDone step_done) {
    if (block_index >= header.block_count()) return fail(Status::tile_inconsistent_sizes, TileSection::block, block_index);
    const std::size_t nx = header.nx, nz = header.nz;
    const BlockCells cells = block_cells_of(header, block_index);
    const std::uint8_t deepest_levels = deepest_levels_of(header, valid_levels, cells);
    BitReader bits(block_bytes, block_size_bytes);
    for (std::size_t t = 0; t <= last_step; ++t) {
        for (std::size_t z = 0; z < nz; ++z) {
            for (std::size_t c = 0; c < 2; ++c) {
                if (z >= deepest_levels) {
                    for (std::size_t y = cells.y0; y < cells.y1; ++y) {
                        for (std::size_t x = cells.x0; x < cells.x1; ++x) layout.at(t, z, y, x, c) = kNoDataSample;
                    }
                    continue;
                }
                const bool temporal = bits.read_bit() != 0u;
                const bool planar = bits.read_bit() != 0u;
                const std::uint32_t rice_k = bits.read_bits(kRiceParameterBits);
                if (temporal && t == 0) return fail(Status::tile_corrupt_block, TileSection::block, block_index);
                const auto valid = [&](std::size_t x, std::size_t y) { return valid_levels[y * nx + x] > z; };
                // The field coded for a cell: the sample, or its change since t-1.
                const auto field = [&](std::size_t x, std::size_t y) -> std::int32_t {
                    const std::int32_t now = layout.at(t, z, y, x, c);
                    return temporal ? now - layout.at(t - 1, z, y, x, c) : now;
                };
                const auto store = [&](std::size_t x, std::size_t y, std::int32_t value) {
                    if (temporal) value += layout.at(t - 1, z, y, x, c);
                    if (value > kMaxAbsSample || value < -kMaxAbsSample) return false;
                    layout.at(t, z, y, x, c) = static_cast<std::int16_t>(value);
                    return true;
                };
                for (std::size_t y = cells.y0; y < cells.y1; ++y) {
                    for (std::size_t x = cells.x0; x < cells.x1; ++x) {
                        if (!valid(x, y)) layout.at(t, z, y, x, c) = kNoDataSample;
                    }
                }
                if (!decode_plane_residuals(bits, planar, rice_k, cells, valid, field, store)) {
                    return fail(Status::tile_corrupt_block, TileSection::block, block_index);
                }
            }
        }
        step_done(t);
    }
    if (last_step + 1 == header.nt && (bits.bit_position() + 7u) / 8u != block_size_bytes) {
        return fail(Status::tile_corrupt_block, TileSection::block, block_index);
    }
    return {};
}

}  // namespace

TileWindow whole_tile_window(const TileHeader& header) {
    TileWindow w;
    w.nx = header.nx;
    w.ny = header.ny;
    w.nt = header.nt;
    return w;
}

TileWindow tile_window_covering(const TileHeader& header, const std::uint8_t* bytes, double x_min_m, double y_min_m,
                                double x_max_m, double y_max_m, double t_min_utc_s, double t_max_utc_s) {
    // Cells within one cell of the box (bilinear stencils reach that far).
    const auto first_cell = [&](double coordinate_m, double origin_m, std::uint32_t count) -> std::uint32_t {
        const double f = std::floor((coordinate_m - origin_m) / header.spacing_m) - 1.0;
        if (!(f > 0.0)) return 0;
        return f >= count - 1.0 ? count - 1u : static_cast<std::uint32_t>(f);
    };
    const auto last_cell = [&](double coordinate_m, double origin_m, std::uint32_t count) -> std::uint32_t {
        const double f = std::ceil((coordinate_m - origin_m) / header.spacing_m) + 1.0;
        if (!(f < count - 1.0)) return count - 1u;
        return f <= 0.0 ? 0u : static_cast<std::uint32_t>(f);
    };
    TileWindow w;
    w.x0 = first_cell(x_min_m, header.origin_x_m, header.nx);
    w.y0 = first_cell(y_min_m, header.origin_y_m, header.ny);
    const std::uint32_t x1 = last_cell(x_max_m, header.origin_x_m, header.nx);
    const std::uint32_t y1 = last_cell(y_max_m, header.origin_y_m, header.ny);
    w.nx = x1 >= w.x0 ? x1 - w.x0 + 1u : 1u;
    w.ny = y1 >= w.y0 ? y1 - w.y0 + 1u : 1u;
    // Steps: the last at or before t_min, through the first at or after t_max.
    const std::uint8_t* axes = bytes + header.axes_offset;
    const auto time_at = [&](std::size_t t) { return static_cast<double>(le::load_i64(axes + 8 * t)); };
    std::size_t t0 = 0;
    while (t0 + 1 < header.nt && time_at(t0 + 1) <= t_min_utc_s) ++t0;
    std::size_t t1 = t0;
    while (t1 + 1 < header.nt && time_at(t1) < t_max_utc_s) ++t1;
    w.t0 = static_cast<std::uint16_t>(t0);
    w.nt = static_cast<std::uint16_t>(t1 - t0 + 1);
    return w;
}

std::size_t tile_scratch_bytes(const TileHeader& header) {
    const std::size_t levels = (header.cell_count() + 7u) & ~std::size_t{7};
    if (header.budgeted()) return levels + budgeted_scratch_bytes(header);
    const std::size_t block = static_cast<std::size_t>(header.block_cells) * header.block_cells;
    return levels + 2u * block * header.nz * 2u * sizeof(std::int16_t) + 16u;
}

TileError decode_tile_block(const TileHeader& header, const std::uint8_t* valid_levels, std::uint32_t block_index,
                            const std::uint8_t* block_bytes, std::size_t block_size_bytes, std::int16_t* samples) {
    SampleLayout layout;
    layout.base = samples;
    layout.row_cells = header.nx;
    layout.level_stride = 2u * header.cell_count();
    layout.time_stride = layout.level_stride * header.nz;
    return decode_block_steps(header, valid_levels, block_index, block_bytes, block_size_bytes, layout, header.nt - 1u,
                              [](std::size_t) {});
}

namespace {

// Checks and decodes the axes, levels (into `file_levels`, the whole grid),
// basis and directory of a parsed file; the window's times go to `times`.
TileError load_sections(const TileHeader& header, const std::uint8_t* bytes, std::size_t size_bytes,
                        const TileWindow& window, std::int64_t* times, float* depths, std::uint8_t* file_levels) {
    TileError error = check_section(header.axes_offset, header.axes_size, header.axes_crc, bytes, size_bytes, TileSection::axes);
    if (!error.ok()) return error;
    const std::uint8_t* axes = bytes + header.axes_offset;
    std::int64_t previous = 0;
    for (std::size_t t = 0; t < header.nt; ++t) {
        const std::int64_t time = le::load_i64(axes + 8 * t);
        if (t > 0 && time <= previous) return fail(Status::tile_inconsistent_sizes, TileSection::axes);
        if (times != nullptr && t >= window.t0 && t < static_cast<std::size_t>(window.t0) + window.nt) times[t - window.t0] = time;
        previous = time;
    }
    for (std::size_t z = 0; z < header.nz; ++z) {
        const float depth_m = le::load_f32(axes + 8 * static_cast<std::size_t>(header.nt) + 4 * z);
        if (!std::isfinite(depth_m) || depth_m < 0.0f || (z > 0 && !(depth_m > le::load_f32(axes + 8 * static_cast<std::size_t>(header.nt) + 4 * (z - 1))))) {
            return fail(Status::tile_inconsistent_sizes, TileSection::axes);
        }
        if (depths != nullptr) depths[z] = depth_m;
    }
    error = check_section(header.levels_offset, header.levels_size, header.levels_crc, bytes, size_bytes, TileSection::levels);
    if (!error.ok()) return error;
    error = decode_levels(bytes + header.levels_offset, header.levels_size, header, file_levels);
    if (!error.ok()) return error;
    if (header.budgeted()) {
        error = check_section(header.basis_offset, header.basis_size, header.basis_crc, bytes, size_bytes, TileSection::basis);
        if (!error.ok()) return error;
    }
    return check_section(header.directory_offset, header.directory_size, header.directory_crc, bytes, size_bytes,
                         TileSection::directory);
}

bool window_inside(const TileHeader& header, const TileWindow& w) {
    return w.nx >= 1 && w.ny >= 1 && w.nt >= 1 && static_cast<std::uint64_t>(w.x0) + w.nx <= header.nx &&
           static_cast<std::uint64_t>(w.y0) + w.ny <= header.ny && static_cast<std::uint32_t>(w.t0) + w.nt <= header.nt;
}

// Decodes a version-1 file's blocks that `window` overlaps into `samples`.
TileError decode_plain_window(const TileHeader& header, const std::uint8_t* bytes, std::size_t size_bytes,
                              const std::uint8_t* file_levels, const TileWindow& w, std::int16_t* samples,
                              std::uint8_t* scratch) {
    const bool whole = w.x0 == 0 && w.y0 == 0 && w.nx == header.nx && w.ny == header.ny && w.t0 == 0 && w.nt == header.nt;
    for (std::uint32_t block = 0; block < header.block_count(); ++block) {
        const BlockCells cells = block_cells_of(header, block);
        if (!block_meets_window(cells, w)) continue;
        const std::uint8_t* chunk = nullptr;
        std::size_t chunk_size = 0;
        TileError error = chunk_bytes(header, bytes, size_bytes, block, chunk, chunk_size);
        if (!error.ok()) return error;
        if (whole) {
            error = decode_tile_block(header, file_levels, block, chunk, chunk_size, samples);
            if (!error.ok()) return error;
            continue;
        }
        // A ring of two steps of this block; the window's steps copied out.
        const SampleLayout ring = block_ring(header, cells, scratch);
        const std::size_t xa = cells.x0 > w.x0 ? cells.x0 : w.x0, xb = cells.x1 < w.x0 + w.nx ? cells.x1 : w.x0 + w.nx;
        const std::size_t ya = cells.y0 > w.y0 ? cells.y0 : w.y0, yb = cells.y1 < w.y0 + w.ny ? cells.y1 : w.y0 + w.ny;
        const auto copy_step = [&](std::size_t t) {
            if (t < w.t0) return;
            for (std::size_t z = 0; z < header.nz; ++z) {
                for (std::size_t y = ya; y < yb; ++y) {
                    for (std::size_t x = xa; x < xb; ++x) {
                        for (std::size_t c = 0; c < 2; ++c) {
                            samples[sample_index(t - w.t0, z, y - w.y0, x - w.x0, c, w.nx, w.ny, header.nz)] = ring.at(t, z, y, x, c);
                        }
                    }
                }
            }
        };
        error = decode_block_steps(header, file_levels, block, chunk, chunk_size, ring,
                                   static_cast<std::size_t>(w.t0) + w.nt - 1u, copy_step);
        if (!error.ok()) return error;
    }
    return {};
}

}  // namespace

TileError load_tile_window(const std::uint8_t* bytes, std::size_t size_bytes, const TileWindow& window,
                           const TileStorage& storage, Tile& tile) {
    TileHeader header;
    TileError error = parse_tile_header(bytes, size_bytes, header);
    if (!error.ok()) return error;
    if (!window_inside(header, window)) return fail(Status::invalid_parameters, TileSection::none);
    const std::size_t cells = window.cell_count();
    const std::size_t samples = cells * header.nz * window.nt * 2u;
    if (storage.time_capacity < window.nt || storage.depth_capacity < header.nz || storage.cell_capacity < cells ||
        storage.sample_capacity < samples || storage.scratch_capacity < tile_scratch_bytes(header) ||
        storage.times_utc_s == nullptr || storage.depths_m == nullptr || storage.valid_levels == nullptr ||
        storage.samples == nullptr || storage.scratch == nullptr) {
        return fail(Status::capacity_too_small, TileSection::none);
    }
    std::uint8_t* file_levels = storage.scratch;
    std::uint8_t* scratch = storage.scratch + ((header.cell_count() + 7u) & ~std::size_t{7});
    const std::size_t rest = storage.scratch_capacity - static_cast<std::size_t>(scratch - storage.scratch);
    error = load_sections(header, bytes, size_bytes, window, storage.times_utc_s, storage.depths_m, file_levels);
    if (!error.ok()) return error;
    for (std::size_t y = 0; y < window.ny; ++y) {
        for (std::size_t x = 0; x < window.nx; ++x) {
            storage.valid_levels[y * window.nx + x] = file_levels[(window.y0 + y) * header.nx + window.x0 + x];
        }
    }
    if (header.budgeted()) {
        // All of the window's times (the whole axis is checked against the knots).
        error = check_basis(header, bytes);
        if (!error.ok()) return error;
        error = decode_budgeted_window(header, bytes, size_bytes, file_levels, storage.times_utc_s, window,
                                       storage.samples, scratch, rest);
    } else {
        error = decode_plain_window(header, bytes, size_bytes, file_levels, window, storage.samples, scratch);
    }
    if (!error.ok()) return error;

    tile.header = header;
    tile.header.nx = window.nx;
    tile.header.ny = window.ny;
    tile.header.nt = window.nt;
    tile.header.origin_x_m = header.origin_x_m + window.x0 * header.spacing_m;
    tile.header.origin_y_m = header.origin_y_m + window.y0 * header.spacing_m;
    tile.header.window_x0 = window.x0;
    tile.header.window_y0 = window.y0;
    tile.header.window_t0 = window.t0;
    tile.header.file_nx = header.nx;
    tile.header.file_ny = header.ny;
    tile.header.file_nt = header.nt;
    tile.header.forecast_end_utc_s = le::load_i64(bytes + header.axes_offset + std::size_t{8} * (header.nt - 1u));
    tile.times_utc_s = storage.times_utc_s;
    tile.depths_m = storage.depths_m;
    tile.valid_levels = storage.valid_levels;
    tile.samples = storage.samples;
    return {};
}

TileError load_tile(const std::uint8_t* bytes, std::size_t size_bytes, const TileStorage& storage, Tile& tile) {
    TileHeader header;
    const TileError error = parse_tile_header(bytes, size_bytes, header);
    if (!error.ok()) return error;
    return load_tile_window(bytes, size_bytes, whole_tile_window(header), storage, tile);
}

TileError verify_tile(const std::uint8_t* bytes, std::size_t size_bytes, const TileStorage& storage) {
    TileHeader header;
    TileError error = parse_tile_header(bytes, size_bytes, header);
    if (!error.ok()) return error;
    if (storage.scratch == nullptr || storage.scratch_capacity < tile_scratch_bytes(header)) {
        return fail(Status::capacity_too_small, TileSection::none);
    }
    std::uint8_t* file_levels = storage.scratch;
    std::uint8_t* scratch = storage.scratch + ((header.cell_count() + 7u) & ~std::size_t{7});
    const std::size_t rest = storage.scratch_capacity - static_cast<std::size_t>(scratch - storage.scratch);
    error = load_sections(header, bytes, size_bytes, whole_tile_window(header), nullptr, nullptr, file_levels);
    if (!error.ok()) return error;
    if (header.budgeted()) {
        error = check_basis(header, bytes);
        if (!error.ok()) return error;
        return verify_budgeted_chunks(header, bytes, size_bytes, file_levels, scratch, rest);
    }
    for (std::uint32_t block = 0; block < header.block_count(); ++block) {
        const std::uint8_t* chunk = nullptr;
        std::size_t chunk_size = 0;
        error = chunk_bytes(header, bytes, size_bytes, block, chunk, chunk_size);
        if (!error.ok()) return error;
        const BlockCells cells = block_cells_of(header, block);
        const SampleLayout ring = block_ring(header, cells, scratch);
        error = decode_block_steps(header, file_levels, block, chunk, chunk_size, ring, header.nt - 1u, [](std::size_t) {});
        if (!error.ok()) return error;
    }
    return {};
}

}  // namespace glidepath::tile
