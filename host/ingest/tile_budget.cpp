#include "ingest/tile_budget.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <stdexcept>

#include "common/input_error.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"

namespace glidepath {

namespace {

struct Candidate {
    BudgetedRepresentation representation;
    std::size_t coefficient_count = 0;
};

std::int64_t median_step_s(const TileContent& full) {
    if (full.nt() < 2) return 3600;
    std::vector<std::int64_t> steps;
    for (std::size_t t = 1; t < full.nt(); ++t) steps.push_back(full.times_utc_s[t] - full.times_utc_s[t - 1]);
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    return std::max<std::int64_t>(60, steps[steps.size() / 2]);
}

std::vector<Candidate> candidates_for(const TileContent& full, std::size_t max_bytes) {
    const std::int64_t step_s = median_step_s(full);
    const double span_s = static_cast<double>(full.times_utc_s.back() - full.times_utc_s.front());
    struct TimeBasis {
        std::int64_t spacing_s;
        int harmonics;
    };
    std::vector<TimeBasis> bases = {{step_s, 0}, {2 * step_s, 0}, {3 * step_s, 0}, {6 * step_s, 0}};
    // Tidal terms need knots at least a few hours apart, and a window that
    // holds a few semidiurnal cycles.
    if (span_s >= 86400.0) {
        for (std::int64_t hours : {6, 12, 24, 48}) {
            if (hours * 3600 < step_s) continue;
            bases.push_back({hours * 3600, 1});
            bases.push_back({hours * 3600, 2});
        }
    }
    std::vector<int> mode_counts;
    for (int m : {1, 2, 3, 4, 6, 8}) {
        if (m <= static_cast<int>(full.nz())) mode_counts.push_back(m);
    }
    std::size_t wet = 0;
    for (std::uint8_t levels : full.valid_levels) wet += levels > 0;
    std::vector<Candidate> out;
    for (int s : {1, 2, 3, 4, 5, 6, 8, 10, 12, 16}) {
        if ((full.nx + s - 1) / s < 2 || (full.ny + s - 1) / s < 2) continue;
        for (int m : mode_counts) {
            for (const TimeBasis& basis : bases) {
                Candidate c;
                c.representation.spatial_factor = s;
                c.representation.mode_count = m;
                c.representation.knot_spacing_s = basis.spacing_s;
                c.representation.harmonics = basis.harmonics;
                const double knots = std::ceil(span_s / static_cast<double>(basis.spacing_s)) + 2.0;
                const double terms = 1.0 + 2.0 * basis.harmonics;
                c.coefficient_count = static_cast<std::size_t>(static_cast<double>(wet) / (s * s) * m * 2.0 * knots * terms);
                // Under half a bit a coefficient the candidate cannot fit.
                const double bits = 8.0 * static_cast<double>(max_bytes) / std::max<double>(1.0, static_cast<double>(c.coefficient_count));
                if (bits < 0.5) continue;
                const int cells_across = static_cast<int>((std::max(full.nx, full.ny) + s - 1) / s);
                c.representation.block_cells = std::min(64, cells_across);
                out.push_back(c);
            }
        }
    }
    return out;
}

// The finest coefficient step whose file fits, by bisection on a log scale;
// empty bytes when even the coarsest does not fit.
std::vector<std::uint8_t> finest_fitting(const BudgetedFit& fit, std::size_t max_bytes, double finest_m_s, double& step_m_s) {
    double fine = finest_m_s, coarse = 0.5;
    const auto encode = [&](double step) -> std::vector<std::uint8_t> {
        try {
            return encode_budgeted(fit, step);
        } catch (const std::invalid_argument&) {  // coefficients beyond the int16 range at this step
            return {};
        }
    };
    std::vector<std::uint8_t> best = encode(coarse);
    if (best.empty() || best.size() > max_bytes) return {};
    step_m_s = coarse;
    std::vector<std::uint8_t> at_fine = encode(fine);
    if (!at_fine.empty() && at_fine.size() <= max_bytes) {
        step_m_s = fine;
        return at_fine;
    }
    // To 2% of the step: finer searching changes the error by less.
    while (coarse > 1.02 * fine) {
        const double middle = std::sqrt(fine * coarse);
        std::vector<std::uint8_t> bytes = encode(middle);
        if (!bytes.empty() && bytes.size() <= max_bytes) {
            coarse = middle;
            best = std::move(bytes);
            step_m_s = middle;
        } else {
            fine = middle;
        }
    }
    return best;
}

struct Measured {
    BudgetedRepresentation representation;
    std::vector<std::uint8_t> bytes;
    TileFidelity fidelity;
};

// Coverage first (a tile that loses water is worse), then rms error, then
// (errors within 0.1 mm/s) the smaller file.
bool better(const Measured& a, const Measured& b) {
    const bool a_covers = a.fidelity.covered_fraction() >= 0.99, b_covers = b.fidelity.covered_fraction() >= 0.99;
    if (a_covers != b_covers) return a_covers;
    if (std::fabs(a.fidelity.rms_error_m_s - b.fidelity.rms_error_m_s) < 1e-4) return a.bytes.size() < b.bytes.size();
    return a.fidelity.rms_error_m_s < b.fidelity.rms_error_m_s;
}

}  // namespace

BudgetedTile make_budgeted_tile(const TileContent& full, std::size_t max_bytes) {
    BudgetedTile result;
    // The full tile itself when it fits: nothing is more faithful.
    std::vector<std::uint8_t> lossless = encode_tile(full);
    if (lossless.size() <= max_bytes) {
        result.bytes = std::move(lossless);
        result.lossless = true;
        result.fidelity = measure_fidelity(full, load_tile_bytes(result.bytes, "the full tile").tile);
        result.notes.emplace_back("the full (lossless, version 1) tile fits the budget: written as it is");
        return result;
    }
    std::vector<Candidate> candidates = candidates_for(full, max_bytes);
    std::vector<Measured> measured;
    std::size_t smallest = SIZE_MAX;
    // Quick comparisons on every other cell and every third step.
    const std::size_t cell_stride = full.nx * full.ny > 8000 ? 3 : full.nx * full.ny > 2000 ? 2 : 1;
    const std::size_t time_stride = full.nt() > 24 ? 3 : 1;
    std::map<int, CoarseGrid> grids;  // each averaging factor's grid, made once
    for (const Candidate& candidate : candidates) {
        const int factor = candidate.representation.spatial_factor;
        if (grids.find(factor) == grids.end()) grids.emplace(factor, coarsen(full, factor));
        // Averaging so coarse that no cell is wholly water (a coast, fjords) keeps nothing.
        const std::vector<std::uint8_t>& coarse_levels = grids.at(factor).grid.valid_levels;
        if (std::none_of(coarse_levels.begin(), coarse_levels.end(), [](std::uint8_t levels) { return levels > 0; })) continue;
        const BudgetedFit fit = fit_budgeted(grids.at(factor), candidate.representation);
        double step_m_s = 0.0;
        // No finer than a quarter of the full tile's own quantum: finer
        // steps spend bytes on the full tile's rounding.
        std::vector<std::uint8_t> bytes = finest_fitting(fit, max_bytes, 0.25 * full.velocity_step_m_s, step_m_s);
        ++result.candidates_tried;
        if (bytes.empty()) {
            try {
                smallest = std::min(smallest, encode_budgeted(fit, 0.5).size());
            } catch (const std::invalid_argument&) {
            }
            continue;
        }
        const LoadedTile decoded = load_tile_bytes(bytes, "budgeted candidate");
        Measured m{fit.representation, std::move(bytes), measure_fidelity(full, decoded.tile, cell_stride, time_stride)};
        m.representation.coefficient_step_m_s = step_m_s;
        measured.push_back(std::move(m));
    }
    if (measured.empty()) {
        char text[200];
        std::snprintf(text, sizeof text, "--max-bytes %zu: no representation fits (the smallest tried is %zu bytes)", max_bytes,
                      smallest == SIZE_MAX ? std::size_t{0} : smallest);
        throw InputError(text);
    }
    std::sort(measured.begin(), measured.end(), better);
    // The leaders measured on every sample; the best of them kept.
    const std::size_t finalists = std::min<std::size_t>(3, measured.size());
    std::size_t best = 0;
    for (std::size_t i = 0; i < finalists; ++i) {
        const LoadedTile decoded = load_tile_bytes(measured[i].bytes, "budgeted candidate");
        measured[i].fidelity = measure_fidelity(full, decoded.tile);
        if (better(measured[i], measured[best])) best = i;
    }
    for (std::size_t i = 0; i < finalists; ++i) {
        char text[300];
        std::snprintf(text, sizeof text, "%s %s: %zu bytes, rms %.4f m/s, max %.4f m/s, covers %.1f%%", i == best ? "chosen" : "runner-up",
                      measured[i].representation.describe().c_str(), measured[i].bytes.size(), measured[i].fidelity.rms_error_m_s,
                      measured[i].fidelity.max_error_m_s, 100.0 * measured[i].fidelity.covered_fraction());
        result.notes.emplace_back(text);
    }
    result.representation = measured[best].representation;
    result.fidelity = measured[best].fidelity;
    result.bytes = std::move(measured[best].bytes);
    record_budgeted_errors(result.bytes, result.fidelity.max_error_m_s, result.fidelity.rms_error_m_s);
    return result;
}

}  // namespace glidepath
