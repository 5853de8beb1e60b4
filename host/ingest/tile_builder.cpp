#include "ingest/tile_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ingest/cf_time.hpp"
#include "glidepath/tile_format.hpp"
#include "common/input_error.hpp"
#include "ingest/cell_sampling.hpp"
#include "ingest/proj_transform.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

namespace {

constexpr double kMetresPerDegreeLat = 111320.0;
constexpr std::size_t kWindowMarginCells = 3;

bool valid(double value) { return !std::isnan(value); }

// Indices of axis values in [lo, hi], plus the nearest outside on each side
// so that interpolation up to the bounds has both neighbours.
std::vector<std::size_t> select_bracketing(const std::vector<double>& axis, double lo, double hi) {
    std::vector<std::size_t> selected;
    for (std::size_t k = 0; k < axis.size(); ++k) {
        const bool inside = axis[k] >= lo && axis[k] <= hi;
        const bool before = k + 1 < axis.size() && axis[k] < lo && axis[k + 1] > lo;
        const bool after = k > 0 && axis[k] > hi && axis[k - 1] < hi;
        if (inside || before || after) selected.push_back(k);
    }
    return selected;
}

// The region asked for (or the forecast's coverage), checked to fit one
// local frame.
GeoBox checked_region(const ForecastSource& source, const TileRequest& request, TileBuildReport& report) {
    GeoBox region = request.region.value_or(grid_coverage(source.u.grid));
    if (!request.region) {
        report.notes.push_back("no --region given: using the forecast's coverage");
        // Say what is wrong with the file's coverage, not with an option not given.
        const double width_deg = region.east_unwrapped_deg() - region.west_deg;
        const bool global = width_deg >= 350.0, polar = std::fabs(region.north_deg) > 89.0 || std::fabs(region.south_deg) > 89.0;
        const double wide_m = width_deg * kMetresPerDegreeLat * std::cos(region.centre_lat_deg() * kDegToRad);
        const double high_m = (region.north_deg - region.south_deg) * kMetresPerDegreeLat;
        if (global || polar || wide_m > 2.0e6 || high_m > 2.0e6) {
            std::string what = global ? "is global (all longitudes)" : polar ? "reaches a pole" : "is about " +
                               std::to_string(static_cast<long>(wide_m / 1000)) + " x " + std::to_string(static_cast<long>(high_m / 1000)) + " km";
            if (global && polar) what += " and reaches a pole";
            throw InputError(source.u.where() + ": the file's coverage " + what +
                             ", too large for one local frame (at most 2000 km a side): give the mission's --region S,W,N,E");
        }
    }
    if (!(region.north_deg >= region.south_deg) || std::fabs(region.north_deg) > 89.0 || std::fabs(region.south_deg) > 89.0) {
        throw InputError("--region: south must not exceed north, and both must lie within 89 degrees of the equator");
    }
    const double width_m = (region.east_unwrapped_deg() - region.west_deg) * kMetresPerDegreeLat *
                           std::cos(region.centre_lat_deg() * kDegToRad);
    const double height_m = (region.north_deg - region.south_deg) * kMetresPerDegreeLat;
    if (width_m > 2.0e6 || height_m > 2.0e6) {
        throw InputError("region of about " + std::to_string(static_cast<long>(width_m / 1000)) + " x " +
                         std::to_string(static_cast<long>(height_m / 1000)) +
                         " km is too large for one local frame (at most 2000 km a side); give a smaller --region");
    }
    return region;
}

// The tile's frame (centred on the region) and the regular grid covering
// the region's projected outline.
TileContent framed_grid(const GeoBox& region, const ProjTransverseMercator& projection, const TileRequest& request) {
    double x_min = std::numeric_limits<double>::max(), x_max = -x_min, y_min = x_min, y_max = -x_min;
    const auto include = [&](double lat, double lon) {
        double x, y;
        projection.forward(lat, lon, x, y);
        x_min = std::min(x_min, x), x_max = std::max(x_max, x), y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    };
    const double east = region.east_unwrapped_deg();
    for (int k = 0; k <= 64; ++k) {
        const double f = k / 64.0;
        const double lon = region.west_deg + f * (east - region.west_deg);
        const double lat = region.south_deg + f * (region.north_deg - region.south_deg);
        include(region.south_deg, lon);
        include(region.north_deg, lon);
        include(lat, region.west_deg);
        include(lat, east);
    }
    TileContent content;
    const double cells_x = std::ceil((x_max - x_min) / request.spacing_m);
    const double cells_y = std::ceil((y_max - y_min) / request.spacing_m);
    if (cells_x > tile::kMaxCellsPerAxis || cells_y > tile::kMaxCellsPerAxis || cells_x * cells_y > 5.0e7) {
        throw InputError("--spacing: " + std::to_string(request.spacing_m) + " m over this region gives " +
                         std::to_string(static_cast<long>(cells_x)) + " x " + std::to_string(static_cast<long>(cells_y)) +
                         " cells, too many for one tile");
    }
    content.nx = static_cast<std::uint32_t>(std::max(1.0, cells_x));
    content.ny = static_cast<std::uint32_t>(std::max(1.0, cells_y));
    content.spacing_m = request.spacing_m;
    content.origin_x_m = 0.5 * (x_min + x_max) - 0.5 * (content.nx - 1) * request.spacing_m;
    content.origin_y_m = 0.5 * (y_min + y_max) - 0.5 * (content.ny - 1) * request.spacing_m;
    content.projection_lat0_deg = region.centre_lat_deg();
    content.projection_lon0_deg = region.centre_lon_deg();
    content.ellipsoid_a_m = kWgs84SemiMajorAxisM;
    content.ellipsoid_inv_f = kWgs84InverseFlattening;
    content.projection_k0 = 1.0;
    content.velocity_step_m_s = request.velocity_step_m_s;
    content.block_cells = request.block_cells;
    content.created_utc_s = request.created_utc_s;
    content.source_label = request.source_label;
    return content;
}

// The source's depth levels and time steps to keep (each bound plus one
// beyond); fills content's depth and time axes.
struct SelectedAxes {
    std::vector<std::size_t> levels, steps;
};
SelectedAxes select_axes(const ForecastSource& source, const TileRequest& request, TileContent& content) {
    SelectedAxes selected;
    selected.levels = select_bracketing(source.depths_m, request.depth_min_m, request.depth_max_m);
    if (selected.levels.empty()) {
        throw InputError("--depth: no depth level of the forecast lies in or next to " + std::to_string(request.depth_min_m) +
                         "-" + std::to_string(request.depth_max_m) + " m (levels span " + std::to_string(source.depths_m.front()) +
                         "-" + std::to_string(source.depths_m.back()) + " m)");
    }
    if (selected.levels.size() > tile::kMaxDepthLevels) throw InputError("--depth: more than 255 depth levels selected");
    const double t_lo = request.time_start_utc_s ? static_cast<double>(*request.time_start_utc_s) : -1e300;
    const double t_hi = request.time_end_utc_s ? static_cast<double>(*request.time_end_utc_s) : 1e300;
    if (t_hi < t_lo) throw InputError("--time: start is after end");
    selected.steps = select_bracketing(source.times_utc_s, t_lo, t_hi);
    if (selected.steps.empty()) {
        throw InputError("--time: the window misses the forecast, which runs from " +
                         format_iso8601_utc(static_cast<std::int64_t>(source.times_utc_s.front())) + " to " +
                         format_iso8601_utc(static_cast<std::int64_t>(source.times_utc_s.back())));
    }
    if (selected.steps.size() > 65535) {
        if (!request.time_start_utc_s && !request.time_end_utc_s) {
            throw InputError(source.u.where() + ": the forecast has " + std::to_string(selected.steps.size()) +
                             " time steps, more than a tile holds (65535): give a --time START,END window");
        }
        throw InputError("--time: the window selects " + std::to_string(selected.steps.size()) +
                         " time steps, more than a tile holds (65535): give a shorter window");
    }
    for (std::size_t z : selected.levels) content.depths_m.push_back(static_cast<float>(source.depths_m[z]));
    for (std::size_t t : selected.steps) content.times_utc_s.push_back(std::llround(source.times_utc_s[t]));
    for (std::size_t t = 1; t < content.times_utc_s.size(); ++t) {
        if (content.times_utc_s[t] <= content.times_utc_s[t - 1]) {
            throw InputError(source.u.where() + ": two time steps fall within the same UTC second");
        }
    }
    return selected;
}

// Where every cell lies, with its east/north directions in the plane (by
// PROJ, the host's reference projection).
std::vector<CellGeometry> cell_geometry(const TileContent& content, const ProjTransverseMercator& projection) {
    std::vector<CellGeometry> geometry(static_cast<std::size_t>(content.nx) * content.ny);
    for (std::size_t y = 0; y < content.ny; ++y) {
        for (std::size_t x = 0; x < content.nx; ++x) {
            CellGeometry& g = geometry[y * content.nx + x];
            projection.inverse(content.origin_x_m + x * content.spacing_m, content.origin_y_m + y * content.spacing_m,
                               g.lat_deg, g.lon_deg);
            const EastNorthBasis basis = projection.east_north_basis(g.lat_deg, g.lon_deg);
            g.east_x = basis.east_x, g.east_y = basis.east_y;
            g.north_x = basis.north_x, g.north_y = basis.north_y;
        }
    }
    return geometry;
}

// Refuses, before reading anything large, a region whose source window is
// more than `max_source_points` for a time step and level, or whose
// narrowest strip of rows (or, for 2-D grids, the locator's copy of the
// coordinates) does not fit the memory budget.
void check_memory_budget(const ForecastSource& source, const GeoBox& region, const TileRequest& request) {
    const char* what = request.region ? "the region" : "the forecast's coverage (no --region given)";
    for (const GriddedVariable* var : {&source.u, &source.v}) {
        const GridWindow window = window_for_box(var->grid, region, kWindowMarginCells, var->where());
        const double points = static_cast<double>(window.ny()) * static_cast<double>(window.nx());
        const double row_bytes = static_cast<double>(window.nx()) * var->bytes_per_point();
        const double held_bytes = 2.0 * 4.0 * row_bytes + (var->grid.curvilinear ? 40.0 * points : 0.0);
        char text[640];
        if (points > request.max_source_points) {
            std::snprintf(text, sizeof text,
                          "%s: %s covers a window of %zu x %zu source points, more than the %.0f million read for each "
                          "time step and level at most: give a smaller --region",
                          var->where().c_str(), what, window.ny(), window.nx(), request.max_source_points / 1e6);
            throw InputError(text);
        }
        if (held_bytes > request.memory_budget_bytes) {
            std::snprintf(text, sizeof text,
                          "%s: %s covers a window of %zu x %zu source points; even its narrowest strip of rows needs "
                          "about %.3g MiB, more than the memory budget of %.3g MiB: give a smaller --region",
                          var->where().c_str(), what, window.ny(), window.nx(), held_bytes / 1048576.0,
                          request.memory_budget_bytes / 1048576.0);
            throw InputError(text);
        }
    }
}

// Each cell keeps the levels that are wet from the surface down at every
// time step; deeper ones become seabed. Records the quantisation errors.
void settle_levels_and_errors(TileContent& content, const std::vector<std::uint8_t>& valid_everywhen,
                              const std::vector<float>& errors, const TileRequest& request, TileBuildReport& report) {
    const std::size_t cells = static_cast<std::size_t>(content.nx) * content.ny, nz = content.nz(), nt = content.nt();
    content.valid_levels.assign(cells, 0);
    if (request.keep_plane_values) report.plane_values_m_s.assign(content.samples.size(), std::nanf(""));
    double max_error = 0.0, sum_squares = 0.0;
    std::size_t counted = 0;
    for (std::size_t c = 0; c < cells; ++c) {
        std::size_t wet = 0;
        while (wet < nz && valid_everywhen[c * nz + wet]) ++wet;
        content.valid_levels[c] = static_cast<std::uint8_t>(wet);
        if (wet > 0) ++report.water_cells;
        const std::size_t y = c / content.nx, x = c % content.nx;
        for (std::size_t t = 0; t < nt; ++t) {
            for (std::size_t z = 0; z < nz; ++z) {
                for (std::size_t comp = 0; comp < 2; ++comp) {
                    const std::size_t index = tile::sample_index(t, z, y, x, comp, content.nx, content.ny, nz);
                    if (z >= wet) {
                        content.samples[index] = tile::kNoDataSample;
                        continue;
                    }
                    if (request.keep_plane_values) {
                        report.plane_values_m_s[index] =
                            static_cast<float>(content.samples[index] * request.velocity_step_m_s - errors[index]);
                    }
                    max_error = std::max(max_error, static_cast<double>(std::fabs(errors[index])));
                    sum_squares += static_cast<double>(errors[index]) * errors[index];
                    ++counted;
                }
            }
        }
    }
    content.max_quantisation_error_m_s = max_error;
    content.rms_quantisation_error_m_s = counted ? std::sqrt(sum_squares / static_cast<double>(counted)) : 0.0;
}

}  // namespace

TileContent build_tile(const ForecastSource& source, const TileRequest& request, TileBuildReport& report) {
    if (!(request.spacing_m > 0.0) || !std::isfinite(request.spacing_m)) {
        throw InputError("--spacing " + std::to_string(request.spacing_m) + ": must be a positive number of metres");
    }
    if (!(request.velocity_step_m_s > 0.0)) throw InputError("velocity step must be positive");
    if (request.depth_max_m < request.depth_min_m) throw InputError("--depth: minimum is deeper than maximum");
    report.notes = source.notes;
    report.source_time_steps = source.times_utc_s.size();
    report.source_depth_levels = source.depths_m.size();
    const GeoBox region = checked_region(source, request, report);
    report.region = region;
    const double lat0 = region.centre_lat_deg(), lon0 = region.centre_lon_deg();
    const ProjTransverseMercator projection(lat0, lon0);
    TileContent content = framed_grid(region, projection, request);
    const SelectedAxes axes = select_axes(source, request, content);

    const std::vector<CellGeometry> geometry = cell_geometry(content, projection);
    const std::size_t cells = geometry.size();
    const double tolerance_deg = 0.5 * request.spacing_m / (kMetresPerDegreeLat * std::cos(lat0 * kDegToRad));
    check_memory_budget(source, region, request);
    Located u_at = locate_cells(source.u, region, geometry, lon0, tolerance_deg);
    Located v_at = locate_cells(source.v, region, geometry, lon0, tolerance_deg);
    choose_averaging(source.u, request.spacing_m, u_at);
    choose_averaging(source.v, request.spacing_m, v_at);
    if (u_at.averaging || v_at.averaging) {
        char note[240];
        std::snprintf(note, sizeof note,
                      "the source grid is about %.0f times finer than the tile spacing: each tile cell is the mean of "
                      "the source points within it (a box average), not interpolated",
                      2.0 * std::max(u_at.half_columns, u_at.half_rows));
        report.notes.push_back(note);
    }
    std::vector<double> cos_angle, sin_angle;
    if (source.grid_relative) {
        const Located angle_at = locate_cells(*source.angle, region, geometry, lon0, tolerance_deg);
        const std::vector<double> angle_slab = source.angle->read_slab(0, 0, angle_at.window);
        cos_angle.assign(cells, std::nan(""));
        sin_angle.assign(cells, std::nan(""));
        for (std::size_t c = 0; c < cells; ++c) {
            if (!angle_at.where[c]) continue;
            const double angle = interpolate(angle_slab, angle_at.window, *angle_at.where[c], ResampleMethod::bilinear);
            cos_angle[c] = std::cos(angle);
            sin_angle[c] = std::sin(angle);
        }
    }

    // Stream time steps and levels: read, resample, rotate, quantise.
    const std::size_t nz = content.nz(), nt = content.nt();
    content.samples.assign(cells * nz * nt * 2, tile::kNoDataSample);
    std::vector<float> errors(content.samples.size(), 0.0f);
    std::vector<std::uint8_t> valid_everywhen(cells * nz, 1);
    for (std::size_t t = 0; t < nt; ++t) {
        for (std::size_t z = 0; z < nz; ++z) {
            const std::vector<double> u_cells = sample_cells(source.u, u_at, axes.steps[t], axes.levels[z], request);
            const std::vector<double> v_cells = sample_cells(source.v, v_at, axes.steps[t], axes.levels[z], request);
            for (std::size_t c = 0; c < cells; ++c) {
                double u = u_cells[c];
                double v = v_cells[c];
                if (source.grid_relative) {
                    const double east_m_s = u * cos_angle[c] - v * sin_angle[c];
                    const double north_m_s = u * sin_angle[c] + v * cos_angle[c];
                    u = east_m_s;
                    v = north_m_s;
                }
                if (!valid(u) || !valid(v)) {
                    valid_everywhen[c * nz + z] = 0;
                    continue;
                }
                const CellGeometry& g = geometry[c];
                const double plane[2] = {u * g.east_x + v * g.north_x, u * g.east_y + v * g.north_y};
                report.max_speed_m_s = std::max(report.max_speed_m_s, std::hypot(u, v));
                for (std::size_t comp = 0; comp < 2; ++comp) {
                    const double q = std::nearbyint(plane[comp] / request.velocity_step_m_s);
                    const std::size_t index = tile::sample_index(t, z, c / content.nx, c % content.nx, comp, content.nx,
                                                                 content.ny, nz);
                    content.samples[index] = static_cast<std::int16_t>(std::clamp(q, -32767.0, 32767.0));
                    errors[index] = static_cast<float>(content.samples[index] * request.velocity_step_m_s - plane[comp]);
                }
            }
        }
    }
    settle_levels_and_errors(content, valid_everywhen, errors, request, report);
    if (report.water_cells == 0) {
        throw InputError(source.u.where() + ": no water in the region (every cell is land, fill or outside the forecast)");
    }
    return content;
}

}  // namespace glidepath
