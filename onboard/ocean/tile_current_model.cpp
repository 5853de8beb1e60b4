#include "ocean/tile_current_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glidepath/units.hpp"
#include "ocean/grid_index.hpp"

namespace glidepath {

namespace {

}  // namespace

TileCurrentModel::TileCurrentModel(const tile::Tile& tile, InterpolationMethods methods, double max_speed_m_s)
    : tile_(tile),
      methods_(methods),
      nx_(tile.header.nx),
      ny_(tile.header.ny),
      nz_(tile.header.nz),
      nt_(tile.header.nt),
      level_stride_(2 * nx_ * ny_),
      time_stride_(2 * nx_ * ny_ * nz_),
      max_speed_cache_m_s_(max_speed_m_s) {
    for (int k = 0; k < kBoundDirections / 2; ++k) {
        bound_cos_[k] = std::cos(2.0 * kPi * k / kBoundDirections);
        bound_sin_[k] = std::sin(2.0 * kPi * k / kBoundDirections);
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
    if (z < s.all_wet_levels) {  // the common case: every cell wet, weights sum to 1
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

CurrentSample TileCurrentModel::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    const tile::TileHeader& h = tile_.header;
    CurrentSample result;
    const double fx = (x_m - h.origin_x_m) / h.spacing_m;
    const double fy = (y_m - h.origin_y_m) / h.spacing_m;
    std::size_t ix = 0, iy = 0;
    if (!nearest_cell(fx, fy, ix, iy)) {
        note_if_beyond_window(fx, fy);
        result.status = SampleStatus::outside_region;
        return result;
    }
    const std::size_t levels = tile_.valid_levels[iy * nx_ + ix];
    if (levels == 0) {
        result.status = SampleStatus::land;
        return result;
    }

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
            while (z0 + 1 < levels && tile_.depths_m[z0 + 1] <= depth_m) ++z0;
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
        std::size_t lo = 0, hi = nt_ - 1;  // times[lo] < t < times[hi]
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            (static_cast<double>(tile_.times_utc_s[mid]) <= t_utc_s ? lo : hi) = mid;
        }
        t0 = lo;
        t1 = hi;
        wt = (t_utc_s - static_cast<double>(tile_.times_utc_s[t0])) /
             static_cast<double>(tile_.times_utc_s[t1] - tile_.times_utc_s[t0]);
        if (methods_.time == AxisInterpolation::nearest) {
            t0 = wt < 0.5 ? t0 : t1;
            t1 = t0;
            wt = 0.0;
        }
    }

    // x/y on each layer, then depth, then time. When both levels are wet at
    // every stencil cell (nearly always), the three steps fold into one
    // weighted sum over cells and (time, level) planes.
    const Stencil st = stencil(fx, fy, ix, iy);
    double u = 0.0, v = 0.0;
    if (z1 < st.all_wet_levels) {
        const std::size_t o00 = t0 * time_stride_ + z0 * level_stride_, o01 = t0 * time_stride_ + z1 * level_stride_;
        const std::size_t o10 = t1 * time_stride_ + z0 * level_stride_, o11 = t1 * time_stride_ + z1 * level_stride_;
        const double p00 = (1.0 - wt) * (1.0 - wz), p01 = (1.0 - wt) * wz, p10 = wt * (1.0 - wz), p11 = wt * wz;
        double sum_u = 0.0, sum_v = 0.0;
        // (One level, or one step, leaves terms of weight 0 out: the same sums.)
        if (z1 != z0) {
            for (int k = 0; k < st.count; ++k) {
                const std::int16_t* cell = tile_.samples + 2 * st.cells[k];
                const double w = st.weights[k];
                sum_u += w * (p00 * cell[o00] + p01 * cell[o01] + p10 * cell[o10] + p11 * cell[o11]);
                sum_v += w * (p00 * cell[o00 + 1] + p01 * cell[o01 + 1] + p10 * cell[o10 + 1] + p11 * cell[o11 + 1]);
            }
        } else if (t1 != t0) {
            for (int k = 0; k < st.count; ++k) {
                const std::int16_t* cell = tile_.samples + 2 * st.cells[k];
                sum_u += st.weights[k] * (p00 * cell[o00] + p10 * cell[o10]);
                sum_v += st.weights[k] * (p00 * cell[o00 + 1] + p10 * cell[o10 + 1]);
            }
        } else {
            for (int k = 0; k < st.count; ++k) {
                const std::int16_t* cell = tile_.samples + 2 * st.cells[k] + o00;
                sum_u += st.weights[k] * (p00 * cell[0]);
                sum_v += st.weights[k] * (p00 * cell[1]);
            }
        }
        u = sum_u;
        v = sum_v;
    } else {
        double u00 = 0, v00 = 0, u01 = 0, v01 = 0, u10 = 0, v10 = 0, u11 = 0, v11 = 0;
        horizontal(st, t0, z0, u00, v00);
        if (z1 != z0) horizontal(st, t0, z1, u01, v01);
        const double ut0 = z1 != z0 ? u00 + wz * (u01 - u00) : u00;
        const double vt0 = z1 != z0 ? v00 + wz * (v01 - v00) : v00;
        u = ut0;
        v = vt0;
        if (t1 != t0) {
            horizontal(st, t1, z0, u10, v10);
            if (z1 != z0) horizontal(st, t1, z1, u11, v11);
            const double ut1 = z1 != z0 ? u10 + wz * (u11 - u10) : u10;
            const double vt1 = z1 != z0 ? v10 + wz * (v11 - v10) : v10;
            u = ut0 + wt * (ut1 - ut0);
            v = vt0 + wt * (vt1 - vt0);
        }
    }
    result.u_m_s = u * h.velocity_step_m_s;
    result.v_m_s = v * h.velocity_step_m_s;
    return result;
}

double TileCurrentModel::seabed_depth_m(double x_m, double y_m) const {
    const tile::TileHeader& h = tile_.header;
    std::size_t ix = 0, iy = 0;
    const double fx = (x_m - h.origin_x_m) / h.spacing_m, fy = (y_m - h.origin_y_m) / h.spacing_m;
    if (!nearest_cell(fx, fy, ix, iy)) {
        note_if_beyond_window(fx, fy);
        return -1.0;
    }
    const std::size_t levels = tile_.valid_levels[iy * nx_ + ix];
    if (levels == 0) return -1.0;
    if (levels == nz_) return std::numeric_limits<double>::infinity();
    return tile_.depths_m[levels - 1];
}

double TileCurrentModel::speed_bound_m_s() const {
    if (max_speed_cache_m_s_ < 0.0) max_speed_cache_m_s_ = max_speed_m_s();
    return max_speed_cache_m_s_;
}

void TileCurrentModel::scan_directional_maxima() const {
    const double everywhere = std::numeric_limits<double>::infinity();
    const CurrentBounds whole = bounds_within(-everywhere, -everywhere, everywhere, everywhere);
    for (int k = 0; k < kBoundDirections; ++k) directional_max_m_s_[k] = whole.along_m_s[k];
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
    constexpr int kHalf = kBoundDirections / 2;
    const double* const cos_k = bound_cos_;
    const double* const sin_k = bound_sin_;
    double most[kHalf], least[kHalf];
    for (int k = 0; k < kHalf; ++k) {
        most[k] = -std::numeric_limits<double>::infinity();
        least[k] = std::numeric_limits<double>::infinity();
    }
    double max_squared = 0.0;
    bool water = false;
    // (Plain comparisons, not fmax / fmin: the samples are finite, and this
    // runs for every block of the planner's bound.)
    const auto visit = [&](double u, double v) {
        water = true;
        const double squared = u * u + v * v;
        if (squared > max_squared) max_squared = squared;
        for (int k = 0; k < kHalf; ++k) {
            const double along = u * cos_k[k] + v * sin_k[k];
            if (along > most[k]) most[k] = along;
            if (along < least[k]) least[k] = along;
        }
    };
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
        // The nearest cells of the box's points, each at every level and step.
        const auto first = [](double f) { return static_cast<std::size_t>(std::floor(f + 0.5)); };
        for (std::size_t t = 0; t < nt_; ++t) {
            for (std::size_t z = 0; z < nz_; ++z) {
                const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
                for (std::size_t iy = first(fy0); iy <= first(fy1); ++iy) {
                    for (std::size_t ix = first(fx0); ix <= first(fx1); ++ix) {
                        const std::size_t c = iy * nx_ + ix;
                        if (tile_.valid_levels[c] > z) visit(plane[2 * c], plane[2 * c + 1]);
                    }
                }
            }
        }
    } else {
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
                                if (tile_.valid_levels[c] > z) visit(plane[2 * c], plane[2 * c + 1]);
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
                                visit(u, v);
                            }
                        }
                    }
                }
            }
        }
    }
    CurrentBounds bounds;
    bounds.water = water;
    if (!water) return bounds;  // no sample here has a current: zero bounds
    // (Rounding: a margin well above the sums' error, in quanta of ~1e-4.)
    const double step = h.velocity_step_m_s;
    for (int k = 0; k < kHalf; ++k) {
        bounds.along_m_s[k] = float_at_least(most[k] * step + 1e-9);
        bounds.along_m_s[k + kHalf] = float_at_least(-least[k] * step + 1e-9);
    }
    bounds.speed_m_s = float_at_least(std::sqrt(max_squared) * step + 1e-9);
    return bounds;
}

double TileCurrentModel::max_speed_m_s() const {
    double max_squared = 0.0;
    for_each_valid_sample([&](double u, double v) { max_squared = std::fmax(max_squared, u * u + v * v); });
    return std::sqrt(max_squared) * tile_.header.velocity_step_m_s;
}

}  // namespace glidepath
