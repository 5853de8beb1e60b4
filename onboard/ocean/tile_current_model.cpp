#include "ocean/tile_current_model.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "glidepath/units.hpp"
#include "ocean/grid_index.hpp"

namespace glidepath {

namespace {

std::atomic<std::uint64_t> next_model_id{1};

}  // namespace

thread_local TileCurrentModel::ColumnCache TileCurrentModel::column_cache_;

TileCurrentModel::TileCurrentModel(const tile::Tile& tile, InterpolationMethods methods, double max_speed_m_s)
    : tile_(tile),
      methods_(methods),
      nx_(tile.header.nx),
      ny_(tile.header.ny),
      nz_(tile.header.nz),
      nt_(tile.header.nt),
      level_stride_(2 * nx_ * ny_),
      time_stride_(2 * nx_ * ny_ * nz_),
      max_speed_cache_m_s_(max_speed_m_s),
      id_(next_model_id.fetch_add(1, std::memory_order_relaxed)) {
    for (int k = 0; k < kBoundDirections / 2; ++k) {
        bound_cos_[k] = std::cos(2.0 * kPi * k / kBoundDirections);
        bound_sin_[k] = std::sin(2.0 * kPi * k / kBoundDirections);
    }
    const double span_m = nz_ > 1 ? static_cast<double>(tile_.depths_m[nz_ - 1] - tile_.depths_m[0]) : 0.0;
    depth_bins_per_m_ = span_m > 0.0 ? static_cast<double>(kDepthBins) / span_m : 0.0;
    for (std::size_t b = 0; b < kDepthBins; ++b) {
        const double start_m = static_cast<double>(tile_.depths_m[0]) + (span_m > 0.0 ? static_cast<double>(b) / depth_bins_per_m_ : 0.0);
        std::size_t z = 0;
        while (z + 1 < nz_ && tile_.depths_m[z + 1] <= start_m) ++z;
        first_level_of_bin_[b] = static_cast<std::uint8_t>(z);
    }
}

void TileCurrentModel::note_if_beyond_window(double fx, double fy) const {
    const tile::TileHeader& h = tile_.header;
    if (!h.cut_in_x() && !h.cut_in_y()) return;
    const bool in_file_x = fx >= -0.5 - h.window_x0 && fx <= static_cast<double>(h.file_nx - h.window_x0) - 0.5;
    const bool in_file_y = fy >= -0.5 - h.window_y0 && fy <= static_cast<double>(h.file_ny - h.window_y0) - 0.5;
    if (in_file_x && in_file_y) sampled_beyond_window_ = true;
}

bool TileCurrentModel::nearest_cell(double fx, double fy, std::size_t& ix, std::size_t& iy) const {
    if (!(fx >= -0.5 && fx <= static_cast<double>(nx_) - 0.5 && fy >= -0.5 && fy <= static_cast<double>(ny_) - 0.5)) {
        return false;
    }
    // fx, fy >= -0.5 here, so truncation of fx + 0.5 rounds to nearest
    // (and costs less than std::lround on this hot path).
    ix = clamp_index(static_cast<long>(fx + 0.5), nx_);  // NOLINT(bugprone-incorrect-roundings)
    iy = clamp_index(static_cast<long>(fy + 0.5), ny_);  // NOLINT(bugprone-incorrect-roundings)
    return true;
}

TileCurrentModel::Stencil TileCurrentModel::stencil(double fx, double fy, std::size_t ix, std::size_t iy) const {
    Stencil s{};
    if (methods_.horizontal == HorizontalInterpolation::nearest) {
        s.cells[0] = iy * nx_ + ix;
        s.weights[0] = 1.0;
        s.levels[0] = tile_.valid_levels[s.cells[0]];
        s.all_wet_levels = s.levels[0];
        s.count = 1;
        s.nearest = 0;
        return s;
    }
    // Bilinear over the four cells around (fx, fy), constant beyond the edge.
    // fx, fy >= -0.5, so truncating fx + 1 and subtracting 1 is the floor.
    const long x0 = static_cast<long>(fx + 1.0) - 1, y0 = static_cast<long>(fy + 1.0) - 1;
    const double tx = fx - static_cast<double>(x0), ty = fy - static_cast<double>(y0);
    const std::size_t xa = clamp_index(x0, nx_), xb = clamp_index(x0 + 1, nx_);
    const std::size_t ya = clamp_index(y0, ny_), yb = clamp_index(y0 + 1, ny_);
    s.cells[0] = ya * nx_ + xa;
    s.cells[1] = ya * nx_ + xb;
    s.cells[2] = yb * nx_ + xa;
    s.cells[3] = yb * nx_ + xb;
    s.weights[0] = (1.0 - tx) * (1.0 - ty);
    s.weights[1] = tx * (1.0 - ty);
    s.weights[2] = (1.0 - tx) * ty;
    s.weights[3] = tx * ty;
    s.all_wet_levels = 255;
    for (int k = 0; k < 4; ++k) {
        s.levels[k] = tile_.valid_levels[s.cells[k]];
        if (s.levels[k] < s.all_wet_levels) s.all_wet_levels = s.levels[k];
    }
    s.count = 4;
    // The nearest cell is the stencil corner on fx's and fy's rounded side.
    s.nearest = (ix != xa ? std::size_t{1} : std::size_t{0}) + (iy != ya ? std::size_t{2} : std::size_t{0});
    return s;
}

void TileCurrentModel::horizontal(const Stencil& s, std::size_t t, std::size_t z, double& u, double& v) const {
    const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
    if (z < s.all_wet_levels && s.count == 4) {  // the common case: bilinear, every cell wet, weights sum to 1
        // (Unrolled, the same sums in the same order as the loop below.)
        const std::int16_t* a = plane + 2 * s.cells[0];
        const std::int16_t* b = plane + 2 * s.cells[1];
        const std::int16_t* c = plane + 2 * s.cells[2];
        const std::int16_t* d = plane + 2 * s.cells[3];
        u = 0.0 + s.weights[0] * a[0] + s.weights[1] * b[0] + s.weights[2] * c[0] + s.weights[3] * d[0];
        v = 0.0 + s.weights[0] * a[1] + s.weights[1] * b[1] + s.weights[2] * c[1] + s.weights[3] * d[1];
        return;
    }
    if (z < s.all_wet_levels) {  // every cell wet: weights sum to 1
        double sum_u = 0.0, sum_v = 0.0;
        for (int k = 0; k < s.count; ++k) {
            const std::int16_t* cell = plane + 2 * s.cells[k];
            sum_u += s.weights[k] * cell[0];
            sum_v += s.weights[k] * cell[1];
        }
        u = sum_u;
        v = sum_v;
        return;
    }
    double sum_u = 0.0, sum_v = 0.0, weight_sum = 0.0;
    for (int k = 0; k < s.count; ++k) {
        if (s.levels[k] <= z) continue;  // dry at this level: renormalise over the wet ones
        const std::int16_t* cell = plane + 2 * s.cells[k];
        sum_u += s.weights[k] * cell[0];
        sum_v += s.weights[k] * cell[1];
        weight_sum += s.weights[k];
    }
    if (weight_sum > 0.0) {
        const double inverse = 1.0 / weight_sum;
        u = sum_u * inverse;
        v = sum_v * inverse;
    } else {  // the nearest cell is wet but carries zero weight: on its edge line
        const std::int16_t* cell = plane + 2 * s.cells[s.nearest];
        u = cell[0];
        v = cell[1];
    }
}

TileCurrentModel::Column& TileCurrentModel::column_at(double x_m, double y_m) const {
    ColumnCache& cache = column_cache_;
    if (cache.last != nullptr && cache.last->model_id == id_ && cache.last->x_m == x_m && cache.last->y_m == y_m) {
        return *cache.last;
    }
    std::uint64_t x_bits = 0, y_bits = 0;
    std::memcpy(&x_bits, &x_m, sizeof x_bits);
    std::memcpy(&y_bits, &y_m, sizeof y_bits);
    const std::size_t set = static_cast<std::size_t>(((x_bits * 0x9E3779B97F4A7C15ULL) ^ (y_bits * 0xC2B2AE3D27D4EB4FULL)) >> 57);
    static_assert(kColumnSets == 128, "the hash keeps 7 bits");
    Column* ways = cache.entries[set];
    for (int w = 0; w < kColumnWays; ++w) {
        Column& c = ways[w];
        if (c.model_id == id_ && c.x_m == x_m && c.y_m == y_m) {
            cache.replace_next[set] = static_cast<std::uint8_t>((w + 1) % kColumnWays);  // keep the one just used
            cache.last = &c;
            return c;
        }
    }
    Column& c = ways[cache.replace_next[set]];
    cache.last = &c;
    cache.replace_next[set] = static_cast<std::uint8_t>((cache.replace_next[set] + 1) % kColumnWays);
    const tile::TileHeader& h = tile_.header;
    c.model_id = id_;
    c.x_m = x_m;
    c.y_m = y_m;
    c.inside = nearest_cell((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m, c.ix, c.iy);
    c.has_stencil = false;
    c.filled = 0;
    return c;
}

const double* TileCurrentModel::fill_level_sums(Column& column, std::size_t z, double* scratch) const {
    double* sums = z < static_cast<std::size_t>(kColumnLevels) ? column.sums[z] : scratch;
    horizontal(column.st, column.t0, z, sums[0], sums[1]);
    if (column.t1 != column.t0) {
        horizontal(column.st, column.t1, z, sums[2], sums[3]);
    } else {
        sums[2] = sums[0];
        sums[3] = sums[1];
    }
    if (z < static_cast<std::size_t>(kColumnLevels)) column.filled |= std::uint32_t{1} << z;
    return sums;
}

CurrentSample TileCurrentModel::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    const tile::TileHeader& h = tile_.header;
    CurrentSample result;
    Column& column = column_at(x_m, y_m);
    if (!column.inside) {
        note_if_beyond_window((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m);
        result.status = SampleStatus::outside_region;
        return result;
    }
    const std::size_t levels = tile_.valid_levels[column.iy * nx_ + column.ix];
    if (levels == 0) {
        result.status = SampleStatus::land;
        return result;
    }
    return sample_column(column, levels, x_m, y_m, depth_m, t_utc_s);
}

WaterSample TileCurrentModel::sample_in_water(double x_m, double y_m, double nominal_depth_m, double altitude_margin_m,
                                              double t_utc_s) const {
    WaterSample result;
    Column& column = column_at(x_m, y_m);
    if (!column.inside) {
        const tile::TileHeader& h = tile_.header;
        note_if_beyond_window((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m);
        result.water = false;
        result.current.status = SampleStatus::outside_region;
        return result;
    }
    const std::size_t levels = tile_.valid_levels[column.iy * nx_ + column.ix];
    if (levels == 0) {
        result.water = false;
        result.current.status = SampleStatus::land;
        return result;
    }
    // As seabed_depth_m, then the sample (CurrentField::sample_in_water).
    const double seabed_m = levels == nz_ ? std::numeric_limits<double>::infinity() : static_cast<double>(tile_.depths_m[levels - 1]);
    const double allowed_m = seabed_m - altitude_margin_m;
    if (allowed_m < 0.0) {
        result.water = false;
        result.current.status = SampleStatus::below_seabed;
        return result;
    }
    result.current = sample_column(column, levels, x_m, y_m, nominal_depth_m < allowed_m ? nominal_depth_m : allowed_m, t_utc_s);
    return result;
}

CurrentSample TileCurrentModel::sample_column(Column& column, std::size_t levels, double x_m, double y_m, double depth_m,
                                              double t_utc_s) const {
    const tile::TileHeader& h = tile_.header;
    CurrentSample result;
    // Depth: bracketing levels within the cell's valid ones.
    std::size_t z0 = 0, z1 = 0;
    double wz = 0.0;
    if (nz_ > 1) {
        const double deepest_m = tile_.depths_m[levels - 1];
        if (depth_m > deepest_m && levels < nz_) {
            result.status = SampleStatus::below_seabed;
            return result;
        }
        if (depth_m <= tile_.depths_m[0]) {
            z0 = z1 = 0;
        } else if (depth_m >= deepest_m) {
            z0 = z1 = levels - 1;
        } else {
            z0 = level_above(depth_m, levels);
            z1 = z0 + 1;
            wz = (depth_m - tile_.depths_m[z0]) / (tile_.depths_m[z1] - tile_.depths_m[z0]);
            if (methods_.depth == AxisInterpolation::nearest) {
                z0 = wz < 0.5 ? z0 : z1;
                z1 = z0;
                wz = 0.0;
            }
        }
    }

    // Time: bracketing steps, held outside the forecast.
    std::size_t t0 = 0, t1 = 0;
    double wt = 0.0;
    const double first_s = static_cast<double>(tile_.times_utc_s[0]);
    const double last_s = static_cast<double>(tile_.times_utc_s[nt_ - 1]);
    if (t_utc_s <= first_s) {
        if (t_utc_s < first_s) {
            result.status = SampleStatus::held_first_step;
            if (h.cut_before()) sampled_beyond_window_ = true;
        }
    } else if (t_utc_s >= last_s) {
        t0 = t1 = nt_ - 1;
        if (t_utc_s > last_s) {
            result.status = SampleStatus::held_last_step;
            if (h.cut_after()) sampled_beyond_window_ = true;
        }
    } else {
        // times[lo] <= t < times[lo + 1]: the column's bracket when it holds
        // (the profiles of a leg sample a point at nearly the same time).
        std::size_t lo = column.interval;
        if (!(lo + 1 < nt_ && static_cast<double>(tile_.times_utc_s[lo]) <= t_utc_s &&
              t_utc_s < static_cast<double>(tile_.times_utc_s[lo + 1]))) {
            lo = 0;
            std::size_t hi = nt_ - 1;  // times[lo] < t < times[hi]
            while (hi - lo > 1) {
                const std::size_t mid = (lo + hi) / 2;
                (static_cast<double>(tile_.times_utc_s[mid]) <= t_utc_s ? lo : hi) = mid;
            }
        }
        column.interval = lo;
        t0 = lo;
        t1 = lo + 1;
        wt = (t_utc_s - static_cast<double>(tile_.times_utc_s[t0])) /
             static_cast<double>(tile_.times_utc_s[t1] - tile_.times_utc_s[t0]);
        if (methods_.time == AxisInterpolation::nearest) {
            t0 = wt < 0.5 ? t0 : t1;
            t1 = t0;
            wt = 0.0;
        }
    }

    // x/y on each of the two levels at each of the two steps (sums the
    // column keeps), then depth, then time.
    if (!column.has_stencil) {
        column.st = stencil((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m, column.ix, column.iy);
        column.has_stencil = true;
    }
    if (column.t0 != t0 || column.t1 != t1) {
        column.t0 = t0;
        column.t1 = t1;
        column.filled = 0;
    }
    double scratch0[4], scratch1[4];
    const double* a = level_sums(column, z0, scratch0);
    double ut0 = a[0], vt0 = a[1], ut1 = a[2], vt1 = a[3];
    if (z1 != z0) {
        const double* b = level_sums(column, z1, scratch1);
        ut0 = a[0] + wz * (b[0] - a[0]);
        vt0 = a[1] + wz * (b[1] - a[1]);
        ut1 = a[2] + wz * (b[2] - a[2]);
        vt1 = a[3] + wz * (b[3] - a[3]);
    }
    const double u = t1 != t0 ? ut0 + wt * (ut1 - ut0) : ut0;
    const double v = t1 != t0 ? vt0 + wt * (vt1 - vt0) : vt0;
    result.u_m_s = u * h.velocity_step_m_s;
    result.v_m_s = v * h.velocity_step_m_s;
    return result;
}

double TileCurrentModel::seabed_depth_m(double x_m, double y_m) const {
    const Column& column = column_at(x_m, y_m);
    if (!column.inside) {
        const tile::TileHeader& h = tile_.header;
        note_if_beyond_window((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m);
        return -1.0;
    }
    const std::size_t levels = tile_.valid_levels[column.iy * nx_ + column.ix];
    if (levels == 0) return -1.0;
    if (levels == nz_) return std::numeric_limits<double>::infinity();
    return tile_.depths_m[levels - 1];
}

double TileCurrentModel::speed_bound_m_s() const {
    if (max_speed_cache_m_s_ < 0.0) max_speed_cache_m_s_ = max_speed_m_s();
    return max_speed_cache_m_s_;
}

void TileCurrentModel::scan_directional_maxima() const {
    // Over the whole tile, nearest and bilinear samples are convex
    // combinations of the tile's own values, so their extremes are the
    // values' own: bounds_within over everywhere, at a sixth of the cost.
    constexpr int kHalf = DirectionalExtremes::kHalf;
    DirectionalExtremes extremes(bound_cos_, bound_sin_);
    for_each_hull_sample([&](double u, double v) { extremes.visit_along(u, v); });
    const double step = tile_.header.velocity_step_m_s;
    for (int k = 0; k < kHalf; ++k) {
        directional_max_m_s_[k] = extremes.water ? float_at_least(extremes.most[k] * step + 1e-9) : 0.0;
        directional_max_m_s_[k + kHalf] = extremes.water ? float_at_least(-extremes.least[k] * step + 1e-9) : 0.0;
    }
    directional_scanned_ = true;
}

double TileCurrentModel::directional_bound_m_s(double ex, double ey) const {
    if (!directional_scanned_) scan_directional_maxima();
    const BoundDirection d = bound_direction(ex, ey);
    const double bound = d.a * directional_max_m_s_[d.k] + d.b * directional_max_m_s_[(d.k + 1) % kBoundDirections];
    // Quantisation rounding aside, never above the speed bound.
    return std::fmin(bound, speed_bound_m_s()) + 1e-9;
}

CurrentBounds TileCurrentModel::bounds_within(double x0_m, double y0_m, double x1_m, double y1_m) const {
    const tile::TileHeader& h = tile_.header;
    DirectionalExtremes extremes(bound_cos_, bound_sin_);
    // The box in fractional cell coordinates, clamped to the cells (beyond
    // them the edge's values are held).
    const auto fractional = [](double lo_m, double hi_m, double origin_m, double spacing_m, std::size_t n, double& lo,
                               double& hi) {
        const double top = static_cast<double>(n - 1);
        lo = std::fmin(std::fmax((std::fmin(lo_m, hi_m) - origin_m) / spacing_m, 0.0), top);
        hi = std::fmin(std::fmax((std::fmax(lo_m, hi_m) - origin_m) / spacing_m, 0.0), top);
    };
    double fx0 = 0, fx1 = 0, fy0 = 0, fy1 = 0;
    fractional(x0_m, x1_m, h.origin_x_m, h.spacing_m, nx_, fx0, fx1);
    fractional(y0_m, y1_m, h.origin_y_m, h.spacing_m, ny_, fy0, fy1);
    if (methods_.horizontal == HorizontalInterpolation::nearest) {
        visit_nearest_within(fx0, fx1, fy0, fy1, extremes);
    } else {
        visit_bilinear_within(fx0, fx1, fy0, fy1, extremes);
    }
    CurrentBounds bounds;
    bounds.water = extremes.water;
    if (!extremes.water) return bounds;  // no sample here has a current: zero bounds
    // (Rounding: a margin well above the sums' error, in quanta of ~1e-4.)
    const double step = h.velocity_step_m_s;
    for (int k = 0; k < DirectionalExtremes::kHalf; ++k) {
        bounds.along_m_s[k] = float_at_least(extremes.most[k] * step + 1e-9);
        bounds.along_m_s[k + DirectionalExtremes::kHalf] = float_at_least(-extremes.least[k] * step + 1e-9);
    }
    bounds.speed_m_s = float_at_least(std::sqrt(extremes.max_squared) * step + 1e-9);
    return bounds;
}

void TileCurrentModel::visit_nearest_within(double fx0, double fx1, double fy0, double fy1, DirectionalExtremes& extremes) const {
    // The nearest cells of the box's points, each at every level and step.
    const auto first = [](double f) { return static_cast<std::size_t>(std::floor(f + 0.5)); };
    for (std::size_t t = 0; t < nt_; ++t) {
        for (std::size_t z = 0; z < nz_; ++z) {
            const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
            for (std::size_t iy = first(fy0); iy <= first(fy1); ++iy) {
                for (std::size_t ix = first(fx0); ix <= first(fx1); ++ix) {
                    const std::size_t c = iy * nx_ + ix;
                    if (tile_.valid_levels[c] > z) extremes.visit(plane[2 * c], plane[2 * c + 1]);
                }
            }
        }
    }
}

void TileCurrentModel::visit_bilinear_within(double fx0, double fx1, double fy0, double fy1, DirectionalExtremes& extremes) const {
    // Bilinear: within a cell whose four corners are wet, e . c and |c|
    // take their extremes over a rectangle at its corners (affine, or
    // convex, along each axis); a cell with a dry corner renormalises
    // over the wet ones, a convex combination of their values.
    // Cells [i, i + 1] meeting [lo, hi] (within 0 .. n - 1): from the
    // one holding lo to the one holding hi, the last cell n - 2.
    const auto cells = [](double lo, double hi, std::size_t n, std::size_t& first, std::size_t& last) {
        const double top_cell = n >= 2 ? static_cast<double>(n - 2) : 0.0;
        first = static_cast<std::size_t>(std::fmin(std::floor(lo), top_cell));
        last = static_cast<std::size_t>(std::fmax(std::fmin(std::ceil(hi) - 1.0, top_cell), static_cast<double>(first)));
    };
    std::size_t cx0 = 0, cx1 = 0, cy0 = 0, cy1 = 0;
    cells(fx0, fx1, nx_, cx0, cx1);
    cells(fy0, fy1, ny_, cy0, cy1);
    // A cell all of whose corners are wet at level z.
    const auto all_wet_at = [this](std::size_t cx, std::size_t cy, std::size_t z) {
        const std::size_t xb = std::min(cx + 1, nx_ - 1), yb = std::min(cy + 1, ny_ - 1);
        return tile_.valid_levels[cy * nx_ + cx] > z && tile_.valid_levels[cy * nx_ + xb] > z &&
               tile_.valid_levels[yb * nx_ + cx] > z && tile_.valid_levels[yb * nx_ + xb] > z;
    };
    for (std::size_t cy = cy0; cy <= cy1; ++cy) {
        for (std::size_t cx = cx0; cx <= cx1; ++cx) {
            const std::size_t xb = std::min(cx + 1, nx_ - 1), yb = std::min(cy + 1, ny_ - 1);
            const std::size_t corner[4] = {cy * nx_ + cx, cy * nx_ + xb, yb * nx_ + cx, yb * nx_ + xb};
            // The box's part of this cell, as weights along x and y.
            const double tx[2] = {std::fmax(fx0 - cx, 0.0), std::fmin(fx1 - cx, 1.0)};
            const double ty[2] = {std::fmax(fy0 - cy, 0.0), std::fmin(fy1 - cy, 1.0)};
            for (std::size_t t = 0; t < nt_; ++t) {
                for (std::size_t z = 0; z < nz_; ++z) {
                    const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
                    if (!all_wet_at(cx, cy, z)) {
                        for (const std::size_t c : corner) {
                            if (tile_.valid_levels[c] > z) extremes.visit(plane[2 * c], plane[2 * c + 1]);
                        }
                        continue;
                    }
                    // The box's corners in this cell, less those on its left
                    // or lower line that the wet cell there has visited
                    // (the same values: bilinear agrees along a shared line).
                    const int first_x = cx > cx0 && all_wet_at(cx - 1, cy, z) ? 1 : 0;
                    const int first_y = cy > cy0 && all_wet_at(cx, cy - 1, z) ? 1 : 0;
                    for (int iy = first_y; iy < 2; ++iy) {
                        const double wy = ty[iy];
                        for (int ix = first_x; ix < 2; ++ix) {
                            const double wx = tx[ix];
                            const double w[4] = {(1 - wx) * (1 - wy), wx * (1 - wy), (1 - wx) * wy, wx * wy};
                            double u = 0.0, v = 0.0;
                            for (int k = 0; k < 4; ++k) {
                                u += w[k] * plane[2 * corner[k]];
                                v += w[k] * plane[2 * corner[k] + 1];
                            }
                            extremes.visit(u, v);
                        }
                    }
                }
            }
        }
    }
}

double TileCurrentModel::max_speed_m_s() const {
    double max_squared = 0.0;
    for_each_hull_sample([&](double u, double v) { max_squared = std::fmax(max_squared, u * u + v * v); });
    return std::sqrt(max_squared) * tile_.header.velocity_step_m_s;
}

}  // namespace glidepath
