// parse_tile_header: a tile's fixed header read and checked against the
// format (tile_format.hpp) and against the bytes given (tile_reader.hpp).
#include <cmath>

#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "tiles/tile_chunks.hpp"
#include "tiles/tile_reader.hpp"

namespace glidepath::tile {

namespace {

TileError fail(Status status, TileSection section) { return tile_failure(status, section, 0); }

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

// True when [offset, offset+size) lies inside [kHeaderSizeBytes, limit).
bool section_fits(std::uint32_t offset, std::uint32_t size, std::uint64_t limit) {
    return offset >= kHeaderSizeBytes && static_cast<std::uint64_t>(offset) + size <= limit;
}

// The header's fields, little-endian at their offsets; returns the projection kind as stored.
std::uint32_t load_header_fields(const std::uint8_t* bytes, TileHeader& header) {
    header.nx = le::load_u32(bytes + offset::nx);
    header.ny = le::load_u32(bytes + offset::ny);
    header.nz = le::load_u16(bytes + offset::nz);
    header.nt = le::load_u16(bytes + offset::nt);
    header.block_cells = le::load_u16(bytes + offset::block_cells);
    header.origin_x_m = le::load_f64(bytes + offset::origin_x_m);
    header.origin_y_m = le::load_f64(bytes + offset::origin_y_m);
    header.spacing_m = le::load_f64(bytes + offset::spacing_m);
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
    return le::load_u32(bytes + offset::projection_kind);
}

// A budgeted (version 2) header's basis fields, or a version 1 header's reserved bytes (zero).
TileError check_basis_fields(const std::uint8_t* bytes, TileHeader& header) {
    if (header.budgeted()) {
        header.basis_offset = le::load_u32(bytes + offset::basis_offset);
        header.basis_size = le::load_u32(bytes + offset::basis_size);
        header.basis_crc = le::load_u32(bytes + offset::basis_crc);
        header.knot_count = le::load_u16(bytes + offset::knot_count);
        header.mode_count = bytes[offset::mode_count];
        header.frequency_count = bytes[offset::frequency_count];
        header.coefficient_step_m_s = le::load_f64(bytes + offset::coefficient_step_m_s);
        header.spatial_factor = bytes[offset::spatial_factor];
        const bool basis_ok = header.knot_count >= 2 && header.knot_count <= kMaxKnots && header.mode_count >= 1 &&
                              header.mode_count <= header.nz && header.frequency_count <= kMaxFrequencies &&
                              finite_positive(header.coefficient_step_m_s) && header.spatial_factor >= 1 &&
                              bytes[offset::reserved_249] == 0 && bytes[offset::reserved_249 + 1] == 0 &&
                              bytes[offset::reserved_249 + 2] == 0;
        if (!basis_ok) return fail(Status::tile_inconsistent_sizes, TileSection::header);
        if (header.basis_size != header.knot_count * 8u + header.frequency_count * 8u + header.nz * header.mode_count * 4u) {
            return fail(Status::tile_inconsistent_sizes, TileSection::basis);
        }
        if (!section_fits(header.basis_offset, header.basis_size, header.file_size)) {
            return fail(Status::tile_inconsistent_sizes, TileSection::basis);
        }
    } else {
        for (std::size_t i = offset::reserved_224; i < offset::header_crc; ++i) {
            if (bytes[i] != 0) return fail(Status::tile_inconsistent_sizes, TileSection::header);
        }
    }
    return {};
}

// The sections' sizes against the grid, and each inside the declared file,
// which must be what was given (a shorter one is named by the first section it cuts).
TileError check_header_sections(std::size_t size_bytes, const TileHeader& header) {
    const std::uint64_t cells = header.cell_count();
    if (header.axes_size != header.nt * 8u + header.nz * 4u) return fail(Status::tile_inconsistent_sizes, TileSection::axes);
    // Run-length pairs: at least one, at most one per cell, each 2..6 bytes.
    if (header.levels_size < 2 || header.levels_size > cells * 6u) {
        return fail(Status::tile_inconsistent_sizes, TileSection::levels);
    }
    if (static_cast<std::uint64_t>(header.directory_size) != static_cast<std::uint64_t>(header.chunk_count()) * kDirectoryEntryBytes) {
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
        if (header.budgeted() && !section_fits(header.basis_offset, header.basis_size, size_bytes)) {
            return fail(Status::tile_truncated, TileSection::basis);
        }
        if (!section_fits(header.directory_offset, header.directory_size, size_bytes)) {
            return fail(Status::tile_truncated, TileSection::directory);
        }
        return fail(Status::tile_truncated, TileSection::block);
    }
    if (size_bytes > header.file_size) return fail(Status::tile_inconsistent_sizes, TileSection::header);
    return {};
}

}  // namespace

TileError parse_tile_header(const std::uint8_t* bytes, std::size_t size_bytes, TileHeader& header) {
    if (bytes == nullptr || size_bytes < kHeaderSizeBytes) return fail(Status::tile_truncated, TileSection::header);
    for (std::size_t i = 0; i < sizeof kMagic; ++i) {
        if (bytes[offset::magic + i] != kMagic[i]) return fail(Status::tile_bad_magic, TileSection::header);
    }
    header.format_version = le::load_u16(bytes + offset::format_version);
    if (header.format_version != kFormatVersion && header.format_version != kBudgetedFormatVersion) {
        return fail(Status::tile_unsupported_version, TileSection::header);
    }
    if (crc32(bytes, kHeaderCrcOffset) != le::load_u32(bytes + offset::header_crc)) {
        return fail(Status::tile_crc_mismatch, TileSection::header);
    }
    if (le::load_u16(bytes + offset::header_size) != kHeaderSizeBytes || le::load_u32(bytes + offset::flags) != 0u) {
        return fail(Status::tile_inconsistent_sizes, TileSection::header);
    }

    const std::uint32_t kind = load_header_fields(bytes, header);
    if (const TileError basis = check_basis_fields(bytes, header); !basis.ok()) return basis;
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

    return check_header_sections(size_bytes, header);
}

}  // namespace glidepath::tile
