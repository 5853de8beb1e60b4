#include "ingest/tile_encoder.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "ingest/plane_coder.hpp"

namespace glidepath {

namespace {

using tile::sample_index;

struct BlockBounds {
    std::size_t x0, x1, y0, y1;
};

// Residual codes of one plane in one mode, in raster order of valid cells.
std::vector<std::uint32_t> plane_codes(const TileContent& c, const BlockBounds& b, std::size_t t, std::size_t z,
                                       std::size_t comp, bool temporal, bool planar) {
    const std::size_t nx = c.nx, ny = c.ny, nz = c.nz();
    const auto valid = [&](std::size_t x, std::size_t y) { return c.valid_levels[y * nx + x] > z; };
    const auto field = [&](std::size_t x, std::size_t y) -> std::int32_t {
        const std::int32_t now = c.samples[sample_index(t, z, y, x, comp, nx, ny, nz)];
        return temporal ? now - c.samples[sample_index(t - 1, z, y, x, comp, nx, ny, nz)] : now;
    };
    return plane_residual_codes(PlaneBounds{b.x0, b.x1, b.y0, b.y1}, valid, field, planar);
}

std::vector<std::uint8_t> encode_block(const TileContent& c, const BlockBounds& b) {
    const std::size_t nx = c.nx;
    std::uint8_t deepest_levels = 0;
    for (std::size_t y = b.y0; y < b.y1; ++y) {
        for (std::size_t x = b.x0; x < b.x1; ++x) deepest_levels = std::max(deepest_levels, c.valid_levels[y * nx + x]);
    }
    BitWriter writer;
    for (std::size_t t = 0; t < c.nt(); ++t) {
        for (std::size_t z = 0; z < deepest_levels; ++z) {
            for (std::size_t comp = 0; comp < 2; ++comp) {
                // Try every field/predictor pair and keep the cheapest.
                std::vector<std::uint32_t> codes;
                std::uint32_t k = 0;
                std::uint64_t bits = UINT64_MAX;
                bool temporal = false, planar = false;
                for (int mode = 0; mode < 4; ++mode) {
                    const bool try_temporal = (mode & 1) != 0, try_planar = (mode & 2) != 0;
                    if (try_temporal && t == 0) continue;
                    std::vector<std::uint32_t> candidate = plane_codes(c, b, t, z, comp, try_temporal, try_planar);
                    const auto [candidate_k, candidate_bits] = best_rice(candidate);
                    if (candidate_bits < bits) {
                        bits = candidate_bits;
                        k = candidate_k;
                        temporal = try_temporal;
                        planar = try_planar;
                        codes = std::move(candidate);
                    }
                }
                writer.write_bit(temporal ? 1u : 0u);
                writer.write_bit(planar ? 1u : 0u);
                writer.write_bits(k, tile::kRiceParameterBits);
                for (std::uint32_t code : codes) write_rice(writer, code, k);
            }
        }
    }
    return writer.bytes();
}

void check_content(const TileContent& c) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument("tile content: " + what); };
    if (c.nx == 0 || c.ny == 0 || c.nx > tile::kMaxCellsPerAxis || c.ny > tile::kMaxCellsPerAxis) fail("grid size out of range");
    if (c.nz() == 0 || c.nz() > tile::kMaxDepthLevels) fail("depth level count out of range");
    if (c.nt() == 0 || c.nt() > 65535) fail("time step count out of range");
    if (c.block_cells == 0 || c.block_cells > tile::kMaxBlockCells) fail("block size out of range");
    if (c.valid_levels.size() != static_cast<std::size_t>(c.nx) * c.ny) fail("valid_levels size");
    if (c.samples.size() != static_cast<std::size_t>(c.nx) * c.ny * c.nz() * c.nt() * 2) fail("samples size");
    for (std::uint8_t levels : c.valid_levels) {
        if (levels > c.nz()) fail("valid level count beyond depth levels");
    }
    for (std::size_t t = 1; t < c.nt(); ++t) {
        if (c.times_utc_s[t] <= c.times_utc_s[t - 1]) fail("times not ascending");
    }
    for (std::size_t z = 1; z < c.nz(); ++z) {
        if (!(c.depths_m[z] > c.depths_m[z - 1])) fail("depths not ascending");
    }
    // Every sample at a valid level must be data, and in range.
    for (std::size_t t = 0; t < c.nt(); ++t) {
        for (std::size_t z = 0; z < c.nz(); ++z) {
            for (std::size_t y = 0; y < c.ny; ++y) {
                for (std::size_t x = 0; x < c.nx; ++x) {
                    if (c.valid_levels[y * c.nx + x] <= z) continue;
                    for (std::size_t comp = 0; comp < 2; ++comp) {
                        const std::int16_t s = c.samples[sample_index(t, z, y, x, comp, c.nx, c.ny, c.nz())];
                        if (s == tile::kNoDataSample) fail("no-data sample at a valid level");
                    }
                }
            }
        }
    }
}

std::vector<std::uint8_t> encode_levels_section(const std::vector<std::uint8_t>& levels) {
    std::vector<std::uint8_t> out;
    for (std::size_t start = 0; start < levels.size();) {
        std::size_t end = start;
        while (end < levels.size() && levels[end] == levels[start]) ++end;
        std::size_t run = end - start;
        do {
            const auto low = static_cast<std::uint8_t>(run & 0x7Fu);
            run >>= 7;
            out.push_back(run ? static_cast<std::uint8_t>(low | 0x80u) : low);
        } while (run);
        out.push_back(levels[start]);
        start = end;
    }
    return out;
}

}  // namespace

void write_common_header(std::uint8_t* h, const TileContent& c, std::uint16_t format_version) {
    std::copy(std::begin(tile::kMagic), std::end(tile::kMagic), h + tile::offset::magic);
    le::store_u16(h + tile::offset::format_version, format_version);
    le::store_u16(h + tile::offset::header_size, static_cast<std::uint16_t>(tile::kHeaderSizeBytes));
    le::store_u32(h + tile::offset::nx, c.nx);
    le::store_u32(h + tile::offset::ny, c.ny);
    le::store_u16(h + tile::offset::nz, static_cast<std::uint16_t>(c.nz()));
    le::store_u16(h + tile::offset::nt, static_cast<std::uint16_t>(c.nt()));
    le::store_u16(h + tile::offset::block_cells, c.block_cells);
    le::store_f64(h + tile::offset::origin_x_m, c.origin_x_m);
    le::store_f64(h + tile::offset::origin_y_m, c.origin_y_m);
    le::store_f64(h + tile::offset::spacing_m, c.spacing_m);
    le::store_u32(h + tile::offset::projection_kind, static_cast<std::uint32_t>(tile::ProjectionKind::transverse_mercator));
    le::store_f64(h + tile::offset::projection_lat0_deg, c.projection_lat0_deg);
    le::store_f64(h + tile::offset::projection_lon0_deg, c.projection_lon0_deg);
    le::store_f64(h + tile::offset::ellipsoid_a_m, c.ellipsoid_a_m);
    le::store_f64(h + tile::offset::ellipsoid_inv_f, c.ellipsoid_inv_f);
    le::store_f64(h + tile::offset::projection_k0, c.projection_k0);
    le::store_f64(h + tile::offset::velocity_step_m_s, c.velocity_step_m_s);
    le::store_f64(h + tile::offset::max_quantisation_error_m_s, c.max_quantisation_error_m_s);
    le::store_f64(h + tile::offset::rms_quantisation_error_m_s, c.rms_quantisation_error_m_s);
    le::store_i64(h + tile::offset::created_utc_s, c.created_utc_s);
    const std::size_t label_bytes = std::min(c.source_label.size(), tile::kSourceLabelBytes);
    std::copy(c.source_label.begin(), c.source_label.begin() + static_cast<std::ptrdiff_t>(label_bytes),
              h + tile::offset::source_label);
}

std::vector<std::uint8_t> tile_axes_section(const TileContent& c) {
    std::vector<std::uint8_t> axes(c.nt() * 8 + c.nz() * 4);
    for (std::size_t t = 0; t < c.nt(); ++t) le::store_i64(axes.data() + 8 * t, c.times_utc_s[t]);
    for (std::size_t z = 0; z < c.nz(); ++z) le::store_f32(axes.data() + 8 * c.nt() + 4 * z, c.depths_m[z]);
    return axes;
}

std::vector<std::uint8_t> tile_levels_section(const std::vector<std::uint8_t>& levels) { return encode_levels_section(levels); }

std::vector<std::uint8_t> encode_tile(const TileContent& c) {
    check_content(c);
    const std::uint32_t blocks_x = (c.nx + c.block_cells - 1u) / c.block_cells;
    const std::uint32_t blocks_y = (c.ny + c.block_cells - 1u) / c.block_cells;
    const std::uint32_t block_count = blocks_x * blocks_y;

    const std::vector<std::uint8_t> axes = tile_axes_section(c);

    std::vector<std::vector<std::uint8_t>> blocks;
    for (std::uint32_t by = 0; by < blocks_y; ++by) {
        for (std::uint32_t bx = 0; bx < blocks_x; ++bx) {
            const BlockBounds bounds{bx * std::size_t{c.block_cells}, std::min<std::size_t>(c.nx, (bx + 1u) * std::size_t{c.block_cells}),
                                     by * std::size_t{c.block_cells}, std::min<std::size_t>(c.ny, (by + 1u) * std::size_t{c.block_cells})};
            blocks.push_back(encode_block(c, bounds));
        }
    }

    const std::size_t axes_offset = tile::kHeaderSizeBytes;
    const std::size_t levels_offset = axes_offset + axes.size();
    const std::vector<std::uint8_t> levels = tile_levels_section(c.valid_levels);
    const std::size_t directory_offset = levels_offset + levels.size();
    const std::size_t directory_size = block_count * tile::kDirectoryEntryBytes;
    std::size_t total = directory_offset + directory_size;
    for (const auto& block : blocks) total += block.size();
    if (total > UINT32_MAX) throw std::invalid_argument("tile content: encoded file exceeds 4 GiB");

    std::vector<std::uint8_t> file(total, 0);
    std::uint8_t* h = file.data();
    write_common_header(h, c, tile::kFormatVersion);
    le::store_u32(h + tile::offset::axes_offset, static_cast<std::uint32_t>(axes_offset));
    le::store_u32(h + tile::offset::axes_size, static_cast<std::uint32_t>(axes.size()));
    le::store_u32(h + tile::offset::axes_crc, crc32(axes.data(), axes.size()));
    le::store_u32(h + tile::offset::levels_offset, static_cast<std::uint32_t>(levels_offset));
    le::store_u32(h + tile::offset::levels_size, static_cast<std::uint32_t>(levels.size()));
    le::store_u32(h + tile::offset::levels_crc, crc32(levels.data(), levels.size()));
    le::store_u32(h + tile::offset::directory_offset, static_cast<std::uint32_t>(directory_offset));
    le::store_u32(h + tile::offset::directory_size, static_cast<std::uint32_t>(directory_size));
    le::store_u32(h + tile::offset::file_size, static_cast<std::uint32_t>(total));
    std::copy(axes.begin(), axes.end(), file.begin() + static_cast<std::ptrdiff_t>(axes_offset));
    std::copy(levels.begin(), levels.end(), file.begin() + static_cast<std::ptrdiff_t>(levels_offset));
    std::size_t block_offset = directory_offset + directory_size;
    for (std::uint32_t b = 0; b < block_count; ++b) {
        std::uint8_t* entry = h + directory_offset + b * tile::kDirectoryEntryBytes;
        le::store_u32(entry, static_cast<std::uint32_t>(block_offset));
        le::store_u32(entry + 4, static_cast<std::uint32_t>(blocks[b].size()));
        le::store_u32(entry + 8, crc32(blocks[b].data(), blocks[b].size()));
        std::copy(blocks[b].begin(), blocks[b].end(), file.begin() + static_cast<std::ptrdiff_t>(block_offset));
        block_offset += blocks[b].size();
    }
    le::store_u32(h + tile::offset::directory_crc, crc32(h + directory_offset, directory_size));
    le::store_u32(h + tile::offset::header_crc, crc32(h, tile::kHeaderCrcOffset));
    return file;
}

}  // namespace glidepath
