#include "tile_current_model.hpp"

#include <cmath>
#include <limits>

namespace glidepath {

namespace {

std::size_t clamp_index(long value, std::size_t count) {
    if (value < 0) return 0;
    if (static_cast<std::size_t>(value) >= count) return count - 1;
    return static_cast<std::size_t>(value);
}

}  // namespace

TileCurrentModel::TileCurrentModel(const tile::Tile& tile, InterpolationMethods methods)
    : tile_(tile),
      methods_(methods),
      nx_(tile.header.nx),
      ny_(tile.header.ny),
      nz_(tile.header.nz),
      nt_(tile.header.nt),
      level_stride_(2 * nx_ * ny_),
      time_stride_(2 * nx_ * ny_ * nz_) {}

bool TileCurrentModel::nearest_cell(double fx, double fy, std::size_t& ix, std::size_t& iy) const {
    if (!(fx >= -0.5 && fx <= static_cast<double>(nx_) - 0.5 && fy >= -0.5 && fy <= static_cast<double>(ny_) - 0.5)) {
        return false;
    }
    ix = clamp_index(std::lround(fx), nx_);
    iy = clamp_index(std::lround(fy), ny_);
    return true;
}

void TileCurrentModel::horizontal(std::size_t t, std::size_t z, double fx, double fy, std::size_t ix, std::size_t iy,
                                  double& u, double& v) const {
    const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
    if (methods_.horizontal == HorizontalInterpolation::nearest) {
        const std::int16_t* s = plane + 2 * (iy * nx_ + ix);
        u = s[0];
        v = s[1];
        return;
    }
    // Bilinear over the four cells around (fx, fy), constant beyond the edge.
    const long x0 = static_cast<long>(std::floor(fx)), y0 = static_cast<long>(std::floor(fy));
    const double tx = fx - static_cast<double>(x0), ty = fy - static_cast<double>(y0);
    double sum_u = 0.0, sum_v = 0.0, weight_sum = 0.0;
    for (int dy = 0; dy < 2; ++dy) {
        const std::size_t cy = clamp_index(y0 + dy, ny_);
        const double wy = dy ? ty : 1.0 - ty;
        for (int dx = 0; dx < 2; ++dx) {
            const std::size_t cx = clamp_index(x0 + dx, nx_);
            const double w = wy * (dx ? tx : 1.0 - tx);
            const std::size_t cell = cy * nx_ + cx;
            if (w <= 0.0 || tile_.valid_levels[cell] <= z) continue;
            sum_u += w * plane[2 * cell];
            sum_v += w * plane[2 * cell + 1];
            weight_sum += w;
        }
    }
    if (weight_sum > 0.0) {
        u = sum_u / weight_sum;
        v = sum_v / weight_sum;
    } else {  // only when (fx, fy) sits exactly on the nearest cell's centre line
        const std::int16_t* s = plane + 2 * (iy * nx_ + ix);
        u = s[0];
        v = s[1];
    }
}

CurrentSample TileCurrentModel::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    const tile::TileHeader& h = tile_.header;
    CurrentSample result;
    const double fx = (x_m - h.origin_x_m) / h.spacing_m;
    const double fy = (y_m - h.origin_y_m) / h.spacing_m;
    std::size_t ix = 0, iy = 0;
    if (!nearest_cell(fx, fy, ix, iy)) {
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
        if (t_utc_s < first_s) result.status = SampleStatus::held_first_step;
    } else if (t_utc_s >= last_s) {
        t0 = t1 = nt_ - 1;
        if (t_utc_s > last_s) result.status = SampleStatus::held_last_step;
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

    // x/y on each layer, then depth, then time.
    double u00, v00, u01 = 0, v01 = 0, u10 = 0, v10 = 0, u11 = 0, v11 = 0;
    horizontal(t0, z0, fx, fy, ix, iy, u00, v00);
    if (z1 != z0) horizontal(t0, z1, fx, fy, ix, iy, u01, v01);
    const double ut0 = z1 != z0 ? u00 + wz * (u01 - u00) : u00;
    const double vt0 = z1 != z0 ? v00 + wz * (v01 - v00) : v00;
    double u = ut0, v = vt0;
    if (t1 != t0) {
        horizontal(t1, z0, fx, fy, ix, iy, u10, v10);
        if (z1 != z0) horizontal(t1, z1, fx, fy, ix, iy, u11, v11);
        const double ut1 = z1 != z0 ? u10 + wz * (u11 - u10) : u10;
        const double vt1 = z1 != z0 ? v10 + wz * (v11 - v10) : v10;
        u = ut0 + wt * (ut1 - ut0);
        v = vt0 + wt * (vt1 - vt0);
    }
    result.u_m_s = u * h.velocity_step_m_s;
    result.v_m_s = v * h.velocity_step_m_s;
    return result;
}

double TileCurrentModel::seabed_depth_m(double x_m, double y_m) const {
    const tile::TileHeader& h = tile_.header;
    std::size_t ix = 0, iy = 0;
    if (!nearest_cell((x_m - h.origin_x_m) / h.spacing_m, (y_m - h.origin_y_m) / h.spacing_m, ix, iy)) return -1.0;
    const std::size_t levels = tile_.valid_levels[iy * nx_ + ix];
    if (levels == 0) return -1.0;
    if (levels == nz_) return std::numeric_limits<double>::infinity();
    return tile_.depths_m[levels - 1];
}

double TileCurrentModel::max_speed_m_s() const {
    double max_squared = 0.0;
    const std::size_t cells = nx_ * ny_;
    for (std::size_t t = 0; t < nt_; ++t) {
        for (std::size_t z = 0; z < nz_; ++z) {
            const std::int16_t* plane = tile_.samples + t * time_stride_ + z * level_stride_;
            for (std::size_t c = 0; c < cells; ++c) {
                if (tile_.valid_levels[c] <= z) continue;
                const double u = plane[2 * c], v = plane[2 * c + 1];
                if (u * u + v * v > max_squared) max_squared = u * u + v * v;
            }
        }
    }
    return std::sqrt(max_squared) * tile_.header.velocity_step_m_s;
}

}  // namespace glidepath
