#include "tile_reader.hpp"

#include <cmath>

#include "bit_reader.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"

namespace glidepath::tile {

namespace {

TileError fail(Status status, TileSection section, std::uint32_t block_index = 0) {
    TileError error;
    error.status = status;
    error.section = section;
    error.block_index = block_index;
    return error;
}

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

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

}  // namespace

TileError parse_tile_header(const std::uint8_t* bytes, std::size_t size_bytes, TileHeader& header) {
    if (bytes == nullptr || size_bytes < kHeaderSizeBytes) return fail(Status::tile_truncated, TileSection::header);
    for (std::size_t i = 0; i < sizeof kMagic; ++i) {
        if (bytes[offset::magic + i] != kMagic[i]) return fail(Status::tile_bad_magic, TileSection::header);
    }
    header.format_version = le::load_u16(bytes + offset::format_version);
    if (header.format_version != kFormatVersion) return fail(Status::tile_unsupported_version, TileSection::header);
    if (crc32(bytes, kHeaderCrcOffset) != le::load_u32(bytes + offset::header_crc)) {
        return fail(Status::tile_crc_mismatch, TileSection::header);
    }
    if (le::load_u16(bytes + offset::header_size) != kHeaderSizeBytes || le::load_u32(bytes + offset::flags) != 0u) {
        return fail(Status::tile_inconsistent_sizes, TileSection::header);
    }

    header.nx = le::load_u32(bytes + offset::nx);
    header.ny = le::load_u32(bytes + offset::ny);
    header.nz = le::load_u16(bytes + offset::nz);
    header.nt = le::load_u16(bytes + offset::nt);
    header.block_cells = le::load_u16(bytes + offset::block_cells);
    header.origin_x_m = le::load_f64(bytes + offset::origin_x_m);
    header.origin_y_m = le::load_f64(bytes + offset::origin_y_m);
    header.spacing_m = le::load_f64(bytes + offset::spacing_m);
    const std::uint32_t kind = le::load_u32(bytes + offset::projection_kind);
    header.projection_lat0_deg = le::load_f64(bytes + offset::projection_lat0_deg);
    header.projection_lon0_deg = le::load_f64(bytes + offset::projection_lon0_deg);
    header.ellipsoid_a_m = le::load_f64(bytes + offset::ellipsoid_a_m);
    header.ellipsoid_inv_f = le::load_f64(bytes + offset::ellipsoid_inv_f);
    header.projection_k0 = le::load_f64(bytes + offset::projection_k0);
    header.velocity_step_m_s = le::load_f64(bytes + offset::velocity_step_m_s);
    header.max_quantisation_error_m_s = le::load_f64(bytes + offset::max_quantisation_error_m_s);
    header.rms_quantisation_error_m_s = le::load_f64(bytes + offset::rms_quantisation_error_m_s);
    header.created_utc_s = le::load_i64(bytes + offset::created_utc_s);
    header.axes_offset = le::load_u32(bytes + offset::axes_offset);
    header.axes_size = le::load_u32(bytes + offset::axes_size);
    header.axes_crc = le::load_u32(bytes + offset::axes_crc);
    header.levels_offset = le::load_u32(bytes + offset::levels_offset);
    header.levels_size = le::load_u32(bytes + offset::levels_size);
    header.levels_crc = le::load_u32(bytes + offset::levels_crc);
    header.directory_offset = le::load_u32(bytes + offset::directory_offset);
    header.directory_size = le::load_u32(bytes + offset::directory_size);
    header.directory_crc = le::load_u32(bytes + offset::directory_crc);
    header.file_size = le::load_u32(bytes + offset::file_size);
    for (std::size_t i = 0; i < kSourceLabelBytes; ++i) {
        const std::uint8_t c = bytes[offset::source_label + i];
        header.source_label[i] = (c >= 0x20 && c < 0x7F) ? static_cast<char>(c) : '\0';
    }
    header.source_label[kSourceLabelBytes] = '\0';

    const bool grid_ok = header.nx >= 1 && header.nx <= kMaxCellsPerAxis && header.ny >= 1 &&
                         header.ny <= kMaxCellsPerAxis && header.nz >= 1 && header.nz <= kMaxDepthLevels &&
                         header.nt >= 1 && header.block_cells >= 1 && header.block_cells <= kMaxBlockCells;
    const bool geometry_ok = std::isfinite(header.origin_x_m) && std::isfinite(header.origin_y_m) &&
                             finite_positive(header.spacing_m) && kind == static_cast<std::uint32_t>(
                                                                             ProjectionKind::transverse_mercator) &&
                             std::fabs(header.projection_lat0_deg) <= 89.0 &&
                             std::fabs(header.projection_lon0_deg) <= 180.0 && finite_positive(header.ellipsoid_a_m) &&
                             std::isfinite(header.ellipsoid_inv_f) && header.ellipsoid_inv_f > 1.0 &&
                             finite_positive(header.projection_k0) && finite_positive(header.velocity_step_m_s);
    if (!grid_ok || !geometry_ok) return fail(Status::tile_inconsistent_sizes, TileSection::header);
    header.projection_kind = ProjectionKind::transverse_mercator;

    const std::uint64_t cells = header.cell_count();
    if (header.axes_size != header.nt * 8u + header.nz * 4u) return fail(Status::tile_inconsistent_sizes, TileSection::axes);
    // Run-length pairs: at least one, at most one per cell, each 2..6 bytes.
    if (header.levels_size < 2 || header.levels_size > cells * 6u) {
        return fail(Status::tile_inconsistent_sizes, TileSection::levels);
    }
    if (static_cast<std::uint64_t>(header.directory_size) !=
        static_cast<std::uint64_t>(header.block_count()) * kDirectoryEntryBytes) {
        return fail(Status::tile_inconsistent_sizes, TileSection::directory);
    }
    // Sections must lie inside the declared file; the declared file must be
    // what we were given.
    if (!section_fits(header.axes_offset, header.axes_size, header.file_size)) {
        return fail(Status::tile_inconsistent_sizes, TileSection::axes);
    }
    if (!section_fits(header.levels_offset, header.levels_size, header.file_size)) {
        return fail(Status::tile_inconsistent_sizes, TileSection::levels);
    }
    if (!section_fits(header.directory_offset, header.directory_size, header.file_size)) {
        return fail(Status::tile_inconsistent_sizes, TileSection::directory);
    }
    if (size_bytes < header.file_size) {
        // Name the first section the truncation cuts into.
        if (!section_fits(header.axes_offset, header.axes_size, size_bytes)) return fail(Status::tile_truncated, TileSection::axes);
        if (!section_fits(header.levels_offset, header.levels_size, size_bytes)) return fail(Status::tile_truncated, TileSection::levels);
        if (!section_fits(header.directory_offset, header.directory_size, size_bytes)) {
            return fail(Status::tile_truncated, TileSection::directory);
        }
        return fail(Status::tile_truncated, TileSection::block);
    }
    if (size_bytes > header.file_size) return fail(Status::tile_inconsistent_sizes, TileSection::header);
    return {};
}

TileError decode_tile_block(const TileHeader& header, const std::uint8_t* valid_levels, std::uint32_t block_index,
                            const std::uint8_t* block_bytes, std::size_t block_size_bytes, std::int16_t* samples) {
    if (block_index >= header.block_count()) return fail(Status::tile_inconsistent_sizes, TileSection::block, block_index);
    const std::size_t nx = header.nx, ny = header.ny, nz = header.nz;
    const std::size_t x0 = static_cast<std::size_t>(block_index % header.blocks_x()) * header.block_cells;
    const std::size_t y0 = static_cast<std::size_t>(block_index / header.blocks_x()) * header.block_cells;
    const std::size_t x1 = (x0 + header.block_cells < nx) ? x0 + header.block_cells : nx;
    const std::size_t y1 = (y0 + header.block_cells < ny) ? y0 + header.block_cells : ny;

    std::uint8_t deepest_levels = 0;
    for (std::size_t y = y0; y < y1; ++y) {
        for (std::size_t x = x0; x < x1; ++x) {
            const std::uint8_t levels = valid_levels[y * nx + x];
            if (levels > deepest_levels) deepest_levels = levels;
        }
    }

    BitReader bits(block_bytes, block_size_bytes);
    for (std::size_t t = 0; t < header.nt; ++t) {
        for (std::size_t z = 0; z < nz; ++z) {
            for (std::size_t c = 0; c < 2; ++c) {
                const bool plane_present = z < deepest_levels;
                // The field coded for a cell: the sample, or its change since t-1.
                const auto field_at = [&](bool temporal, std::size_t x, std::size_t y) -> std::int32_t {
                    const std::int32_t now = samples[sample_index(t, z, y, x, c, nx, ny, nz)];
                    if (!temporal) return now;
                    return now - samples[sample_index(t - 1, z, y, x, c, nx, ny, nz)];
                };
                if (!plane_present) {
                    for (std::size_t y = y0; y < y1; ++y) {
                        for (std::size_t x = x0; x < x1; ++x) samples[sample_index(t, z, y, x, c, nx, ny, nz)] = kNoDataSample;
                    }
                    continue;
                }
                const bool temporal = bits.read_bit() != 0u;
                const bool planar = bits.read_bit() != 0u;
                const std::uint32_t rice_k = bits.read_bits(kRiceParameterBits);
                if (temporal && t == 0) return fail(Status::tile_corrupt_block, TileSection::block, block_index);
                for (std::size_t y = y0; y < y1; ++y) {
                    for (std::size_t x = x0; x < x1; ++x) {
                        const std::size_t index = sample_index(t, z, y, x, c, nx, ny, nz);
                        if (valid_levels[y * nx + x] <= z) {
                            samples[index] = kNoDataSample;
                            continue;
                        }
                        const bool has_a = x > x0 && valid_levels[y * nx + x - 1] > z;
                        const bool has_b = y > y0 && valid_levels[(y - 1) * nx + x] > z;
                        const bool has_c = has_a && has_b && valid_levels[(y - 1) * nx + x - 1] > z;
                        const std::int32_t prediction = predict_from_neighbours(
                            planar, has_a, has_a ? field_at(temporal, x - 1, y) : 0, has_b, has_b ? field_at(temporal, x, y - 1) : 0,
                            has_c, has_c ? field_at(temporal, x - 1, y - 1) : 0);
                        const std::uint32_t quotient = bits.read_unary(kRiceEscapeQuotient);
                        std::uint32_t code = 0;
                        if (quotient >= kRiceEscapeQuotient) {
                            code = bits.read_bits(kRiceEscapeBits);
                        } else {
                            code = (quotient << rice_k) | bits.read_bits(rice_k);
                        }
                        if (bits.overrun()) return fail(Status::tile_corrupt_block, TileSection::block, block_index);
                        std::int32_t value = prediction + zigzag_decode(code);
                        if (temporal) value += samples[sample_index(t - 1, z, y, x, c, nx, ny, nz)];
                        if (value > kMaxAbsSample || value < -kMaxAbsSample) {
                            return fail(Status::tile_corrupt_block, TileSection::block, block_index);
                        }
                        samples[index] = static_cast<std::int16_t>(value);
                    }
                }
            }
        }
    }
    if ((bits.bit_position() + 7u) / 8u != block_size_bytes) {
        return fail(Status::tile_corrupt_block, TileSection::block, block_index);
    }
    return {};
}

TileError load_tile(const std::uint8_t* bytes, std::size_t size_bytes, const TileStorage& storage, Tile& tile) {
    TileHeader header;
    TileError error = parse_tile_header(bytes, size_bytes, header);
    if (!error.ok()) return error;
    if (storage.time_capacity < header.nt || storage.depth_capacity < header.nz ||
        storage.cell_capacity < header.cell_count() || storage.sample_capacity < header.sample_count() ||
        storage.times_utc_s == nullptr || storage.depths_m == nullptr || storage.valid_levels == nullptr ||
        storage.samples == nullptr) {
        return fail(Status::capacity_too_small, TileSection::none);
    }

    error = check_section(header.axes_offset, header.axes_size, header.axes_crc, bytes, size_bytes, TileSection::axes);
    if (!error.ok()) return error;
    const std::uint8_t* axes = bytes + header.axes_offset;
    for (std::size_t t = 0; t < header.nt; ++t) {
        storage.times_utc_s[t] = le::load_i64(axes + 8 * t);
        if (t > 0 && storage.times_utc_s[t] <= storage.times_utc_s[t - 1]) {
            return fail(Status::tile_inconsistent_sizes, TileSection::axes);
        }
    }
    for (std::size_t z = 0; z < header.nz; ++z) {
        const float depth_m = le::load_f32(axes + 8 * static_cast<std::size_t>(header.nt) + 4 * z);
        if (!std::isfinite(depth_m) || depth_m < 0.0f || (z > 0 && depth_m <= storage.depths_m[z - 1])) {
            return fail(Status::tile_inconsistent_sizes, TileSection::axes);
        }
        storage.depths_m[z] = depth_m;
    }

    error = check_section(header.levels_offset, header.levels_size, header.levels_crc, bytes, size_bytes,
                          TileSection::levels);
    if (!error.ok()) return error;
    error = decode_levels(bytes + header.levels_offset, header.levels_size, header, storage.valid_levels);
    if (!error.ok()) return error;

    error = check_section(header.directory_offset, header.directory_size, header.directory_crc, bytes, size_bytes,
                          TileSection::directory);
    if (!error.ok()) return error;
    for (std::uint32_t block = 0; block < header.block_count(); ++block) {
        const std::uint8_t* entry = bytes + header.directory_offset + kDirectoryEntryBytes * block;
        const std::uint32_t block_offset = le::load_u32(entry);
        const std::uint32_t block_size = le::load_u32(entry + 4);
        const std::uint32_t block_crc = le::load_u32(entry + 8);
        if (!section_fits(block_offset, block_size, size_bytes)) {
            return fail(Status::tile_inconsistent_sizes, TileSection::block, block);
        }
        if (crc32(bytes + block_offset, block_size) != block_crc) {
            return fail(Status::tile_crc_mismatch, TileSection::block, block);
        }
        error = decode_tile_block(header, storage.valid_levels, block, bytes + block_offset, block_size, storage.samples);
        if (!error.ok()) return error;
    }

    tile.header = header;
    tile.times_utc_s = storage.times_utc_s;
    tile.depths_m = storage.depths_m;
    tile.valid_levels = storage.valid_levels;
    tile.samples = storage.samples;
    return {};
}

}  // namespace glidepath::tile
