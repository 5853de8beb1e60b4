// Encodes a full tile's content as a version-2 budgeted tile
// (shared/glidepath/tile_format.hpp): cells averaged over a coarser grid,
// each column on a few depth modes (an SVD of the forecast's own profiles),
// each mode's time series on hat functions at knots fixed in UTC, optionally
// times tidal harmonics, coefficients quantised and predictively coded per
// block and knot.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ingest/tile_content.hpp"

namespace glidepath {

// Angular frequencies of the one semidiurnal and one diurnal term a 3-day
// window can resolve (the Rayleigh criterion: not M2 from S2 or K1 from O1):
// M2's and K1's, with slowly varying amplitude and phase from the knots.
inline constexpr double kSemidiurnalRadPerS = 1.405189e-4;
inline constexpr double kDiurnalRadPerS = 7.292117e-5;

// How a budgeted tile represents the full one.
struct BudgetedRepresentation {
    int spatial_factor = 1;               // full cells per budgeted cell along x and y
    int mode_count = 1;                   // depth modes kept
    std::int64_t knot_spacing_s = 86400;  // knots at UTC multiples of this
    int harmonics = 0;                    // 0; 1: hats times {1, cos, sin} of the semidiurnal; 2: and the diurnal
    double coefficient_step_m_s = 0.01;   // coefficient quantum
    int block_cells = 32;                 // budgeted cells per block edge

    // "4x cells, 2 modes, 24 h knots x tides, 1.2 cm/s": for reports.
    std::string describe() const;
};

// The float coefficients of one representation (everything but the
// quantum), so that the quantum can be searched without refitting.
struct BudgetedFit {
    BudgetedRepresentation representation;
    TileContent coarse;                  // the coarse grid (samples unused), times and depths of the full tile
    std::vector<std::int64_t> knots_utc_s;
    std::vector<double> frequencies_rad_s;
    std::vector<float> modes;            // [z][m]
    std::vector<double> coefficients;    // [cell][knot][term][mode][component], m/s
    std::size_t terms() const { return 1 + 2 * frequencies_rad_s.size(); }
};

// Fits `full` with `representation` (its quantum ignored); throws
// std::invalid_argument when the representation does not fit the content.
// A full tile averaged over s x s groups of cells: the grid (a cell is wet
// only where all its full cells are) and the values [t][z][cell][c], m/s.
struct CoarseGrid {
    int factor = 1;
    TileContent grid;            // samples unused
    std::vector<double> values;
};
CoarseGrid coarsen(const TileContent& full, int factor);

// With `fixed_modes` ([z][m], nz x mode_count), the columns go on those
// depth modes instead of the content's own (an update keeps the basis of
// the tile the glider has).
BudgetedFit fit_budgeted(const TileContent& full, const BudgetedRepresentation& representation,
                         const std::vector<float>* fixed_modes = nullptr);
// The same from the grid already averaged (its factor is the representation's).
BudgetedFit fit_budgeted(const CoarseGrid& coarse, const BudgetedRepresentation& representation,
                         const std::vector<float>* fixed_modes = nullptr);

// The version-2 file of `fit` at `coefficient_step_m_s`, recording the given
// measured errors in the header (0 until measured). Throws
// std::invalid_argument when a coefficient does not fit at that quantum.
// `chunk_shifts` (may be null: all 0) gives each chunk (directory order)
// its step shift: its coefficients in units of the step times 2^shift.
std::vector<std::uint8_t> encode_budgeted(const BudgetedFit& fit, double coefficient_step_m_s, double max_error_m_s = 0.0,
                                          double rms_error_m_s = 0.0, const std::vector<int>* chunk_shifts = nullptr);

// Rewrites the measured errors in a version-2 file's header (and its CRC).
void record_budgeted_errors(std::vector<std::uint8_t>& file, double max_error_m_s, double rms_error_m_s);

}  // namespace glidepath
