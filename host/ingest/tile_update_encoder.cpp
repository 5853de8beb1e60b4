#include "ingest/tile_update_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/input_error.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "glidepath/tile_update_format.hpp"
#include "ingest/budgeted_tile_encoder.hpp"
#include "ingest/tile_file.hpp"
#include "ocean/tile_current_model.hpp"

namespace glidepath {

namespace {

struct Chunk {
    std::uint32_t offset, size;
};

Chunk chunk_at(const std::vector<std::uint8_t>& file, const tile::TileHeader& h, std::size_t index) {
    const std::uint8_t* entry = file.data() + h.directory_offset + tile::kDirectoryEntryBytes * index;
    return Chunk{le::load_u32(entry), le::load_u32(entry + 4)};
}

// The representation the base was made with, and its depth modes.
BudgetedRepresentation representation_of(const LoadedTile& base, std::vector<float>& modes) {
    const tile::TileHeader& h = base.tile.header;
    const std::uint8_t* basis = base.bytes.data() + h.basis_offset;
    BudgetedRepresentation r;
    r.spatial_factor = h.spatial_factor;
    r.mode_count = h.mode_count;
    r.knot_spacing_s = le::load_i64(basis + 8) - le::load_i64(basis);
    r.harmonics = h.frequency_count;
    r.coefficient_step_m_s = h.coefficient_step_m_s;
    r.block_cells = h.block_cells;
    const std::uint8_t* z = basis + 8u * h.knot_count + 8u * h.frequency_count;
    modes.resize(static_cast<std::size_t>(h.nz) * h.mode_count);
    for (std::size_t i = 0; i < modes.size(); ++i) modes[i] = le::load_f32(z + 4 * i);
    return r;
}

std::vector<std::int64_t> knots_of(const LoadedTile& t) {
    const tile::TileHeader& h = t.tile.header;
    std::vector<std::int64_t> knots(h.knot_count);
    for (std::size_t j = 0; j < knots.size(); ++j) knots[j] = le::load_i64(t.bytes.data() + h.basis_offset + 8 * j);
    return knots;
}

// The largest change between the newer tile and the base over one chunk's
// cells and the steps its knot touches (infinite where the base has no data).
double chunk_change_m_s(const tile::Tile& newer, const TileCurrentModel& base, std::size_t block, std::int64_t before_utc_s,
                        std::int64_t after_utc_s) {
    const tile::TileHeader& h = newer.header;
    const std::size_t bx = block % h.blocks_x(), by = block / h.blocks_x();
    const std::size_t x0 = bx * h.block_cells, y0 = by * h.block_cells;
    const std::size_t x1 = std::min<std::size_t>(h.nx, x0 + h.block_cells), y1 = std::min<std::size_t>(h.ny, y0 + h.block_cells);
    double largest = 0.0;
    for (std::size_t t = 0; t < h.nt; ++t) {
        const std::int64_t time = newer.times_utc_s[t];
        if (time <= before_utc_s || time >= after_utc_s) continue;
        if (static_cast<double>(time) < base.first_time_utc_s() || static_cast<double>(time) > base.last_time_utc_s()) {
            return INFINITY;
        }
        for (std::size_t y = y0; y < y1; ++y) {
            for (std::size_t x = x0; x < x1; ++x) {
                const std::size_t levels = newer.valid_levels[y * h.nx + x];
                for (std::size_t z = 0; z < levels; ++z) {
                    const CurrentSample s = base.sample(h.origin_x_m + x * h.spacing_m, h.origin_y_m + y * h.spacing_m, newer.depths_m[z],
                                                        static_cast<double>(time));
                    const double u = newer.samples[tile::sample_index(t, z, y, x, 0, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                    const double v = newer.samples[tile::sample_index(t, z, y, x, 1, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                    largest = std::fmax(largest, std::hypot(u - s.u_m_s, v - s.v_m_s));
                }
            }
        }
    }
    return largest;
}

// The newer tile with the chunks marked `reuse` (their base index) taken
// from the base: directory and CRCs rebuilt.
std::vector<std::uint8_t> assemble(const std::vector<std::uint8_t>& newer, const tile::TileHeader& nh,
                                   const std::vector<std::uint8_t>& base, const tile::TileHeader& bh,
                                   const std::vector<std::uint32_t>& sources) {
    const std::size_t prefix = nh.directory_offset + nh.directory_size;
    std::vector<std::uint8_t> out(newer.begin(), newer.begin() + static_cast<std::ptrdiff_t>(prefix));
    for (std::size_t i = 0; i < sources.size(); ++i) {
        const bool from_base = sources[i] != tile_update::kChunkInUpdate;
        const Chunk c = from_base ? chunk_at(base, bh, sources[i]) : chunk_at(newer, nh, i);
        const std::vector<std::uint8_t>& file = from_base ? base : newer;
        std::uint8_t* entry = out.data() + nh.directory_offset + tile::kDirectoryEntryBytes * i;
        le::store_u32(entry, static_cast<std::uint32_t>(out.size()));
        le::store_u32(entry + 4, c.size);
        le::store_u32(entry + 8, crc32(file.data() + c.offset, c.size));
        out.insert(out.end(), file.begin() + c.offset, file.begin() + c.offset + c.size);
    }
    le::store_u32(out.data() + tile::offset::directory_crc, crc32(out.data() + nh.directory_offset, nh.directory_size));
    le::store_u32(out.data() + tile::offset::file_size, static_cast<std::uint32_t>(out.size()));
    le::store_u32(out.data() + tile::offset::header_crc, crc32(out.data(), tile::kHeaderCrcOffset));
    return out;
}

// The update file: header, the result's prefix, the chunk sources, the
// payload (the chunks sent), CRC; counts the chunks sent.
void write_update_file(TileUpdate& update, const std::vector<std::uint32_t>& sources, const tile::TileHeader& nh,
                       const std::vector<std::uint8_t>& base_bytes) {
    const std::size_t prefix = nh.directory_offset + nh.directory_size;
    std::vector<std::uint8_t> body(update.result.begin(), update.result.begin() + static_cast<std::ptrdiff_t>(prefix));
    std::vector<std::uint8_t> payload;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        std::uint8_t word[4];
        le::store_u32(word, sources[i]);
        body.insert(body.end(), word, word + 4);
        if (sources[i] != tile_update::kChunkInUpdate) continue;
        ++update.chunks_sent;
        const Chunk c = chunk_at(update.result, nh, i);
        payload.insert(payload.end(), update.result.begin() + c.offset, update.result.begin() + c.offset + c.size);
    }
    body.insert(body.end(), payload.begin(), payload.end());
    std::vector<std::uint8_t>& out = update.bytes;
    out.assign(tile_update::kUpdateHeaderBytes, 0);
    std::copy(std::begin(tile_update::kMagic), std::end(tile_update::kMagic), out.begin());
    le::store_u16(out.data() + tile_update::offset::format_version, tile_update::kFormatVersion);
    le::store_u32(out.data() + tile_update::offset::base_size, static_cast<std::uint32_t>(base_bytes.size()));
    le::store_u32(out.data() + tile_update::offset::base_crc, crc32(base_bytes.data(), base_bytes.size()));
    le::store_u32(out.data() + tile_update::offset::result_size, static_cast<std::uint32_t>(update.result.size()));
    le::store_u32(out.data() + tile_update::offset::result_crc, crc32(update.result.data(), update.result.size()));
    le::store_u32(out.data() + tile_update::offset::prefix_size, static_cast<std::uint32_t>(prefix));
    le::store_u32(out.data() + tile_update::offset::chunk_count, static_cast<std::uint32_t>(sources.size()));
    le::store_u32(out.data() + tile_update::offset::payload_size, static_cast<std::uint32_t>(payload.size()));
    le::store_u32(out.data() + tile_update::offset::header_crc, crc32(out.data(), tile_update::kUpdateHeaderCrcOffset));
    out.insert(out.end(), body.begin(), body.end());
    std::uint8_t crc[4];
    le::store_u32(crc, crc32(body.data(), body.size()));
    out.insert(out.end(), crc, crc + 4);
}

// The newer forecast's fit must lie on the base tile's grid, levels and projection.
void check_same_grid(const BudgetedFit& fit, const LoadedTile& base) {
    const tile::TileHeader& bh = base.tile.header;
    if (fit.coarse.nx != bh.nx || fit.coarse.ny != bh.ny || std::fabs(fit.coarse.origin_x_m - bh.origin_x_m) > 1e-3 ||
        std::fabs(fit.coarse.origin_y_m - bh.origin_y_m) > 1e-3 || std::fabs(fit.coarse.spacing_m - bh.spacing_m) > 1e-6 ||
        fit.coarse.nz() != bh.nz || fit.coarse.projection_lat0_deg != bh.projection_lat0_deg ||
        fit.coarse.projection_lon0_deg != bh.projection_lon0_deg ||
        !std::equal(fit.coarse.valid_levels.begin(), fit.coarse.valid_levels.end(), base.tile.valid_levels)) {
        throw InputError("--update-from: the newer forecast's grid, levels or projection differ from the base tile's "
                         "(use the same --region, --depth and --spacing as for the base)");
    }
}

}  // namespace

TileUpdate make_tile_update(const std::vector<std::uint8_t>& base_bytes, const TileContent& newer_full, std::size_t max_bytes) {
    const LoadedTile base = load_tile_bytes(base_bytes, "the base tile");
    const tile::TileHeader& bh = base.tile.header;
    if (!bh.budgeted()) throw InputError("--update-from: the base is not a budgeted (version 2) tile");
    std::vector<float> modes;
    const BudgetedRepresentation r = representation_of(base, modes);
    BudgetedFit fit = fit_budgeted(newer_full, r, &modes);
    check_same_grid(fit, base);
    const std::vector<std::uint8_t> newer = encode_budgeted(fit, r.coefficient_step_m_s);
    const LoadedTile newer_tile = load_tile_bytes(newer, "the newer tile");
    const tile::TileHeader& nh = newer_tile.tile.header;
    const std::vector<std::int64_t> base_knots = knots_of(base), newer_knots = fit.knots_utc_s;
    const TileCurrentModel base_model(base.tile, InterpolationMethods{});

    // Each chunk: mandatory (its knot is new), or its change if reused.
    const std::size_t chunk_total = nh.chunk_count();
    std::vector<std::uint32_t> base_source(chunk_total, tile_update::kChunkInUpdate);
    std::vector<double> change_m_s(chunk_total, INFINITY);
    for (std::size_t block = 0; block < nh.block_count(); ++block) {
        for (std::size_t j = 0; j < newer_knots.size(); ++j) {
            const std::size_t index = tile::chunk_index(block, j, newer_knots.size());
            const auto found = std::find(base_knots.begin(), base_knots.end(), newer_knots[j]);
            if (found == base_knots.end()) continue;
            const std::int64_t before = j > 0 ? newer_knots[j - 1] : newer_knots[j] - r.knot_spacing_s;
            const std::int64_t after = j + 1 < newer_knots.size() ? newer_knots[j + 1] : newer_knots[j] + r.knot_spacing_s;
            change_m_s[index] = chunk_change_m_s(newer_tile.tile, base_model, block, before, after);
            if (std::isfinite(change_m_s[index])) {
                base_source[index] = static_cast<std::uint32_t>(
                    tile::chunk_index(block, static_cast<std::size_t>(found - base_knots.begin()), base_knots.size()));
            }
        }
    }
    std::vector<std::size_t> by_change;  // reusable chunks, the most changed first
    for (std::size_t i = 0; i < chunk_total; ++i) {
        if (base_source[i] != tile_update::kChunkInUpdate) by_change.push_back(i);
    }
    std::sort(by_change.begin(), by_change.end(), [&](std::size_t a, std::size_t b) { return change_m_s[a] > change_m_s[b]; });
    const std::size_t fixed_bytes = tile_update::kUpdateHeaderBytes + nh.directory_offset + nh.directory_size + 4 * chunk_total + 4;

    // The sent chunks at a coarser step (2^shift) when the budget needs it:
    // the shift whose result is nearest the newer forecast.
    TileUpdate update;
    update.chunks_total = chunk_total;
    std::vector<std::uint32_t> sources;
    std::size_t smallest_needed = SIZE_MAX;
    bool found_any = false;
    for (int shift = 0; shift < 10; ++shift) {
        const std::vector<int> shifts(chunk_total, shift);
        const std::vector<std::uint8_t> coarser = shift == 0 ? newer : encode_budgeted(fit, r.coefficient_step_m_s, 0.0, 0.0, &shifts);
        std::vector<std::uint32_t> trial = base_source;
        std::size_t used = fixed_bytes, new_knots = 0;
        for (std::size_t i = 0; i < chunk_total; ++i) {
            if (trial[i] == tile_update::kChunkInUpdate) {
                used += chunk_at(coarser, nh, i).size;
                ++new_knots;
            }
        }
        smallest_needed = std::min(smallest_needed, used);
        if (used > max_bytes) continue;
        double unsent = 0.0;
        for (std::size_t i : by_change) {
            const std::uint32_t size = chunk_at(coarser, nh, i).size;
            if (change_m_s[i] > kUpdateToleranceMS && used + size <= max_bytes) {
                trial[i] = tile_update::kChunkInUpdate;
                used += size;
            } else {
                unsent = std::fmax(unsent, change_m_s[i]);
            }
        }
        std::vector<std::uint8_t> result = assemble(coarser, nh, base.bytes, bh, trial);
        const TileFidelity fidelity = measure_fidelity(newer_full, load_tile_bytes(result, "the updated tile").tile);
        if (!found_any || fidelity.rms_error_m_s < update.result_fidelity.rms_error_m_s) {
            found_any = true;
            update.result = std::move(result);
            update.result_fidelity = fidelity;
            update.step_shift = shift;
            update.chunks_new_knots = new_knots;
            update.largest_unsent_change_m_s = unsent;
            sources = trial;
        }
    }
    if (!found_any) {
        char text[240];
        std::snprintf(text, sizeof text,
                      "--max-bytes %zu: the update needs at least %zu bytes (its header and directory, and the chunks of knots the base "
                      "does not have at the coarsest step tried)",
                      max_bytes, smallest_needed);
        throw InputError(text);
    }
    update.stale_fidelity = measure_fidelity(newer_full, base.tile);
    record_budgeted_errors(update.result, update.result_fidelity.max_error_m_s, update.result_fidelity.rms_error_m_s);

    write_update_file(update, sources, nh, base_bytes);
    return update;
}

}  // namespace glidepath
