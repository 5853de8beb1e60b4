#include "model/gridded_current_model.hpp"

#include <cmath>
#include <limits>

#include "ocean/grid_index.hpp"

#include "common/axis_interpolation.hpp"
#include "common/cubic_convolution.hpp"
#include "glidepath/tile_format.hpp"

namespace glidepath {

namespace {

// The largest sum of absolute weights the Keys kernel gives one axis (1.25,
// at t = 0.5), found by sampling; the weights are cubics in t, so 1/512
// steps and a 0.1% margin bound it safely.
double keys_weight_bound() {
    double bound = 1.0;
    for (int k = 0; k <= 512; ++k) {
        double w[4];
        cubic_convolution_weights(k / 512.0, w);
        bound = std::fmax(bound, std::fabs(w[0]) + std::fabs(w[1]) + std::fabs(w[2]) + std::fabs(w[3]));
    }
    return bound * 1.001;
}

// How much 1-D interpolation along `nodes` can exceed the largest value it
// interpolates. Nearest and linear: not at all. Cubic (Lagrange through up to
// four nodes, linear in the values): the largest sum of absolute weights,
// sampled in every interval (each weight keeps its sign between nodes, so the
// sum is a cubic there) with a 0.1% margin. Akima (not linear in the values):
// its Hermite form is bounded by 1 + (16/9) * (interval / shortest interval
// nearby), from slopes at most three secants' worth (the end extension).
double axis_overshoot_bound(const std::vector<double>& nodes, AxisMethod method) {
    const std::size_t n = nodes.size();
    if (n < 3 || method == AxisMethod::nearest || method == AxisMethod::linear) return 1.0;
    double bound = 1.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double width = nodes[i + 1] - nodes[i];
        if (method == AxisMethod::akima) {
            double shortest = width;
            for (std::size_t k = i >= 2 ? i - 2 : 0; k + 1 < n && k <= i + 2; ++k) {
                shortest = std::fmin(shortest, nodes[k + 1] - nodes[k]);
            }
            bound = std::fmax(bound, 1.0 + 16.0 / 9.0 * width / shortest);
            continue;
        }
        for (int s = 0; s <= 64; ++s) {
            const double position = nodes[i] + width * s / 64.0;
            const AxisWindow window = axis_window(nodes.data(), n, position, method);
            double sum = 0.0;
            for (std::size_t k = 0; k < window.count; ++k) {
                double unit[4] = {0, 0, 0, 0};
                unit[k] = 1.0;
                sum += std::fabs(interpolate_on_axis(nodes.data(), window, unit, position, method));
            }
            bound = std::fmax(bound, sum * 1.001);
        }
    }
    return bound;
}

}  // namespace

GriddedCurrentModel::GriddedCurrentModel(const GriddedCurrents& grid, HostInterpolation methods)
    : grid_(grid), methods_(methods) {
    double max_speed_m_s = 0.0;
    const std::size_t nz = grid_.depths_m.size();
    for (std::size_t t = 0; t < grid_.times_utc_s.size(); ++t) {
        for (std::size_t z = 0; z < nz; ++z) {
            for (std::size_t y = 0; y < grid_.ny; ++y) {
                for (std::size_t x = 0; x < grid_.nx; ++x) {
                    const double speed = std::hypot(value(t, z, y, x, 0), value(t, z, y, x, 1));
                    if (speed > max_speed_m_s) max_speed_m_s = speed;  // NaN (no data) never compares greater
                }
            }
        }
    }
    const double horizontal = methods_.horizontal == ResampleMethod::bicubic ? keys_weight_bound() * keys_weight_bound() : 1.0;
    speed_bound_m_s_ = max_speed_m_s * horizontal * axis_overshoot_bound(grid_.depths_m, methods_.depth) *
                       axis_overshoot_bound(grid_.times_utc_s, methods_.time);
}

double GriddedCurrentModel::value(std::size_t t, std::size_t z, std::size_t y, std::size_t x, std::size_t c) const {
    return grid_.values_m_s[tile::sample_index(t, z, y, x, c, grid_.nx, grid_.ny, grid_.depths_m.size())];
}

double GriddedCurrentModel::horizontal(std::size_t t, std::size_t z, std::size_t c, double fx, double fy,
                                       std::size_t ix, std::size_t iy) const {
    const std::size_t nx = grid_.nx, ny = grid_.ny;
    if (methods_.horizontal == ResampleMethod::nearest) return value(t, z, iy, ix, c);
    const long x0 = static_cast<long>(std::floor(fx)), y0 = static_cast<long>(std::floor(fy));
    const double tx = fx - static_cast<double>(x0), ty = fy - static_cast<double>(y0);
    if (methods_.horizontal == ResampleMethod::bicubic && x0 >= 1 && y0 >= 1 && x0 + 2 < static_cast<long>(nx) &&
        y0 + 2 < static_cast<long>(ny)) {
        double wx[4], wy[4];
        cubic_convolution_weights(tx, wx);
        cubic_convolution_weights(ty, wy);
        double sum = 0.0;
        bool all_valid = true;
        for (int dy = -1; dy <= 2 && all_valid; ++dy) {
            for (int dx = -1; dx <= 2; ++dx) {
                const std::size_t cx = static_cast<std::size_t>(x0 + dx), cy = static_cast<std::size_t>(y0 + dy);
                if (grid_.valid_levels[cy * nx + cx] <= z) {
                    all_valid = false;
                    break;
                }
                sum += wx[dx + 1] * wy[dy + 1] * value(t, z, cy, cx, c);
            }
        }
        if (all_valid) return sum;  // else bilinear beside land or the seabed
    }
    double sum = 0.0, weight_sum = 0.0;
    for (int dy = 0; dy < 2; ++dy) {
        const std::size_t cy = clamp_index(y0 + dy, ny);
        for (int dx = 0; dx < 2; ++dx) {
            const std::size_t cx = clamp_index(x0 + dx, nx);
            const double w = (dy ? ty : 1.0 - ty) * (dx ? tx : 1.0 - tx);
            if (w <= 0.0 || grid_.valid_levels[cy * nx + cx] <= z) continue;
            sum += w * value(t, z, cy, cx, c);
            weight_sum += w;
        }
    }
    return weight_sum > 0.0 ? sum / weight_sum : value(t, z, iy, ix, c);
}

CurrentSample GriddedCurrentModel::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    CurrentSample result;
    const double fx = (x_m - grid_.origin_x_m) / grid_.spacing_m, fy = (y_m - grid_.origin_y_m) / grid_.spacing_m;
    if (!(fx >= -0.5 && fx <= grid_.nx - 0.5 && fy >= -0.5 && fy <= grid_.ny - 0.5)) {
        result.status = SampleStatus::outside_region;
        return result;
    }
    const std::size_t ix = clamp_index(std::lround(fx), grid_.nx), iy = clamp_index(std::lround(fy), grid_.ny);
    const std::size_t levels = grid_.valid_levels[iy * grid_.nx + ix];
    const std::size_t nz = grid_.depths_m.size(), nt = grid_.times_utc_s.size();
    if (levels == 0) {
        result.status = SampleStatus::land;
        return result;
    }
    if (nz > 1 && levels < nz && depth_m > grid_.depths_m[levels - 1]) {
        result.status = SampleStatus::below_seabed;
        return result;
    }
    if (t_utc_s < grid_.times_utc_s.front()) result.status = SampleStatus::held_first_step;
    if (t_utc_s > grid_.times_utc_s.back()) result.status = SampleStatus::held_last_step;
    const AxisWindow zw = nz > 1 ? axis_window(grid_.depths_m.data(), levels, depth_m, methods_.depth) : AxisWindow{};
    const AxisWindow tw = axis_window(grid_.times_utc_s.data(), nt, t_utc_s, methods_.time);
    double components[2];
    for (std::size_t c = 0; c < 2; ++c) {
        double per_time[8];
        for (std::size_t a = 0; a < tw.count; ++a) {
            double per_depth[8];
            for (std::size_t b = 0; b < zw.count; ++b) {
                per_depth[b] = horizontal(tw.first + a, zw.first + b, c, fx, fy, ix, iy);
            }
            per_time[a] = interpolate_on_axis(grid_.depths_m.data(), zw, per_depth, depth_m, methods_.depth);
        }
        components[c] = interpolate_on_axis(grid_.times_utc_s.data(), tw, per_time, t_utc_s, methods_.time);
    }
    result.u_m_s = components[0];
    result.v_m_s = components[1];
    return result;
}

double GriddedCurrentModel::seabed_depth_m(double x_m, double y_m) const {
    const double fx = (x_m - grid_.origin_x_m) / grid_.spacing_m, fy = (y_m - grid_.origin_y_m) / grid_.spacing_m;
    if (!(fx >= -0.5 && fx <= grid_.nx - 0.5 && fy >= -0.5 && fy <= grid_.ny - 0.5)) return -1.0;
    const std::size_t levels =
        grid_.valid_levels[clamp_index(std::lround(fy), grid_.ny) * grid_.nx + clamp_index(std::lround(fx), grid_.nx)];
    if (levels == 0) return -1.0;
    if (levels == grid_.depths_m.size()) return std::numeric_limits<double>::infinity();
    return grid_.depths_m[levels - 1];
}

}  // namespace glidepath
