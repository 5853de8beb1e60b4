// Fuzz target: the onboard tile reader, versions 1 and 2 (parse_tile_header,
// load_tile, load_tile_window, verify_tile) and sampling of whatever it
// accepts. Each input is tried twice: as given (the
// CRCs turn most mutations away at the door) and re-sealed, every section's
// CRC recomputed, so that mutations reach the level and block decoders.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "ocean/tile_current_model.hpp"
#include "tiles/tile_reader.hpp"
#include "tile_test_support.hpp"

namespace {

using namespace glidepath;
namespace le = glidepath::le;

// Decoded samples the harness is willing to hold (larger tiles are skipped
// after their header; the onboard binary bounds them by its memory instead).
constexpr std::size_t kMaxFuzzSamples = std::size_t{1} << 22;

bool section_in_file(std::uint32_t offset, std::uint32_t size, std::size_t file_size) {
    return offset <= file_size && size <= file_size - offset;
}

// Recomputes the CRC of every section the header and directory point at.
void reseal(std::vector<std::uint8_t>& file) {
    std::uint8_t* h = file.data();
    const auto seal = [&](std::size_t offset_field, std::size_t size_field, std::size_t crc_field) {
        const std::uint32_t offset = le::load_u32(h + offset_field), size = le::load_u32(h + size_field);
        if (section_in_file(offset, size, file.size())) le::store_u32(h + crc_field, crc32(h + offset, size));
    };
    seal(tile::offset::axes_offset, tile::offset::axes_size, tile::offset::axes_crc);
    seal(tile::offset::levels_offset, tile::offset::levels_size, tile::offset::levels_crc);
    if (le::load_u16(h + tile::offset::format_version) == tile::kBudgetedFormatVersion) {
        seal(tile::offset::basis_offset, tile::offset::basis_size, tile::offset::basis_crc);
    }
    const std::uint32_t dir_offset = le::load_u32(h + tile::offset::directory_offset);
    const std::uint32_t dir_size = le::load_u32(h + tile::offset::directory_size);
    if (section_in_file(dir_offset, dir_size, file.size())) {
        for (std::size_t e = dir_offset; e + tile::kDirectoryEntryBytes <= dir_offset + std::size_t{dir_size};
             e += tile::kDirectoryEntryBytes) {
            const std::uint32_t offset = le::load_u32(h + e), size = le::load_u32(h + e + 4);
            if (section_in_file(offset, size, file.size())) le::store_u32(h + e + 8, crc32(h + offset, size));
        }
    }
    seal(tile::offset::directory_offset, tile::offset::directory_size, tile::offset::directory_crc);
    le::store_u32(h + tile::kHeaderCrcOffset, crc32(h, tile::kHeaderCrcOffset));
}

void load_and_sample(const std::uint8_t* bytes, std::size_t size) {
    tile::TileHeader header;
    if (!tile::parse_tile_header(bytes, size, header).ok()) return;
    FUZZ_CHECK(header.nx > 0 && header.ny > 0 && header.nz > 0 && header.nt > 0);
    if (header.sample_count() > kMaxFuzzSamples) return;
    // A window (a corner of the grid, the later steps) and verification
    // must agree with the whole decode on acceptance.
    {
        tile::TileWindow window;
        window.x0 = header.nx / 3;
        window.y0 = header.ny / 2;
        window.nx = header.nx - window.x0;
        window.ny = header.ny - window.y0;
        window.t0 = static_cast<std::uint16_t>(header.nt / 2);
        window.nt = static_cast<std::uint16_t>(header.nt - window.t0);
        std::vector<std::uint8_t> memory(window_storage_bytes(header, window));
        std::uint8_t* cursor = memory.data();
        tile::TileStorage storage;
        FUZZ_CHECK(carve_window_storage(header, window, cursor, memory.data() + memory.size(), storage));
        tile::Tile part;
        const tile::TileError window_error = tile::load_tile_window(bytes, size, window, storage, part);
        if (window_error.ok()) {
            FUZZ_CHECK(part.header.nx == window.nx && part.header.nt == window.nt);
            for (std::size_t c = 0; c < window.cell_count(); ++c) FUZZ_CHECK(part.valid_levels[c] <= header.nz);
        }
        (void)tile::verify_tile(bytes, size, storage);
    }
    const test::OwnedTile owned = test::load_owned(std::vector<std::uint8_t>(bytes, bytes + size));
    if (!owned.error.ok()) return;
    const tile::Tile& tile = owned.tile;
    // Accepted: the axes are sane and every sample is a value or no-data.
    for (std::size_t t = 1; t < header.nt; ++t) FUZZ_CHECK(tile.times_utc_s[t] > tile.times_utc_s[t - 1]);
    for (std::size_t z = 0; z < header.nz; ++z) FUZZ_CHECK(std::isfinite(tile.depths_m[z]) && tile.depths_m[z] >= 0.0f);
    for (std::size_t c = 0; c < header.cell_count(); ++c) FUZZ_CHECK(tile.valid_levels[c] <= header.nz);
    // Sample across and beyond the grid, at and between times and levels.
    for (const HorizontalInterpolation horizontal : {HorizontalInterpolation::nearest, HorizontalInterpolation::bilinear}) {
        const TileCurrentModel model(tile, InterpolationMethods{horizontal, AxisInterpolation::linear, AxisInterpolation::linear});
        const double x0 = header.origin_x_m, y0 = header.origin_y_m, d = header.spacing_m;
        const double span_x = d * header.nx, span_y = d * header.ny;
        const double t0 = static_cast<double>(tile.times_utc_s[0]);
        const double t1 = static_cast<double>(tile.times_utc_s[header.nt - 1]);
        for (int k = 0; k < 25; ++k) {
            const double fx = (k % 5 - 0.6) / 3.5, fy = (k / 5 - 0.6) / 3.5;  // -0.17 .. 1.03 of the span
            const CurrentSample c =
                model.sample(x0 + fx * span_x, y0 + fy * span_y, 0.37 * k * tile.depths_m[header.nz - 1] / 8.0,
                             t0 + (t1 - t0) * (k % 7 - 1) / 5.0);
            if (has_current(c.status)) {
                FUZZ_CHECK(std::isfinite(c.u_m_s) && std::isfinite(c.v_m_s));
                FUZZ_CHECK(std::fabs(c.u_m_s) <= 32768.0 * header.velocity_step_m_s);
            }
            (void)model.seabed_depth_m(x0 + fx * span_x, y0 + fy * span_y);
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    load_and_sample(data, size);
    if (size >= tile::kHeaderSizeBytes) {
        std::vector<std::uint8_t> sealed(data, data + size);
        reseal(sealed);
        load_and_sample(sealed.data(), sealed.size());
    }
    return 0;
}
