#include "ingest/tile_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ingest/cf_time.hpp"
#include "common/cubic_convolution.hpp"
#include "glidepath/tile_format.hpp"
#include "common/input_error.hpp"
#include "ingest/proj_transform.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

namespace {

constexpr double kPlausibleSpeedLimitM_s = 20.0;  // no ocean current is faster
constexpr double kMetresPerDegreeLat = 111320.0;
constexpr std::size_t kWindowMarginCells = 3;

bool valid(double value) { return !std::isnan(value); }

double node(const std::vector<double>& slab, std::size_t nx, long j, long i) {
    return slab[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
}

double bilinear(const std::vector<double>& slab, std::size_t ny, std::size_t nx, const FractionalIndex& f) {
    const long nearest_j = std::lround(f.j), nearest_i = std::lround(f.i);
    if (!valid(node(slab, nx, nearest_j, nearest_i))) return std::nan("");
    const long j0 = ny < 2 ? 0 : std::clamp<long>(static_cast<long>(std::floor(f.j)), 0, static_cast<long>(ny) - 2);
    const long i0 = nx < 2 ? 0 : std::clamp<long>(static_cast<long>(std::floor(f.i)), 0, static_cast<long>(nx) - 2);
    const double tj = ny < 2 ? 0.0 : f.j - static_cast<double>(j0);
    const double ti = nx < 2 ? 0.0 : f.i - static_cast<double>(i0);
    double sum = 0.0, weight_sum = 0.0;
    for (long dj = 0; dj <= (ny < 2 ? 0 : 1); ++dj) {
        for (long di = 0; di <= (nx < 2 ? 0 : 1); ++di) {
            const double value = node(slab, nx, j0 + dj, i0 + di);
            const double weight = (dj ? tj : 1.0 - tj) * (di ? ti : 1.0 - ti);
            if (!valid(value) || weight <= 0.0) continue;
            sum += weight * value;
            weight_sum += weight;
        }
    }
    // Weights of the valid nodes renormalised: near land the field is
    // extended from its wet neighbours, never from fill values.
    return weight_sum > 0.0 ? sum / weight_sum : node(slab, nx, nearest_j, nearest_i);
}

double bicubic(const std::vector<double>& slab, std::size_t ny, std::size_t nx, const FractionalIndex& f) {
    const long j0 = static_cast<long>(std::floor(f.j)), i0 = static_cast<long>(std::floor(f.i));
    if (j0 < 1 || i0 < 1 || j0 + 2 >= static_cast<long>(ny) || i0 + 2 >= static_cast<long>(nx)) {
        return bilinear(slab, ny, nx, f);
    }
    double wj[4], wi[4];
    cubic_convolution_weights(f.j - static_cast<double>(j0), wj);
    cubic_convolution_weights(f.i - static_cast<double>(i0), wi);
    double sum = 0.0;
    for (long dj = -1; dj <= 2; ++dj) {
        for (long di = -1; di <= 2; ++di) {
            const double value = node(slab, nx, j0 + dj, i0 + di);
            if (!valid(value)) return bilinear(slab, ny, nx, f);  // needs all 16 wet nodes
            sum += wj[dj + 1] * wi[di + 1] * value;
        }
    }
    return sum;
}

double interpolate(const std::vector<double>& slab, const GridWindow& window, const FractionalIndex& f,
                   ResampleMethod method) {
    switch (method) {
        case ResampleMethod::nearest: return node(slab, window.nx(), std::lround(f.j), std::lround(f.i));
        case ResampleMethod::bilinear: return bilinear(slab, window.ny(), window.nx(), f);
        case ResampleMethod::bicubic: return bicubic(slab, window.ny(), window.nx(), f);
    }
    return std::nan("");
}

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

struct CellGeometry {
    double lat_deg, lon_deg;
    double east_x, east_y, north_x, north_y;  // unit vectors of east and north in the plane
};

void check_plausible(const std::vector<double>& slab, const GriddedVariable& var) {
    for (double value : slab) {
        if (valid(value) && std::fabs(value) > kPlausibleSpeedLimitM_s) {
            throw InputError(var.where() + ": value " + std::to_string(value) +
                             " m/s is not a plausible ocean current and is not declared as _FillValue or missing_value");
        }
    }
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

// Where each cell falls in one source variable's grid, the window read,
// and, where the source is much finer than the tile, the footprint of a
// tile cell in source rows and columns (averaged over, not interpolated).
struct Located {
    GridWindow window;
    std::vector<std::optional<FractionalIndex>> where;
    bool averaging = false;
    double half_rows = 0.0, half_columns = 0.0;  // half a tile cell, in source nodes
};

// The source's node spacing (m) along rows and columns near the window's
// centre.
void source_spacing_m(const GriddedVariable& var, const GridWindow& w, double& dx_m, double& dy_m) {
    const std::size_t jc = w.j0 + w.ny() / 2, kc = w.nx() / 2;
    const std::size_t i = w.column(kc), i1 = w.column(kc + 1 < w.nx() ? kc + 1 : kc);
    const std::size_t j1 = jc + 1 < w.j1 ? jc + 1 : jc;
    const auto lon = [&](std::size_t j, std::size_t ii) { return var.grid.curvilinear ? var.grid.lon_at(j, ii) : var.grid.lon_deg[ii]; };
    const auto lat = [&](std::size_t j, std::size_t ii) { return var.grid.curvilinear ? var.grid.lat_at(j, ii) : var.grid.lat_deg[j]; };
    const double coslat = std::cos(lat(jc, i) * kDegToRad);
    const auto metres = [&](std::size_t ja, std::size_t ia, std::size_t jb, std::size_t ib) {
        const double dlon = unwrap_longitude(lon(jb, ib), lon(ja, ia)) - lon(ja, ia), dlat = lat(jb, ib) - lat(ja, ia);
        return std::hypot(dlon * kMetresPerDegreeLat * coslat, dlat * kMetresPerDegreeLat);
    };
    dx_m = i1 != i ? metres(jc, i, jc, i1) : 0.0;
    dy_m = j1 != jc ? metres(jc, i, j1, i) : 0.0;
}
Located locate_cells(const GriddedVariable& var, const GeoBox& region, const std::vector<CellGeometry>& geometry,
                     double lon0, double tolerance_deg) {
    Located located;
    located.window = window_for_box(var.grid, region, kWindowMarginCells, var.where());
    const HorizontalLocator locator(var.grid, located.window, lon0, tolerance_deg);
    located.where.resize(geometry.size());
    for (std::size_t c = 0; c < geometry.size(); ++c) located.where[c] = locator.locate(geometry[c].lat_deg, geometry[c].lon_deg);
    return located;
}

// Marks `located` for averaging when the source is at least twice as fine
// as the tile along both axes (a stride would alias the flow).
void choose_averaging(const GriddedVariable& var, double tile_spacing_m, Located& located) {
    double dx = 0.0, dy = 0.0;
    source_spacing_m(var, located.window, dx, dy);
    if (dx > 0.0 && dy > 0.0 && tile_spacing_m >= 2.0 * dx && tile_spacing_m >= 2.0 * dy) {
        located.averaging = true;
        located.half_columns = 0.5 * tile_spacing_m / dx;
        located.half_rows = 0.5 * tile_spacing_m / dy;
    }
}

// The mean of the valid source nodes within a tile cell's footprint around
// `f` (rows and columns of `slab`, whose first row is window row `row0`);
// NaN when the nearest node is not valid (land stays land, as in bilinear).
double footprint_mean(const std::vector<double>& slab, std::size_t rows, std::size_t nx, long row0, const FractionalIndex& f,
                      const Located& at) {
    const long nearest_j = std::lround(f.j) - row0, nearest_i = std::lround(f.i);
    if (nearest_j < 0 || nearest_j >= static_cast<long>(rows) || !valid(node(slab, nx, nearest_j, nearest_i))) return std::nan("");
    const long ja = std::max<long>(0, static_cast<long>(std::ceil(f.j - at.half_rows)) - row0);
    const long jb = std::min<long>(static_cast<long>(rows) - 1, static_cast<long>(std::floor(f.j + at.half_rows)) - row0);
    const long ia = std::max<long>(0, static_cast<long>(std::ceil(f.i - at.half_columns)));
    const long ib = std::min<long>(static_cast<long>(nx) - 1, static_cast<long>(std::floor(f.i + at.half_columns)));
    double sum = 0.0;
    std::size_t n = 0;
    for (long j = ja; j <= jb; ++j) {
        for (long i = ia; i <= ib; ++i) {
            const double value = node(slab, nx, j, i);
            if (valid(value)) sum += value, ++n;
        }
    }
    return n ? sum / static_cast<double>(n) : std::nan("");
}

// Rows of the window a cell at fractional row f.j needs around it.
long rows_needed(const Located& at, ResampleMethod method) {
    if (at.averaging) return static_cast<long>(std::ceil(at.half_rows)) + 1;
    return method == ResampleMethod::bicubic ? 2 : 1;
}

// The variable's value at every cell, for one time step and level: the
// window read in strips of rows that fit the memory budget, each cell
// interpolated (or averaged over its footprint) from the strip holding it.
std::vector<double> sample_cells(const GriddedVariable& var, const Located& at, std::size_t step, std::size_t level,
                                 const TileRequest& request) {
    const std::size_t cells = at.where.size(), ny = at.window.ny(), nx = at.window.nx();
    std::vector<double> values(cells, std::nan(""));
    const long margin = rows_needed(at, request.method);
    const double row_bytes = static_cast<double>(nx) * var.bytes_per_point();
    const long budget_rows = static_cast<long>(request.memory_budget_bytes / 2.0 / row_bytes);  // u and v alike
    const long strip = std::max<long>(1, budget_rows - 2 * margin - 1);
    // Cells by the strip their row falls in.
    const long strips = (static_cast<long>(ny) + strip - 1) / strip;
    std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(strips));
    for (std::size_t c = 0; c < cells; ++c) {
        if (!at.where[c]) continue;
        const long row = std::clamp<long>(static_cast<long>(std::floor(at.where[c]->j)), 0, static_cast<long>(ny) - 1);
        members[static_cast<std::size_t>(row / strip)].push_back(c);
    }
    for (long s = 0; s < strips; ++s) {
        if (members[static_cast<std::size_t>(s)].empty()) continue;
        const long first = std::max<long>(0, s * strip - margin);
        const long last = std::min<long>(static_cast<long>(ny), (s + 1) * strip + margin + 1);
        GridWindow part = at.window;
        part.j0 = at.window.j0 + static_cast<std::size_t>(first);
        part.j1 = at.window.j0 + static_cast<std::size_t>(last);
        const std::vector<double> slab = var.read_slab(step, level, part);
        check_plausible(slab, var);
        for (const std::size_t c : members[static_cast<std::size_t>(s)]) {
            FractionalIndex f = *at.where[c];
            if (at.averaging) {
                values[c] = footprint_mean(slab, part.ny(), nx, first, f, at);
            } else {
                f.j -= static_cast<double>(first);
                values[c] = interpolate(slab, part, f, request.method);
            }
        }
    }
    return values;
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
            const double angle = bilinear(angle_slab, angle_at.window.ny(), angle_at.window.nx(), *angle_at.where[c]);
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
