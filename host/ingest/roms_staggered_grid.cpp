#include "ingest/roms_staggered_grid.hpp"

#include <cmath>

#include "common/geo_types.hpp"
#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "ingest/cf_coordinates.hpp"

namespace glidepath {

namespace {

constexpr double kMaskMismatchAllowed = 0.02;  // of the points checked

bool ends_with(const std::string& text, const std::string& end) {
    return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::size_t StaggerOnRho::neighbours(std::size_t j, std::size_t i, std::size_t out[2]) const {
    out[0] = j * rho_nx + i;
    if (stagger == GridStagger::u && i + 1 < rho_nx) {
        out[1] = j * rho_nx + i + 1;
        return 2;
    }
    if (stagger == GridStagger::v && j + 1 < rho_ny) {
        out[1] = (j + 1) * rho_nx + i;
        return 2;
    }
    return 1;
}

std::optional<StaggerOnRho> stagger_on_rho(const std::vector<NetcdfDimension>& dims,
                                           const std::vector<NetcdfDimension>& rho_dims) {
    if (dims.size() < 2 || rho_dims.size() < 2) return std::nullopt;
    const NetcdfDimension& y = dims[dims.size() - 2];
    const NetcdfDimension& x = dims[dims.size() - 1];
    const NetcdfDimension& rho_y = rho_dims[rho_dims.size() - 2];
    const NetcdfDimension& rho_x = rho_dims[rho_dims.size() - 1];
    StaggerOnRho on;
    on.rho_ny = rho_y.length;
    on.rho_nx = rho_x.length;
    const std::string y_name = to_lower(y.name), x_name = to_lower(x.name);
    if (y.name == rho_y.name && x.name == rho_x.name) {
        on.stagger = GridStagger::rho;
    } else if (y.length == rho_y.length && x.length + 1 == rho_x.length) {
        on.stagger = GridStagger::u;
    } else if (y.length + 1 == rho_y.length && x.length == rho_x.length) {
        on.stagger = GridStagger::v;
    } else if (y.length == rho_y.length && x.length == rho_x.length && ends_with(x_name, "_u")) {
        on.stagger = GridStagger::u;
    } else if (y.length == rho_y.length && x.length == rho_x.length && ends_with(y_name, "_v")) {
        on.stagger = GridStagger::v;
    } else if (y.length == rho_y.length && x.length == rho_x.length && ends_with(x_name, "_rho")) {
        on.stagger = GridStagger::rho;
    } else {
        return std::nullopt;
    }
    return on;
}

bool holds_no_positions(const HorizontalGrid& grid) {
    if (grid.lon_deg.empty() || grid.lat_deg.empty()) return true;
    for (double lon : grid.lon_deg) {
        if (lon != grid.lon_deg.front()) return false;
    }
    for (double lat : grid.lat_deg) {
        if (lat != grid.lat_deg.front()) return false;
    }
    return grid.lon_deg.size() > 1;
}

HorizontalGrid staggered_positions(const HorizontalGrid& rho, const StaggerOnRho& stagger, std::size_t ny, std::size_t nx) {
    HorizontalGrid grid;
    grid.curvilinear = true;
    grid.ny = ny;
    grid.nx = nx;
    grid.lon_deg.resize(ny * nx);
    grid.lat_deg.resize(ny * nx);
    const auto at = [&](long j, long i, double& lon, double& lat) {
        lon = rho.lon_at(static_cast<std::size_t>(j), static_cast<std::size_t>(i));
        lat = rho.lat_at(static_cast<std::size_t>(j), static_cast<std::size_t>(i));
    };
    const long rho_ny = static_cast<long>(rho.ny), rho_nx = static_cast<long>(rho.nx);
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            const long dj = stagger.stagger == GridStagger::v ? 1 : 0, di = stagger.stagger == GridStagger::u ? 1 : 0;
            long ja = static_cast<long>(j), ia = static_cast<long>(i);
            double t = 0.5;  // fraction from a to b
            if (ja + dj >= rho_ny || ia + di >= rho_nx) {
                // Past the last RHO point: half a cell beyond it.
                ja -= dj, ia -= di, t = 1.5;
            }
            double lon_a, lat_a, lon_b, lat_b;
            at(ja, ia, lon_a, lat_a);
            at(ja + dj, ia + di, lon_b, lat_b);
            lon_b = unwrap_longitude(lon_b, lon_a);
            grid.lon_deg[j * nx + i] = lon_a + t * (lon_b - lon_a);
            grid.lat_deg[j * nx + i] = lat_a + t * (lat_b - lat_a);
        }
    }
    return grid;
}

HorizontalGrid roms_grid_from_rho(const NetcdfFile& file, const std::string& var, const std::vector<NetcdfDimension>& dims,
                                  const HorizontalGrid& degenerate, std::string& note) {
    const std::string where = file.path() + ": " + var;
    const std::string held = "its coordinates '" + degenerate.lon_variable + "', '" + degenerate.lat_variable +
                             "' hold no positions (every point the same)";
    if (!file.has_variable("lon_rho") || !file.has_variable("lat_rho")) {
        throw InputError(where + ": " + held + ", and there is no lon_rho/lat_rho to place it from");
    }
    const std::vector<NetcdfDimension> rho_dims = file.dimensions("lon_rho");
    const std::optional<StaggerOnRho> stagger = stagger_on_rho(dims, rho_dims);
    if (rho_dims.size() != 2 || !stagger) {
        throw InputError(where + ": " + held + ", and its dimensions do not say where it lies on the RHO grid of lon_rho");
    }
    HorizontalGrid rho;
    rho.curvilinear = true;
    rho.ny = rho_dims[0].length;
    rho.nx = rho_dims[1].length;
    rho.lon_deg = read_scaled(file, "lon_rho");
    rho.lat_deg = read_scaled(file, "lat_rho");
    if (holds_no_positions(rho)) throw InputError(where + ": " + held + ", and neither does lon_rho/lat_rho");
    const std::size_t ny = dims[dims.size() - 2].length, nx = dims[dims.size() - 1].length;
    HorizontalGrid grid = staggered_positions(rho, *stagger, ny, nx);
    grid.lon_variable = "lon_rho";
    grid.lat_variable = "lat_rho";
    const char* name = stagger->stagger == GridStagger::u ? "u" : stagger->stagger == GridStagger::v ? "v" : "rho";
    note = where + ": " + held + "; placed at the ROMS C-grid " + name + " points of lon_rho/lat_rho";

    // The stagger checked where the masks can say: a u or v point is water
    // where both its RHO neighbours are.
    std::string mask, rho_mask;
    for (const std::string& candidate : file.variable_names()) {
        if (to_lower(candidate).rfind("mask", 0) != 0) continue;
        const std::vector<NetcdfDimension> d = file.dimensions(candidate);
        if (d.size() == 2 && mask.empty() && d[0].name == dims[dims.size() - 2].name && d[1].name == dims.back().name) mask = candidate;
        if (d.size() == 2 && rho_mask.empty() && same_dims(d, rho_dims)) rho_mask = candidate;
    }
    if (stagger->stagger == GridStagger::rho || mask.empty() || rho_mask.empty()) {
        note += " (not checked: no masks to compare)";
        return grid;
    }
    const std::vector<double> own = read_scaled(file, mask), on_rho = read_scaled(file, rho_mask);
    std::size_t checked = 0, differ = 0;
    for (std::size_t j = 0; j < ny; ++j) {
        for (std::size_t i = 0; i < nx; ++i) {
            std::size_t n[2];
            if (stagger->neighbours(j, i, n) != 2) continue;
            const bool water = on_rho[n[0]] > 0.5 && on_rho[n[1]] > 0.5;
            ++checked;
            if ((own[j * nx + i] > 0.5) != water) ++differ;
        }
    }
    if (checked > 0 && static_cast<double>(differ) > kMaskMismatchAllowed * static_cast<double>(checked)) {
        throw InputError(where + ": " + held + ", and its mask '" + mask + "' disagrees with '" + rho_mask +
                         "' under the ROMS C-grid stagger at " + std::to_string(differ) + " of " + std::to_string(checked) +
                         " points, so where its points lie cannot be established");
    }
    note += "; " + mask + " agrees with " + rho_mask + " under that stagger at " + std::to_string(checked - differ) + " of " +
            std::to_string(checked) + " points";
    return grid;
}

}  // namespace glidepath
