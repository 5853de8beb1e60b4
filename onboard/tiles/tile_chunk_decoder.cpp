#include "tiles/tile_chunk_decoder.hpp"

#include <cmath>

#include "tiles/tile_chunks.hpp"

namespace glidepath::tile {

namespace {

// The version-2 scratch: basis arrays and two knots' coefficients of one
// block, [slot][term][mode][component][cell].
struct BudgetedScratch {
    std::int64_t* knots_utc_s = nullptr;
    double* frequencies_rad_s = nullptr;
    float* modes = nullptr;  // [z][m]
    std::int32_t* coefficients = nullptr;
    std::size_t slot_stride = 0;  // int32s per knot slot
};

std::size_t align8(std::size_t bytes) { return (bytes + 7u) & ~std::size_t{7}; }

std::size_t slot_values(const TileHeader& h) {
    return h.terms_per_knot() * h.mode_count * 2u * static_cast<std::size_t>(h.block_cells) * h.block_cells;
}

BudgetedScratch carve_scratch(const TileHeader& h, std::uint8_t* scratch) {
    BudgetedScratch s;
    std::size_t at = 0;
    s.knots_utc_s = reinterpret_cast<std::int64_t*>(scratch + at);  // scratch is 8-byte aligned
    at += align8(h.knot_count * sizeof(std::int64_t));
    s.frequencies_rad_s = reinterpret_cast<double*>(scratch + at);
    at += align8(h.frequency_count * sizeof(double));
    s.modes = reinterpret_cast<float*>(scratch + at);
    at += align8(static_cast<std::size_t>(h.nz) * h.mode_count * sizeof(float));
    s.coefficients = reinterpret_cast<std::int32_t*>(scratch + at);
    s.slot_stride = slot_values(h);
    return s;
}

void load_basis(const TileHeader& h, const std::uint8_t* bytes, const BudgetedScratch& s) {
    const std::uint8_t* basis = bytes + h.basis_offset;
    for (std::size_t j = 0; j < h.knot_count; ++j) s.knots_utc_s[j] = le::load_i64(basis + 8 * j);
    basis += std::size_t{8} * h.knot_count;
    for (std::size_t f = 0; f < h.frequency_count; ++f) s.frequencies_rad_s[f] = le::load_f64(basis + 8 * f);
    basis += std::size_t{8} * h.frequency_count;
    for (std::size_t i = 0; i < static_cast<std::size_t>(h.nz) * h.mode_count; ++i) s.modes[i] = le::load_f32(basis + 4 * i);
}

// Index of a coefficient in one knot slot.
std::size_t coefficient_index(std::size_t term, std::size_t mode, std::size_t component, std::size_t cell,
                              std::size_t modes, std::size_t block_cell_count) {
    return ((term * modes + mode) * 2u + component) * block_cell_count + cell;
}

// Decodes chunk (block, knot) into one knot slot of coefficients and its
// step (coefficient_step_m_s times 2^shift).
TileError decode_chunk(const TileHeader& h, const std::uint8_t* bytes, std::size_t size_bytes, const std::uint8_t* file_levels,
                       std::uint32_t block, std::size_t knot, std::int32_t* slot, double& step_m_s) {
    const std::size_t index = chunk_index(block, knot, h.knot_count);
    const std::uint8_t* chunk = nullptr;
    std::size_t chunk_size = 0;
    TileError error = chunk_bytes(h, bytes, size_bytes, index, chunk, chunk_size);
    if (!error.ok()) return error;
    const auto at = static_cast<std::uint32_t>(index);
    const BlockCells cells = block_cells_of(h, block);
    const std::size_t count = static_cast<std::size_t>(h.block_cells) * h.block_cells;
    const std::uint8_t deepest = deepest_levels_of(h, file_levels, cells);
    BitReader bits(chunk, chunk_size);
    step_m_s = h.coefficient_step_m_s * static_cast<double>(1u << bits.read_bits(kStepShiftBits));
    for (std::size_t k = 0; k < h.terms_per_knot(); ++k) {
        for (std::size_t m = 0; m < h.mode_count; ++m) {
            for (std::size_t c = 0; c < 2; ++c) {
                std::int32_t* plane = slot + coefficient_index(k, m, c, 0, h.mode_count, count);
                for (std::size_t i = 0; i < count; ++i) plane[i] = 0;
                if (m >= deepest) continue;
                if (bits.read_bit() != 0u) continue;  // a plane of zeros
                const bool planar = bits.read_bit() != 0u;
                const std::uint32_t rice_k = bits.read_bits(kRiceParameterBits);
                const auto local = [&](std::size_t x, std::size_t y) { return (y - cells.y0) * cells.width() + (x - cells.x0); };
                const auto valid = [&](std::size_t x, std::size_t y) { return file_levels[y * h.nx + x] > m; };
                const auto field = [&](std::size_t x, std::size_t y) { return plane[local(x, y)]; };
                const auto store = [&](std::size_t x, std::size_t y, std::int32_t value) {
                    if (value > kMaxAbsSample || value < -kMaxAbsSample) return false;
                    plane[local(x, y)] = value;
                    return true;
                };
                if (!decode_plane_residuals(bits, planar, rice_k, cells, valid, field, store)) {
                    return tile_failure(Status::tile_corrupt_block, TileSection::block, at);
                }
            }
        }
    }
    if ((bits.bit_position() + 7u) / 8u != chunk_size) return tile_failure(Status::tile_corrupt_block, TileSection::block, at);
    return {};
}

// The knot interval j (knots[j] <= t <= knots[j+1]) of time t.
std::size_t knot_interval(const BudgetedScratch& s, std::size_t knot_count, double t_utc_s) {
    std::size_t j = 0;
    while (j + 2 < knot_count && static_cast<double>(s.knots_utc_s[j + 1]) <= t_utc_s) ++j;
    return j;
}

// Reconstructs step `t` (window index) of the window cells in `cells` from
// the two knot slots of interval j.
void reconstruct_step(const TileHeader& h, const BudgetedScratch& s, const std::uint8_t* file_levels, const BlockCells& cells,
                      const TileWindow& w, std::size_t t, double time_utc_s, std::size_t j, const double* slot_step_m_s,
                      std::int16_t* samples) {
    constexpr std::size_t kMaxTerms = term_count(kMaxFrequencies);
    const double span_s = static_cast<double>(s.knots_utc_s[j + 1] - s.knots_utc_s[j]);
    const double h0 = (static_cast<double>(s.knots_utc_s[j + 1]) - time_utc_s) / span_s;
    double g[kMaxTerms];
    g[0] = 1.0;
    for (std::size_t f = 0; f < h.frequency_count; ++f) {
        const double phase = s.frequencies_rad_s[f] * time_utc_s;
        g[2 * f + 1] = std::cos(phase);
        g[2 * f + 2] = std::sin(phase);
    }
    double weight[2][kMaxTerms];
    for (std::size_t k = 0; k < h.terms_per_knot(); ++k) {
        weight[0][k] = h0 * g[k] * slot_step_m_s[j % 2];
        weight[1][k] = (1.0 - h0) * g[k] * slot_step_m_s[(j + 1) % 2];
    }
    const std::int32_t* slots[2] = {s.coefficients + (j % 2) * s.slot_stride, s.coefficients + ((j + 1) % 2) * s.slot_stride};
    const std::size_t count = static_cast<std::size_t>(h.block_cells) * h.block_cells;
    const std::size_t xa = cells.x0 > w.x0 ? cells.x0 : w.x0, xb = cells.x1 < w.x0 + w.nx ? cells.x1 : w.x0 + w.nx;
    const std::size_t ya = cells.y0 > w.y0 ? cells.y0 : w.y0, yb = cells.y1 < w.y0 + w.ny ? cells.y1 : w.y0 + w.ny;
    const double to_samples = 1.0 / h.velocity_step_m_s;
    for (std::size_t y = ya; y < yb; ++y) {
        for (std::size_t x = xa; x < xb; ++x) {
            const std::size_t levels = file_levels[y * h.nx + x];
            const std::size_t modes = levels < h.mode_count ? levels : h.mode_count;
            const std::size_t cell = (y - cells.y0) * cells.width() + (x - cells.x0);
            for (std::size_t c = 0; c < 2; ++c) {
                double amplitude[kMaxDepthLevels];
                for (std::size_t m = 0; m < modes; ++m) {
                    double sum = 0.0;
                    for (std::size_t slot = 0; slot < 2; ++slot) {
                        for (std::size_t k = 0; k < h.terms_per_knot(); ++k) {
                            sum += weight[slot][k] * slots[slot][coefficient_index(k, m, c, cell, h.mode_count, count)];
                        }
                    }
                    amplitude[m] = sum;
                }
                for (std::size_t z = 0; z < h.nz; ++z) {
                    std::int16_t sample = kNoDataSample;
                    if (z < levels) {
                        double value = 0.0;
                        for (std::size_t m = 0; m < modes; ++m) value += static_cast<double>(s.modes[z * h.mode_count + m]) * amplitude[m];
                        double quanta = std::nearbyint(value * to_samples);
                        if (!(quanta <= kMaxAbsSample)) quanta = kMaxAbsSample;  // NaN cannot arise: finite inputs
                        if (quanta < -kMaxAbsSample) quanta = -kMaxAbsSample;
                        sample = static_cast<std::int16_t>(quanta);
                    }
                    samples[sample_index(t, z, y - w.y0, x - w.x0, c, w.nx, w.ny, h.nz)] = sample;
                }
            }
        }
    }
}

}  // namespace

std::size_t budgeted_scratch_bytes(const TileHeader& h) {
    return align8(h.knot_count * sizeof(std::int64_t)) + align8(h.frequency_count * sizeof(double)) +
           align8(static_cast<std::size_t>(h.nz) * h.mode_count * sizeof(float)) + 2u * slot_values(h) * sizeof(std::int32_t);
}

TileError check_basis(const TileHeader& h, const std::uint8_t* bytes) {
    const std::uint8_t* basis = bytes + h.basis_offset;
    const std::uint8_t* axes = bytes + h.axes_offset;
    for (std::size_t j = 1; j < h.knot_count; ++j) {
        if (le::load_i64(basis + 8 * j) <= le::load_i64(basis + 8 * (j - 1))) return tile_failure(Status::tile_inconsistent_sizes, TileSection::basis);
    }
    if (le::load_i64(basis) > le::load_i64(axes) ||
        le::load_i64(basis + std::size_t{8} * (h.knot_count - 1u)) < le::load_i64(axes + std::size_t{8} * (h.nt - 1u))) {
        return tile_failure(Status::tile_inconsistent_sizes, TileSection::basis);
    }
    basis += std::size_t{8} * h.knot_count;
    for (std::size_t f = 0; f < h.frequency_count; ++f) {
        const double w = le::load_f64(basis + 8 * f);
        if (!(std::isfinite(w) && w > 0.0 && w < 1.0)) return tile_failure(Status::tile_inconsistent_sizes, TileSection::basis);
    }
    basis += std::size_t{8} * h.frequency_count;
    for (std::size_t i = 0; i < static_cast<std::size_t>(h.nz) * h.mode_count; ++i) {
        const float z = le::load_f32(basis + 4 * i);
        if (!(std::isfinite(z) && std::fabs(z) <= 1e3f)) return tile_failure(Status::tile_inconsistent_sizes, TileSection::basis);
    }
    return {};
}

TileError decode_budgeted_window(const TileHeader& h, const std::uint8_t* bytes, std::size_t size_bytes,
                                 const std::uint8_t* file_levels, const std::int64_t* times_utc_s, const TileWindow& w,
                                 std::int16_t* samples, std::uint8_t* scratch, std::size_t scratch_bytes) {
    if (scratch_bytes < budgeted_scratch_bytes(h)) return tile_failure(Status::capacity_too_small, TileSection::none);
    const BudgetedScratch s = carve_scratch(h, scratch);
    load_basis(h, bytes, s);
    const std::size_t first = knot_interval(s, h.knot_count, static_cast<double>(times_utc_s[0]));
    const std::size_t last = knot_interval(s, h.knot_count, static_cast<double>(times_utc_s[w.nt - 1]));
    for (std::uint32_t block = 0; block < h.block_count(); ++block) {
        const BlockCells cells = block_cells_of(h, block);
        if (!block_meets_window(cells, w)) continue;
        double slot_step_m_s[2] = {0.0, 0.0};  // by slot: knot j's is slot j % 2
        TileError error = decode_chunk(h, bytes, size_bytes, file_levels, block, first, s.coefficients + (first % 2) * s.slot_stride,
                                       slot_step_m_s[first % 2]);
        if (!error.ok()) return error;
        std::size_t t = 0;
        for (std::size_t j = first; j <= last; ++j) {
            error = decode_chunk(h, bytes, size_bytes, file_levels, block, j + 1, s.coefficients + ((j + 1) % 2) * s.slot_stride,
                                 slot_step_m_s[(j + 1) % 2]);
            if (!error.ok()) return error;
            for (; t < w.nt; ++t) {
                const double time = static_cast<double>(times_utc_s[t]);
                if (knot_interval(s, h.knot_count, time) != j) break;
                reconstruct_step(h, s, file_levels, cells, w, t, time, j, slot_step_m_s, samples);
            }
        }
    }
    return {};
}

TileError verify_budgeted_chunks(const TileHeader& h, const std::uint8_t* bytes, std::size_t size_bytes,
                                 const std::uint8_t* file_levels, std::uint8_t* scratch, std::size_t scratch_bytes) {
    if (scratch_bytes < budgeted_scratch_bytes(h)) return tile_failure(Status::capacity_too_small, TileSection::none);
    const BudgetedScratch s = carve_scratch(h, scratch);
    for (std::uint32_t block = 0; block < h.block_count(); ++block) {
        for (std::size_t knot = 0; knot < h.knot_count; ++knot) {
            double step_m_s = 0.0;
            const TileError error = decode_chunk(h, bytes, size_bytes, file_levels, block, knot, s.coefficients, step_m_s);
            if (!error.ok()) return error;
        }
    }
    return {};
}

}  // namespace glidepath::tile
