#include "ingest/cell_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "common/cubic_convolution.hpp"
#include "common/input_error.hpp"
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


void check_plausible(const std::vector<double>& slab, const GriddedVariable& var) {
    for (double value : slab) {
        if (valid(value) && std::fabs(value) > kPlausibleSpeedLimitM_s) {
            throw InputError(var.where() + ": value " + std::to_string(value) +
                             " m/s is not a plausible ocean current and is not declared as _FillValue or missing_value");
        }
    }
}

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

}  // namespace

double interpolate(const std::vector<double>& slab, const GridWindow& window, const FractionalIndex& f,
                   ResampleMethod method) {
    switch (method) {
        case ResampleMethod::nearest: return node(slab, window.nx(), std::lround(f.j), std::lround(f.i));
        case ResampleMethod::bilinear: return bilinear(slab, window.ny(), window.nx(), f);
        case ResampleMethod::bicubic: return bicubic(slab, window.ny(), window.nx(), f);
    }
    return std::nan("");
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

void choose_averaging(const GriddedVariable& var, double tile_spacing_m, Located& located) {
    double dx = 0.0, dy = 0.0;
    source_spacing_m(var, located.window, dx, dy);
    if (dx > 0.0 && dy > 0.0 && tile_spacing_m >= 2.0 * dx && tile_spacing_m >= 2.0 * dy) {
        located.averaging = true;
        located.half_columns = 0.5 * tile_spacing_m / dx;
        located.half_rows = 0.5 * tile_spacing_m / dy;
    }
}

// The window is read in strips of rows that fit the memory budget, each
// cell interpolated (or averaged over its footprint) from the strip holding it.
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

}  // namespace glidepath
