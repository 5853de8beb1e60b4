// FVCOM meshes: a small triangular mesh whose element velocities are a known
// function of the element and of depth, read on the converter's lattice and
// checked against the element found here by brute force and the depth of
// each sigma layer worked out here; and the refusals.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/fvcom_mesh.hpp"
#include "ingest/tile_builder.hpp"

using namespace glidepath;
using glidepath::test::NetcdfBuilder;
using glidepath::test::TemporaryFolder;

namespace {

constexpr std::size_t kNx = 7, kNy = 6, kLayers = 8, kSteps = 2;

struct Mesh {
    std::vector<double> lon, lat, h;
    std::vector<int> triangles;  // 3 per element, from 0
};

double node_lon(std::size_t i) { return -70.0 + 0.02 * static_cast<double>(i); }
double node_lat(std::size_t j) { return 42.0 + 0.015 * static_cast<double>(j); }
double surface(std::size_t t, std::size_t n) { return 0.3 * std::sin(0.9 * static_cast<double>(n) + 1.1 * static_cast<double>(t)); }
double sigma(std::size_t k) { return -(static_cast<double>(k) + 0.5) / kLayers; }
double u_of(std::size_t e, double depth) { return 0.05 * static_cast<double>(e % 7) + 0.002 * depth; }
double v_of(std::size_t e, double depth) { return -0.03 * static_cast<double>(e % 5) - 0.001 * depth; }

// Squares of nodes split in two, except the north-east corner square (land).
Mesh make_mesh() {
    Mesh m;
    for (std::size_t j = 0; j < kNy; ++j) {
        for (std::size_t i = 0; i < kNx; ++i) {
            m.lon.push_back(node_lon(i));
            m.lat.push_back(node_lat(j));
            m.h.push_back(30.0 + 10.0 * static_cast<double>(i));
        }
    }
    for (std::size_t j = 0; j + 1 < kNy; ++j) {
        for (std::size_t i = 0; i + 1 < kNx; ++i) {
            if (i + 2 == kNx && j + 2 == kNy) continue;
            const int a = static_cast<int>(j * kNx + i), b = a + 1, c = a + static_cast<int>(kNx), d = c + 1;
            m.triangles.insert(m.triangles.end(), {a, b, d, a, d, c});
        }
    }
    return m;
}

// The element's water column: mean h and zeta of its nodes.
double column_m(const Mesh& m, std::size_t e, std::size_t t) {
    double h = 0.0, z = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
        h += m.h[static_cast<std::size_t>(m.triangles[3 * e + c])] / 3.0;
        z += surface(t, static_cast<std::size_t>(m.triangles[3 * e + c])) / 3.0;
    }
    return h + z;
}

void write_fvcom(const std::string& path, const Mesh& m, bool with_h = true) {
    NetcdfBuilder nc(path);
    const std::size_t nodes = m.lon.size(), elements = m.triangles.size() / 3;
    nc.dim("time", kSteps).dim("node", nodes).dim("nele", elements).dim("siglay", kLayers).dim("three", 3);
    // The float time as FVCOM writes it, here 86 s off; Itime/Itime2 exact.
    nc.var("time", NC_FLOAT, {"time"}, {60310.0, 60310.126}, {{"units", "days since 1858-11-17 00:00:00"}, {"time_zone", "UTC"}});
    nc.var("Itime", NC_INT, {"time"}, {60310, 60310}, {{"units", "days since 1858-11-17 00:00:00"}, {"time_zone", "UTC"}});
    nc.var("Itime2", NC_INT, {"time"}, {0, 10800000}, {{"units", "msec since 00:00:00"}, {"time_zone", "UTC"}});
    nc.var("lon", NC_FLOAT, {"node"}, m.lon, {{"units", "degrees_east"}});
    nc.var("lat", NC_FLOAT, {"node"}, m.lat, {{"units", "degrees_north"}});
    std::vector<double> lonc, latc, nv(3 * elements);
    for (std::size_t e = 0; e < elements; ++e) {
        double x = 0.0, y = 0.0;
        for (std::size_t c = 0; c < 3; ++c) {
            x += m.lon[static_cast<std::size_t>(m.triangles[3 * e + c])] / 3.0;
            y += m.lat[static_cast<std::size_t>(m.triangles[3 * e + c])] / 3.0;
            nv[c * elements + e] = m.triangles[3 * e + c] + 1;  // (three, nele), from 1
        }
        lonc.push_back(x), latc.push_back(y);
    }
    nc.var("lonc", NC_FLOAT, {"nele"}, lonc, {{"units", "degrees_east"}});
    nc.var("latc", NC_FLOAT, {"nele"}, latc, {{"units", "degrees_north"}});
    nc.var("nv", NC_INT, {"three", "nele"}, nv);
    if (with_h) nc.var("h", NC_FLOAT, {"node"}, m.h, {{"units", "meters"}});
    std::vector<double> sig, zeta, u, v;
    for (std::size_t k = 0; k < kLayers; ++k) {
        for (std::size_t n = 0; n < nodes; ++n) sig.push_back(sigma(k));
    }
    nc.var("siglay", NC_FLOAT, {"siglay", "node"}, sig, {{"positive", "up"}, {"standard_name", "ocean_sigma/general_coordinate"}});
    for (std::size_t t = 0; t < kSteps; ++t) {
        for (std::size_t n = 0; n < nodes; ++n) zeta.push_back(surface(t, n));
        for (std::size_t k = 0; k < kLayers; ++k) {
            for (std::size_t e = 0; e < elements; ++e) {
                const double depth = -sigma(k) * column_m(m, e, t);
                u.push_back(u_of(e, depth));
                v.push_back(v_of(e, depth));
            }
        }
    }
    nc.var("zeta", NC_FLOAT, {"time", "node"}, zeta, {{"units", "meters"}});
    nc.var("u", NC_FLOAT, {"time", "siglay", "nele"}, u, {{"units", "meters s-1"}, {"long_name", "Eastward Water Velocity"}});
    nc.var("v", NC_FLOAT, {"time", "siglay", "nele"}, v, {{"units", "meters s-1"}, {"long_name", "Northward Water Velocity"}});
}

// The lowest-numbered element holding (lon, lat), or -1; `margin` is the
// least distance (degrees, scaled) to any of its edges.
int element_of(const Mesh& m, double lon, double lat, double& margin) {
    const double c = std::cos(42.04 * 3.14159265358979 / 180.0);
    for (std::size_t e = 0; e < m.triangles.size() / 3; ++e) {
        double px[3], py[3];
        for (std::size_t k = 0; k < 3; ++k) {
            px[k] = m.lon[static_cast<std::size_t>(m.triangles[3 * e + k])] * c;
            py[k] = m.lat[static_cast<std::size_t>(m.triangles[3 * e + k])];
        }
        bool inside = true;
        margin = 1e9;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t n = (k + 1) % 3;
            const double ex = px[n] - px[k], ey = py[n] - py[k];
            const double side = (ex * (lat - py[k]) - ey * (lon * c - px[k])) / std::hypot(ex, ey);
            inside = inside && side >= -1e-12;
            margin = std::min(margin, std::fabs(side));
        }
        if (inside) return static_cast<int>(e);
    }
    margin = 1e9;
    return -1;
}

}  // namespace

TEST_CASE("an FVCOM mesh is read on a lattice from the element holding each node, at fixed depths below the moving surface") {
    const TemporaryFolder folder;
    const Mesh mesh = make_mesh();
    write_fvcom(folder.path("fvcom.nc"), mesh);
    const ForecastSource source = open_forecast({folder.path("fvcom.nc")}, {});
    REQUIRE(source.u.fvcom.get() != nullptr);
    CHECK_FALSE(source.grid_relative);
    REQUIRE(source.times_utc_s.size() == 2);
    CHECK(source.times_utc_s[0] == doctest::Approx(1704067200.0));  // MJD 60310 = 2024-01-01
    CHECK(source.times_utc_s[1] - source.times_utc_s[0] == 10800.0);  // from Itime2, not the float time
    CHECK(source.depths_m.back() == 100.0);  // the first standard depth below the deepest h (90 m + 0.3)
    const HorizontalGrid& grid = source.u.grid;
    const GridWindow all{0, grid.ny, 0, grid.nx};
    std::size_t checked = 0, land = 0, seabed = 0;
    double worst = 0.0;
    for (std::size_t t = 0; t < kSteps; ++t) {
        for (std::size_t z = 0; z < source.depths_m.size(); ++z) {
            const std::vector<double> u = source.u.read_slab(t, z, all), v = source.v.read_slab(t, z, all);
            for (std::size_t j = 0; j < grid.ny; ++j) {
                for (std::size_t i = 0; i < grid.nx; ++i) {
                    double margin = 0.0;
                    const int e = element_of(mesh, grid.lon_deg[i], grid.lat_deg[j], margin);
                    const std::size_t p = j * grid.nx + i;
                    if (e < 0) {
                        CHECK(std::isnan(u[p]));
                        ++land;
                        continue;
                    }
                    if (margin < 1e-7) continue;  // on an edge: either element is right
                    const double column = column_m(mesh, static_cast<std::size_t>(e), t);
                    const double d = source.depths_m[z];
                    if (d > column) {
                        CHECK(std::isnan(u[p]));
                        ++seabed;
                        continue;
                    }
                    const double at = std::clamp(d, -sigma(0) * column, -sigma(kLayers - 1) * column);
                    REQUIRE(std::isfinite(u[p]));
                    worst = std::max({worst, std::fabs(u[p] - u_of(static_cast<std::size_t>(e), at)),
                                      std::fabs(v[p] - v_of(static_cast<std::size_t>(e), at))});
                    ++checked;
                }
            }
        }
    }
    MESSAGE("lattice " << grid.ny << " x " << grid.nx << ": " << checked << " values within " << worst * 1000 << " mm/s; " << land
                       << " outside the mesh, " << seabed << " below the seabed");
    CHECK(checked > 1000);
    CHECK(land > 10);
    CHECK(seabed > 10);
    CHECK(worst < 1e-6);  // float storage
    // Through to a tile.
    TileRequest request;
    request.spacing_m = 500.0;
    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    CHECK(report.water_cells > 50);
    CHECK(report.max_speed_m_s < 1.0);
    CHECK(content.depths_m.front() == 0.0f);
}

TEST_CASE("FVCOM files that cannot be converted are refused, naming what is missing") {
    const TemporaryFolder folder;
    const Mesh mesh = make_mesh();
    write_fvcom(folder.path("no_h.nc"), mesh, false);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("no_h.nc")}, {}), doctest::Contains("no seabed depth ('h') at the nodes"),
                         InputError);
    write_fvcom(folder.path("a.nc"), mesh);
    write_fvcom(folder.path("b.nc"), mesh);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("a.nc"), folder.path("b.nc")}, {}),
                         doctest::Contains("converted from one file, not aggregated from several"), InputError);
}
