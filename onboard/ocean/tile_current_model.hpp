// The onboard current model: currents read straight from a decoded tile,
// interpolated as the paper's Fig. 2 describes: in x/y on each depth layer
// (nearest or bilinear), then in depth, then in time (nearest or linear).
//
// Rules at the edges of the data:
// - before the first or after the last time step the current of that step is
//   held, and the status says so;
// - outside the tile, on land, or deeper than a cell's deepest valid level
//   (when the cell has fewer valid levels than the tile) there is no current;
// - shallower than the first level, or deeper than the last level of a cell
//   that is valid at every level, the nearest level is held (the tile was cut
//   there, the seabed is deeper); a one-level tile is uniform in depth;
// - bilinear x/y uses only the neighbours valid at that level, weights
//   renormalised, and needs the nearest cell to be valid.
// No heap; the tile's storage must outlive the model.
#pragma once

#include <cstddef>
#include <limits>
#include <cstdint>

#include "base/current_field.hpp"
#include "tiles/tile_reader.hpp"

namespace glidepath {

enum class HorizontalInterpolation : std::uint8_t { nearest, bilinear };
enum class AxisInterpolation : std::uint8_t { nearest, linear };

struct InterpolationMethods {
    HorizontalInterpolation horizontal = HorizontalInterpolation::bilinear;
    AxisInterpolation depth = AxisInterpolation::linear;
    AxisInterpolation time = AxisInterpolation::linear;
};

// The extremes of e_k . c over the bound's half-directions k (and of |c|^2),
// in quanta, over the samples visited: what the directional bounds are made
// of. (Plain comparisons, not fmax / fmin: the samples are finite, and this
// runs for every block of the planner's bound.)
struct DirectionalExtremes {
    static constexpr int kHalf = kBoundDirections / 2;
    const double* cos_k;
    const double* sin_k;
    double most[kHalf] = {}, least[kHalf] = {};
    double max_squared = 0.0;
    bool water = false;

    DirectionalExtremes(const double* cos_values, const double* sin_values) : cos_k(cos_values), sin_k(sin_values) {
        for (int k = 0; k < kHalf; ++k) {
            most[k] = -std::numeric_limits<double>::infinity();
            least[k] = std::numeric_limits<double>::infinity();
        }
    }
    // One sample (u, v): its speed and its components along each direction.
    void visit(double u, double v) {
        const double squared = u * u + v * v;
        if (squared > max_squared) max_squared = squared;
        visit_along(u, v);
    }
    // The components along each direction only.
    void visit_along(double u, double v) {
        water = true;
        for (int k = 0; k < kHalf; ++k) {
            const double along = u * cos_k[k] + v * sin_k[k];
            if (along > most[k]) most[k] = along;
            if (along < least[k]) least[k] = along;
        }
    }
};

class TileCurrentModel final : public CurrentField {
public:
    // `max_speed_m_s`: the tile's largest current when the caller has it
    // (max_speed_m_s() of the same tile); negative: scanned when first asked.
    TileCurrentModel(const tile::Tile& tile, InterpolationMethods methods, double max_speed_m_s = -1.0);

    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override;
    // The seabed and the sample from one look-up of the point's column.
    WaterSample sample_in_water(double x_m, double y_m, double nominal_depth_m, double altitude_margin_m,
                                double t_utc_s) const override;
    double first_time_utc_s() const override { return static_cast<double>(tile_.times_utc_s[0]); }
    double last_time_utc_s() const override { return static_cast<double>(tile_.times_utc_s[nt_ - 1]); }

    // Nearest, bilinear and linear weights are non-negative and sum to one,
    // so no sample is faster than the tile's largest current.
    double speed_bound_m_s() const override;
    bool varies_with_depth() const override { return nz_ > 1; }
    bool has_seabed_depths() const override { return nz_ > 1; }
    // From the largest e_k . c over the tile for 16 directions e_k (scanned
    // when first asked): e between e_k and e_k+1 is a e_k + b e_k+1 with
    // a, b >= 0, so a M_k + b M_k+1 bounds it; the weights are convex.
    double directional_bound_m_s(double ex, double ey) const override;

    // From the cells whose values a sample inside the box can take (those
    // around it, one cell beyond), at every level and time step: nearest
    // and bilinear samples are convex combinations of them.
    CurrentBounds bounds_within(double x0_m, double y0_m, double x1_m, double y1_m) const override;

    // The largest current speed anywhere in the tile (scans it; for setup).
    double max_speed_m_s() const;
    const tile::Tile& tile() const { return tile_; }
    // True once a sample fell outside a decoded window but inside its file
    // (beyond the window's cells or steps): what the window left out was
    // needed, and a result from it may differ from the whole tile's.
    bool sampled_beyond_window() const { return sampled_beyond_window_; }
    InterpolationMethods methods() const { return methods_; }

private:
    // bounds_within's two interpolations: every sample value the box's
    // nearest cells, or its bilinear corners, can give, into `extremes`
    // (fractional cell coordinates, clamped).
    void visit_nearest_within(double fx0, double fx1, double fy0, double fy1, DirectionalExtremes& extremes) const;
    void visit_bilinear_within(double fx0, double fx1, double fy0, double fy1, DirectionalExtremes& extremes) const;
    // Calls visit(u, v), in quanta, for every valid sample of the tile
    // (every time step, level and wet cell): the scans behind the bounds.
    template <typename Visit>
    void for_each_valid_sample(Visit visit) const {
        for_each_valid_quantum([&](int u, int v) { visit(static_cast<double>(u), static_cast<double>(v)); });
    }
    // Calls visit(u, v), in quanta, for samples enough to give the same
    // extremes of e . c (any e) and of |c| as every valid sample does: for
    // each u the tile holds, its least and greatest v (e . c and |c| are
    // monotone in v at fixed u, in floating point too); every valid sample
    // where the u values span more than kHullColumns.
    static constexpr int kHullColumns = 8192;  // 32 KB of stack
    template <typename Visit>
    void for_each_hull_sample(Visit visit) const {
        int u_least = 32767, u_most = -32768;
        for_each_valid_quantum([&](int u, int) {
            u_least = u < u_least ? u : u_least;
            u_most = u > u_most ? u : u_most;
        });
        if (u_least > u_most) return;  // no water
        if (u_most - u_least >= kHullColumns) {
            for_each_valid_sample(visit);
            return;
        }
        std::int16_t v_least[kHullColumns], v_most[kHullColumns];
        const int columns = u_most - u_least + 1;
        for (int i = 0; i < columns; ++i) {
            v_least[i] = 32767;
            v_most[i] = -32768;
        }
        for_each_valid_quantum([&](int u, int v) {
            const int i = u - u_least;
            v_least[i] = static_cast<std::int16_t>(v < v_least[i] ? v : v_least[i]);
            v_most[i] = static_cast<std::int16_t>(v > v_most[i] ? v : v_most[i]);
        });
        for (int i = 0; i < columns; ++i) {
            if (v_least[i] > v_most[i]) continue;  // no sample with this u
            visit(static_cast<double>(u_least + i), static_cast<double>(v_least[i]));
            if (v_most[i] != v_least[i]) visit(static_cast<double>(u_least + i), static_cast<double>(v_most[i]));
        }
    }
    // The same samples' quanta as integers (for_each_valid_sample converts them).
    template <typename Visit>
    void for_each_valid_quantum(Visit visit) const {
        const std::size_t cells = nx_ * ny_;
        for (std::size_t t = 0; t < nt_; ++t) {
            for (std::size_t z = 0; z < nz_; ++z) {
                const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
                for (std::size_t c = 0; c < cells; ++c) {
                    if (tile_.valid_levels[c] > z) visit(plane[2 * c], plane[2 * c + 1]);
                }
            }
        }
    }
    // Fills directional_max_m_s_ (see directional_bound_m_s).
    void scan_directional_maxima() const;
    // Sets sampled_beyond_window_ when (fx, fy), outside the window, is in its file.
    void note_if_beyond_window(double fx, double fy) const;
    // Nearest cell to fractional position (fx, fy), or false outside.
    bool nearest_cell(double fx, double fy, std::size_t& ix, std::size_t& iy) const;
    // The cells and weights of one x/y interpolation, shared by every level
    // and time step of a sample.
    struct Stencil {
        std::size_t cells[4];
        double weights[4];
        std::uint8_t levels[4];
        std::uint8_t all_wet_levels;  // levels wet at every cell of the stencil
        int count;             // 1 (nearest) or 4 (bilinear)
        std::size_t nearest;   // index into cells of the nearest cell
    };
    Stencil stencil(double fx, double fy, std::size_t ix, std::size_t iy) const;
    // x/y-interpolated (u, v), in quanta, on level z at time step t.
    void horizontal(const Stencil& s, std::size_t t, std::size_t z, double& u, double& v) const;
    // What sample() learns at one point, kept for the next samples there:
    // a leg's profiles sample the same points at other depths (and nearly
    // the same times), and each level's x/y sums serve them all. Per thread
    // (the host flies scenarios side by side through one field); entries
    // are keyed by the model's id and the point's exact coordinates. Static
    // thread-local storage, 176 KB a thread (no heap). A sample does the same
    // arithmetic whether its sums were kept or are made now, so what the
    // cache held before never changes an answer (a bounded leg costing
    // still gives the unbounded one to the bit).
    static constexpr int kColumnLevels = 16;  // levels cached; deeper ones are summed each time
    static constexpr int kColumnSets = 128;    // points remembered per thread: sets of two, by a hash
    static constexpr int kColumnWays = 2;      //   of the point (a refined leg samples a hundred and more)
    struct Column {
        std::uint64_t model_id = 0;            // 0: empty
        double x_m = 0.0, y_m = 0.0;
        bool inside = false;                   // nearest_cell found a cell
        std::size_t ix = 0, iy = 0;
        bool has_stencil = false;
        Stencil st{};
        std::size_t t0 = 0, t1 = 0;            // the steps the level sums below are for
        std::size_t interval = 0;              // lo of the last times[lo] <= t < times[lo + 1] here
        std::uint32_t filled = 0;              // bit z: level z's sums are set for (t0, t1)
        double sums[kColumnLevels][4] = {};    // level z's u, v at t0, then u, v at t1
    };
    struct ColumnCache {
        Column entries[kColumnSets][kColumnWays];
        std::uint8_t replace_next[kColumnSets] = {};  // per set, the way replaced next
        Column* last = nullptr;                // the entry found last (the seabed, then the sample)
    };
    static thread_local ColumnCache column_cache_;
    // The entry for (x_m, y_m), found or filled (its stencil not yet).
    Column& column_at(double x_m, double y_m) const;
    // Level z's x/y-interpolated (u, v), in quanta, at steps t0 and t1 of
    // the column (t1's left as t0's when equal), from the cache where it can.
    // (Returns u, v at t0, then u, v at t1; `scratch` holds them for a level
    // deeper than the cache keeps.)
    const double* level_sums(Column& column, std::size_t z, double* scratch) const {
        if (z < static_cast<std::size_t>(kColumnLevels) && (column.filled >> z & 1u)) return column.sums[z];
        return fill_level_sums(column, z, scratch);
    }
    const double* fill_level_sums(Column& column, std::size_t z, double* scratch) const;
    // sample() at a column inside the tile with `levels` (> 0) valid levels.
    CurrentSample sample_column(Column& column, std::size_t levels, double x_m, double y_m, double depth_m,
                                double t_utc_s) const;
    // The deepest level z < levels with depths[z] <= depth_m, for depths_m[0] < depth_m
    // < depths_m[levels - 1]: from a table of where each of kDepthBins equal bins
    // of the tile's depths starts, then level by level (a few steps at most).
    std::size_t level_above(double depth_m, std::size_t levels) const {
        const double bin = (depth_m - tile_.depths_m[0]) * depth_bins_per_m_;
        std::size_t z = first_level_of_bin_[bin < static_cast<double>(kDepthBins - 1) ? static_cast<std::size_t>(bin) : kDepthBins - 1];
        while (z > 0 && tile_.depths_m[z] > depth_m) --z;
        while (z + 1 < levels && tile_.depths_m[z + 1] <= depth_m) ++z;
        return z;
    }
    static constexpr std::size_t kDepthBins = 64;

    const tile::Tile& tile_;
    InterpolationMethods methods_;
    std::size_t nx_, ny_, nz_, nt_;
    std::size_t level_stride_;  // samples between consecutive levels
    std::size_t time_stride_;   // samples between consecutive time steps
    mutable double max_speed_cache_m_s_;  // negative until scanned
    double bound_cos_[kBoundDirections / 2] = {}, bound_sin_[kBoundDirections / 2] = {};  // bound direction k's, for bounds_within
    mutable double directional_max_m_s_[kBoundDirections] = {};
    mutable bool directional_scanned_ = false;
    mutable bool sampled_beyond_window_ = false;
    double depth_bins_per_m_ = 0.0;                // kDepthBins over depths_m[0] .. depths_m[nz - 1]
    std::uint8_t first_level_of_bin_[kDepthBins] = {};  // the deepest level at or above each bin's start
    std::uint64_t id_;  // distinct for every model made in this process (the column cache's key)
};

}  // namespace glidepath
