#include "ingest/fvcom_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "common/geo_types.hpp"
#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "glidepath/units.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_time.hpp"
#include "ingest/terrain_following_levels.hpp"

namespace glidepath {

namespace {

constexpr double kMetresPerDegreeLat = 111320.0;
constexpr double kMaxLatticeNodes = 4.0e6;

// A 1-D variable on dimension `dim`, scaled.
std::vector<double> node_values(const NetcdfFile& file, const std::string& var, const std::string& dim, std::size_t length) {
    const std::vector<NetcdfDimension> dims = file.dimensions(var);
    if (dims.size() != 1 || dims[0].name != dim || dims[0].length != length) {
        throw InputError(file.path() + ": " + var + ": expected one value per " + dim + " (" + std::to_string(length) + ")");
    }
    return read_scaled(file, var);
}

// True if (px, py) lies in the triangle a, b, c (edges included).
bool inside_triangle(double px, double py, const double* ax, const double* ay) {
    const auto cross = [&](int i, int j) { return (ax[j] - ax[i]) * (py - ay[i]) - (ay[j] - ay[i]) * (px - ax[i]); };
    const double d0 = cross(0, 1), d1 = cross(1, 2), d2 = cross(2, 0);
    const bool negative = d0 < 0 || d1 < 0 || d2 < 0, positive = d0 > 0 || d1 > 0 || d2 > 0;
    return !(negative && positive);
}

// The mesh's nodes ('lon', 'lat', 1-D); returns the node dimension's name.
std::string read_mesh_nodes(const NetcdfFile& file, const std::string& where, FvcomMesh& mesh) {
    const std::vector<NetcdfDimension> lon_dims = file.dimensions("lon");
    if (lon_dims.size() != 1) throw InputError(where + ": 'lon' must be 1-D, one value per node");
    const std::string node_dim = lon_dims[0].name;
    mesh.nodes = lon_dims[0].length;
    mesh.node_lon_deg = node_values(file, "lon", node_dim, mesh.nodes);
    mesh.node_lat_deg = node_values(file, "lat", node_dim, mesh.nodes);
    for (std::size_t n = 0; n < mesh.nodes; ++n) {
        if (!std::isfinite(mesh.node_lon_deg[n]) || !std::isfinite(mesh.node_lat_deg[n]) || std::fabs(mesh.node_lat_deg[n]) > 90.0) {
            throw InputError(where + ": node " + std::to_string(n) + " has no valid longitude and latitude");
        }
    }
    return node_dim;
}

// The triangles ('nv', nodes counted from 1); returns the element dimension's name.
std::string read_mesh_triangles(const NetcdfFile& file, const std::string& where, FvcomMesh& mesh) {
    // The triangles: nv (three, nele) or (nele, three), nodes counted from 1.
    if (!file.has_variable("nv")) throw InputError(where + ": no triangles ('nv')");
    const std::vector<NetcdfDimension> nv_dims = file.dimensions("nv");
    if (nv_dims.size() != 2 || (nv_dims[0].length != 3 && nv_dims[1].length != 3)) {
        throw InputError(where + ": 'nv' must be (three, nele), the three nodes of each element");
    }
    const bool three_first = nv_dims[0].length == 3;
    const std::string element_dim = three_first ? nv_dims[1].name : nv_dims[0].name;
    mesh.elements = three_first ? nv_dims[1].length : nv_dims[0].length;
    const std::vector<double> nv = file.read_all("nv");
    mesh.triangles.resize(3 * mesh.elements);
    for (std::size_t e = 0; e < mesh.elements; ++e) {
        for (std::size_t c = 0; c < 3; ++c) {
            const double node = three_first ? nv[c * mesh.elements + e] : nv[e * 3 + c];
            if (!(node >= 1.0 && node <= static_cast<double>(mesh.nodes))) {
                throw InputError(where + ": 'nv' names node " + number_text(node) + " for element " + std::to_string(e + 1) +
                                 " (nodes are 1 to " + std::to_string(mesh.nodes) + ")");
            }
            mesh.triangles[3 * e + c] = static_cast<std::int32_t>(node) - 1;
        }
    }
    return element_dim;
}

// The seabed ('h'), the sigma layers and the free surface ('zeta', if any);
// returns the sigma layers' dimensions and sets `deepest_m`.
std::vector<NetcdfDimension> read_mesh_depths(const NetcdfFile& file, const std::string& where, const std::string& node_dim,
                                              FvcomMesh& mesh, double& deepest_m) {
    // Depths: h and zeta at the nodes, sigma layers.
    if (!file.has_variable("h")) throw InputError(where + ": no seabed depth ('h') at the nodes");
    mesh.seabed_m = node_values(file, "h", node_dim, mesh.nodes);
    if (!file.has_variable("siglay")) throw InputError(where + ": no sigma layers ('siglay')");
    const std::vector<NetcdfDimension> sigma_dims = file.dimensions("siglay");
    mesh.layers = sigma_dims.empty() ? 0 : sigma_dims[0].length;
    mesh.sigma_per_node = sigma_dims.size() == 2;
    if (mesh.layers == 0 || sigma_dims.size() > 2 || (mesh.sigma_per_node && sigma_dims[1].length != mesh.nodes)) {
        throw InputError(where + ": 'siglay' must be (siglay, node) or (siglay)");
    }
    mesh.sigma = read_scaled(file, "siglay");
    for (double s : mesh.sigma) {
        if (!(s >= -1.0 - 1e-6 && s <= 1e-6)) throw InputError(where + ": 'siglay' holds " + number_text(s) + "; sigma lies in [-1, 0]");
    }
    if (file.has_variable("zeta")) {
        const std::vector<NetcdfDimension> d = file.dimensions("zeta");
        if (d.size() != 2 || d[1].name != node_dim) throw InputError(where + ": 'zeta' must be (time, node)");
        mesh.surface_variable = "zeta";
    }
    double deepest = 0.0;
    for (double h : mesh.seabed_m) deepest = std::isfinite(h) ? std::max(deepest, h) : deepest;
    deepest_m = deepest;
    if (!(deepest > 0.0)) throw InputError(where + ": 'h' has no positive seabed depth");

    return sigma_dims;
}

// The velocity pair u, v must be (time, siglay, nele).
void check_mesh_velocities(const NetcdfFile& file, const std::string& where, const std::string& element_dim,
                           const std::vector<NetcdfDimension>& sigma_dims) {
    const std::string u_name = "u", v_name = "v";
    for (const std::string& name : {u_name, v_name}) {
        if (!file.has_variable(name)) throw InputError(where + ": no velocity '" + name + "' at the elements");
        const std::vector<NetcdfDimension> d = file.dimensions(name);
        if (d.size() != 3 || d[2].name != element_dim || d[1].name != sigma_dims[0].name) {
            throw InputError(where + ": '" + name + "' must be (time, siglay, " + element_dim + "): velocities on the sigma layers");
        }
    }

}

// The lattice the mesh is read onto (about half the median element's size,
// at most kMaxLatticeNodes) and each lattice node's element.
HorizontalGrid mesh_lattice(const std::string& where, FvcomMesh& mesh) {
    // The lattice: about half the median element's size.
    const double lat0 = 0.5 * (*std::min_element(mesh.node_lat_deg.begin(), mesh.node_lat_deg.end()) +
                               *std::max_element(mesh.node_lat_deg.begin(), mesh.node_lat_deg.end()));
    const double coslat = std::cos(lat0 * kDegToRad);
    const double lon0 = mesh.node_lon_deg[0];
    std::vector<double> x(mesh.nodes), y(mesh.nodes);  // local metres
    for (std::size_t n = 0; n < mesh.nodes; ++n) {
        x[n] = (unwrap_longitude(mesh.node_lon_deg[n], lon0) - lon0) * kMetresPerDegreeLat * coslat;
        y[n] = (mesh.node_lat_deg[n] - lat0) * kMetresPerDegreeLat;
    }
    std::vector<double> sizes(mesh.elements);
    for (std::size_t e = 0; e < mesh.elements; ++e) {
        const std::int32_t* t = &mesh.triangles[3 * e];
        const double area = 0.5 * std::fabs((x[t[1]] - x[t[0]]) * (y[t[2]] - y[t[0]]) - (x[t[2]] - x[t[0]]) * (y[t[1]] - y[t[0]]));
        sizes[e] = std::sqrt(area);
    }
    std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
    mesh.element_size_m = sizes[sizes.size() / 2];
    if (!(mesh.element_size_m > 0.0)) throw InputError(where + ": its elements have no area");
    const double x_min = *std::min_element(x.begin(), x.end()), x_max = *std::max_element(x.begin(), x.end());
    const double y_min = *std::min_element(y.begin(), y.end()), y_max = *std::max_element(y.begin(), y.end());
    double spacing = 0.5 * mesh.element_size_m;
    const double area_nodes = ((x_max - x_min) / spacing + 1.0) * ((y_max - y_min) / spacing + 1.0);
    if (area_nodes > kMaxLatticeNodes) spacing *= std::sqrt(area_nodes / kMaxLatticeNodes);
    mesh.lattice_spacing_m = spacing;
    const std::size_t nx = static_cast<std::size_t>(std::floor((x_max - x_min) / spacing)) + 1;
    const std::size_t ny = static_cast<std::size_t>(std::floor((y_max - y_min) / spacing)) + 1;
    HorizontalGrid lattice;
    lattice.curvilinear = false;
    lattice.nx = nx;
    lattice.ny = ny;
    lattice.lon_variable = "longitude lattice over the FVCOM mesh";
    lattice.lat_variable = "latitude lattice over the FVCOM mesh";
    for (std::size_t i = 0; i < nx; ++i) lattice.lon_deg.push_back(lon0 + (x_min + spacing * i) / (kMetresPerDegreeLat * coslat));
    for (std::size_t j = 0; j < ny; ++j) lattice.lat_deg.push_back(lat0 + (y_min + spacing * j) / kMetresPerDegreeLat);
    // Each lattice node's element: the triangles' bounding boxes, then the
    // point-in-triangle test.
    mesh.element_at.assign(nx * ny, -1);
    for (std::size_t e = 0; e < mesh.elements; ++e) {
        const std::int32_t* t = &mesh.triangles[3 * e];
        const double tx[3] = {x[t[0]], x[t[1]], x[t[2]]}, ty[3] = {y[t[0]], y[t[1]], y[t[2]]};
        const long i0 = static_cast<long>(std::ceil((std::min({tx[0], tx[1], tx[2]}) - x_min) / spacing));
        const long i1 = static_cast<long>(std::floor((std::max({tx[0], tx[1], tx[2]}) - x_min) / spacing));
        const long j0 = static_cast<long>(std::ceil((std::min({ty[0], ty[1], ty[2]}) - y_min) / spacing));
        const long j1 = static_cast<long>(std::floor((std::max({ty[0], ty[1], ty[2]}) - y_min) / spacing));
        for (long j = std::max(0L, j0); j <= std::min(j1, static_cast<long>(ny) - 1); ++j) {
            for (long i = std::max(0L, i0); i <= std::min(i1, static_cast<long>(nx) - 1); ++i) {
                std::int32_t& at = mesh.element_at[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)];
                if (at < 0 && inside_triangle(x_min + spacing * i, y_min + spacing * j, tx, ty)) at = static_cast<std::int32_t>(e);
            }
        }
    }
    return lattice;
}

}  // namespace

void open_fvcom_forecast(ForecastSource& source, const NetcdfFile& file, const std::vector<double>& fixed_depths_m) {
    const std::string where = file.path() + ": FVCOM mesh";
    auto mesh = std::make_shared<FvcomMesh>();
    if (!file.has_variable("lon") || !file.has_variable("lat")) {
        throw InputError(where + ": no node longitudes and latitudes ('lon', 'lat'): a Cartesian FVCOM mesh (x, y in metres) "
                         "is not converted; give the spherical output");
    }
    const std::string node_dim = read_mesh_nodes(file, where, *mesh);
    const std::string element_dim = read_mesh_triangles(file, where, *mesh);
    double deepest = 0.0;
    const std::vector<NetcdfDimension> sigma_dims = read_mesh_depths(file, where, node_dim, *mesh, deepest);
    check_mesh_velocities(file, where, element_dim, sigma_dims);
    const std::string u_name = "u", v_name = "v";
    const HorizontalGrid lattice = mesh_lattice(where, *mesh);
    const std::size_t nx = lattice.nx, ny = lattice.ny;
    const double spacing = mesh->lattice_spacing_m;
    mesh->depths_m = fixed_depths_m.empty() ? standard_depth_levels_m(deepest) : fixed_depths_m;
    mesh->u_variable = u_name;

    for (const bool is_u : {true, false}) {
        GriddedVariable var;
        var.file = &file;
        var.name = is_u ? u_name : v_name;
        const std::vector<NetcdfDimension> d = file.dimensions(var.name);
        var.dims = {d[0], d[1], NetcdfDimension{"lattice_lat", ny}, NetcdfDimension{"lattice_lon", nx}};
        var.time_dim = 0;
        var.depth_dim = 1;
        var.grid = lattice;
        var.to_si = velocity_units_to_m_s(file, var.name);
        var.fvcom = mesh;
        (is_u ? source.u : source.v) = std::move(var);
    }
    source.grid_relative = false;  // FVCOM's spherical u, v are east and north
    source.depths_m = mesh->depths_m;
    char note[400];
    std::snprintf(note, sizeof note,
                  "%s: %zu nodes, %zu elements (median %.0f m), %zu sigma layers: u, v read from the element containing each "
                  "node of a %zu x %zu lattice of %.0f m, at %zu depths below the moving surface from h%s and siglay",
                  where.c_str(), mesh->nodes, mesh->elements, mesh->element_size_m, mesh->layers, ny, nx, spacing,
                  mesh->depths_m.size(), mesh->surface_variable.empty() ? " (no zeta: taken as 0)" : ", zeta");
    source.notes.push_back(note);
}

std::vector<double> fvcom_integer_times_utc_s(const NetcdfFile& file) {
    if (!file.has_variable("Itime") || !file.has_variable("Itime2")) return {};
    const std::string where = file.path() + ": Itime";
    const std::optional<std::string> units = file.text_attribute("Itime", "units");
    if (!units) throw InputError(where + " has no units; its epoch is unknown, refusing to guess");
    const CfTimeAxis axis(*units, file.text_attribute("Itime", "calendar").value_or(""), where);
    const std::vector<double> days = file.read_all("Itime"), milliseconds = file.read_all("Itime2");
    if (days.size() != milliseconds.size()) throw InputError(where + " and Itime2 differ in length");
    std::vector<double> times;
    for (std::size_t k = 0; k < days.size(); ++k) {
        if (!std::isfinite(days[k]) || !std::isfinite(milliseconds[k])) throw InputError(where + ": a missing value");
        times.push_back(axis.to_utc_seconds(days[k]) + milliseconds[k] / 1000.0);
        if (k > 0 && !(times[k] > times[k - 1])) throw InputError(where + "/Itime2: times are not strictly increasing at step " + std::to_string(k));
    }
    return times;
}

std::vector<double> read_fvcom_at_fixed_depth(const GriddedVariable& var, const FvcomMesh& mesh, std::size_t time_index,
                                              std::size_t level, const GridWindow& window) {
    const std::size_t layers = mesh.layers, elements = mesh.elements;
    std::lock_guard<std::mutex> lock(mesh.columns_mutex);
    FvcomMesh::Columns& columns = mesh.columns[var.name == mesh.u_variable ? 0 : 1];
    if (!columns.filled || columns.time_index != time_index) {
        const std::vector<double> values = read_scaled_slab(*var.file, var.name, {time_index, 0, 0}, {1, layers, elements});
        std::vector<double> zeta(mesh.nodes, 0.0);
        if (!mesh.surface_variable.empty()) {
            zeta = read_scaled_slab(*var.file, mesh.surface_variable, {time_index, 0}, {1, mesh.nodes});
        }
        columns.depths_m.assign(elements * layers, std::nan(""));
        columns.values_m_s.assign(elements * layers, std::nan(""));
        columns.bottom_m.assign(elements, std::nan(""));
        std::vector<std::size_t> order(layers);
        std::vector<double> sigma(layers);
        for (std::size_t e = 0; e < elements; ++e) {
            const std::int32_t* t = &mesh.triangles[3 * e];
            double h = 0.0, surface = 0.0;
            std::size_t with_surface = 0;
            bool dry = false;
            for (std::size_t c = 0; c < 3; ++c) {
                const double hn = mesh.seabed_m[static_cast<std::size_t>(t[c])];
                dry = dry || !std::isfinite(hn);
                h += hn / 3.0;
                const double zn = zeta[static_cast<std::size_t>(t[c])];
                if (std::isfinite(zn)) surface += zn, ++with_surface;
            }
            if (dry || !(h > 0.0)) continue;
            surface = with_surface ? surface / static_cast<double>(with_surface) : 0.0;
            for (std::size_t k = 0; k < layers; ++k) {
                if (!mesh.sigma_per_node) {
                    sigma[k] = mesh.sigma[k];
                    continue;
                }
                sigma[k] = 0.0;
                for (std::size_t c = 0; c < 3; ++c) sigma[k] += mesh.sigma[k * mesh.nodes + static_cast<std::size_t>(t[c])] / 3.0;
            }
            std::iota(order.begin(), order.end(), std::size_t{0});
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sigma[a] > sigma[b]; });
            columns.bottom_m[e] = h + surface;
            for (std::size_t r = 0; r < layers; ++r) {
                columns.depths_m[e * layers + r] = -sigma[order[r]] * (h + surface);
                columns.values_m_s[e * layers + r] = values[order[r] * elements + e] * var.to_si;
            }
        }
        columns.filled = true;
        columns.time_index = time_index;
    }
    const double depth = mesh.depths_m.at(level);
    std::vector<double> out(window.ny() * window.nx(), std::nan(""));
    for (std::size_t j = window.j0; j < window.j1; ++j) {
        for (std::size_t k = 0; k < window.nx(); ++k) {
            const std::int32_t e = mesh.element_at[j * var.grid.nx + window.column(k)];
            if (e < 0 || !std::isfinite(columns.bottom_m[static_cast<std::size_t>(e)])) continue;
            const std::size_t first = static_cast<std::size_t>(e) * layers;
            out[(j - window.j0) * window.nx() + k] = column_value_at_depth(&columns.depths_m[first], &columns.values_m_s[first], layers,
                                                                          columns.bottom_m[static_cast<std::size_t>(e)], depth);
        }
    }
    return out;
}

}  // namespace glidepath
