// Grid-relative currents on a projected grid without an angle variable: a
// polar stereographic grid (CF attributes or a PROJ string) whose nodes and
// rotation are known in closed form on a sphere, converted to east/north.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "glidepath/tile_format.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_grid_mapping.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/proj_transform.hpp"
#include "ingest/tile_builder.hpp"

using namespace glidepath;
using glidepath::test::NetcdfBuilder;
using glidepath::test::TemporaryFolder;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 6371000.0, kLon0 = -45.0, kLatTs = 70.0;
constexpr double kEast = 0.3, kNorth = 0.1;  // the current everywhere, m/s

// North polar stereographic on a sphere, true scale at kLatTs: the node's
// latitude and longitude, and the angle from east to grid x (-(lon - lon0)).
void closed_form(double x_m, double y_m, double& lat, double& lon, double& angle) {
    const double rho = std::hypot(x_m, y_m);
    lat = 90.0 - 2.0 * std::atan(rho / (kRadius * (1.0 + std::sin(kLatTs * kPi / 180.0)))) * 180.0 / kPi;
    const double dlon = std::atan2(x_m, -y_m);
    lon = kLon0 + dlon * 180.0 / kPi;
    angle = -dlon;
}

struct Layout {
    std::string mapping_attributes = "cf";  // "cf", "proj4", or "rotated" (not supported)
    bool with_lat_lon = false;              // 2-D auxiliary latitude/longitude too
    std::string grid_mapping = "crs";
};

// 21 x 21 nodes 10 km apart in km, grid-relative u/v of a uniform current.
void write_polar(const std::string& path, const Layout& layout) {
    NetcdfBuilder nc(path);
    const std::size_t n = 21;
    nc.dim("time", 2).dim("y", n).dim("x", n);
    nc.var("time", NC_DOUBLE, {"time"}, {0, 6}, {{"standard_name", "time"}, {"units", "hours since 2024-03-01 00:00:00"}});
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < n; ++i) xs.push_back(500.0 + 10.0 * static_cast<double>(i));
    for (std::size_t j = 0; j < n; ++j) ys.push_back(-1200.0 + 10.0 * static_cast<double>(j));
    nc.var("x", NC_DOUBLE, {"x"}, xs, {{"standard_name", "projection_x_coordinate"}, {"units", "km"}});
    nc.var("y", NC_DOUBLE, {"y"}, ys, {{"standard_name", "projection_y_coordinate"}, {"units", "km"}});
    if (layout.mapping_attributes == "cf") {
        nc.var("crs", NC_INT, {}, {}, {{"grid_mapping_name", "polar_stereographic"}},
               {{"straight_vertical_longitude_from_pole", kLon0}, {"latitude_of_projection_origin", 90.0},
                {"standard_parallel", kLatTs}, {"false_easting", 0.0}, {"false_northing", 0.0}, {"earth_radius", kRadius}});
    } else if (layout.mapping_attributes == "proj4") {
        nc.var("crs", NC_INT, {}, {}, {{"proj4", "+proj=stere +lat_0=90 +lon_0=-45 +lat_ts=70 +R=6371000 +units=m"}});
    } else {
        nc.var("crs", NC_INT, {}, {}, {{"grid_mapping_name", "rotated_latitude_longitude"}},
               {{"grid_north_pole_latitude", 40.0}, {"grid_north_pole_longitude", 170.0}});
    }
    std::vector<double> u, v, lat2(n * n), lon2(n * n);
    for (std::size_t t = 0; t < 2; ++t) {
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t i = 0; i < n; ++i) {
                double lat, lon, a;
                closed_form(1000.0 * xs[i], 1000.0 * ys[j], lat, lon, a);
                lat2[j * n + i] = lat, lon2[j * n + i] = lon;
                u.push_back(kEast * std::cos(a) + kNorth * std::sin(a));
                v.push_back(-kEast * std::sin(a) + kNorth * std::cos(a));
            }
        }
    }
    std::map<std::string, std::string> attributes = {{"units", "m s-1"}, {"grid_mapping", layout.grid_mapping}};
    if (layout.with_lat_lon) {
        nc.var("lat", NC_DOUBLE, {"y", "x"}, lat2, {{"units", "degrees_north"}, {"standard_name", "latitude"}});
        nc.var("lon", NC_DOUBLE, {"y", "x"}, lon2, {{"units", "degrees_east"}, {"standard_name", "longitude"}});
        attributes["coordinates"] = "lat lon";
    }
    attributes["standard_name"] = "sea_water_x_velocity";
    nc.var("u", NC_FLOAT, {"time", "y", "x"}, u, attributes);
    attributes["standard_name"] = "sea_water_y_velocity";
    nc.var("v", NC_FLOAT, {"time", "y", "x"}, v, attributes);
}

// The tile's plane components against those of (kEast, kNorth) at each cell.
double worst_in_tile(const ForecastSource& source, std::size_t& counted) {
    TileRequest request;
    request.spacing_m = 5000.0;
    request.keep_plane_values = true;
    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    const ProjTransverseMercator frame(content.projection_lat0_deg, content.projection_lon0_deg);
    double worst = 0.0;
    counted = 0;
    for (std::size_t y = 0; y < content.ny; ++y) {
        for (std::size_t x = 0; x < content.nx; ++x) {
            const std::size_t index = tile::sample_index(0, 0, y, x, 0, content.nx, content.ny, content.nz());
            if (std::isnan(report.plane_values_m_s[index])) continue;
            double lat, lon;
            frame.inverse(content.origin_x_m + x * content.spacing_m, content.origin_y_m + y * content.spacing_m, lat, lon);
            const EastNorthBasis b = frame.east_north_basis(lat, lon);
            const double px = kEast * b.east_x + kNorth * b.north_x, py = kEast * b.east_y + kNorth * b.north_y;
            worst = std::max(worst, std::hypot(report.plane_values_m_s[index] - px, report.plane_values_m_s[index + 1] - py));
            ++counted;
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("a polar stereographic grid_mapping places every node and rotates grid-relative currents to east/north") {
    for (const std::string attributes : {"cf", "proj4"}) {
        CAPTURE(attributes);
        const TemporaryFolder folder;
        Layout layout;
        layout.mapping_attributes = attributes;
        write_polar(folder.path("polar.nc"), layout);
        const ForecastSource source = open_forecast({folder.path("polar.nc")}, {});
        REQUIRE(source.u.grid.curvilinear);
        double worst_position = 0.0;
        for (std::size_t j = 0; j < source.u.grid.ny; ++j) {
            for (std::size_t i = 0; i < source.u.grid.nx; ++i) {
                double lat, lon, a;
                closed_form(1000.0 * (500.0 + 10.0 * i), 1000.0 * (-1200.0 + 10.0 * j), lat, lon, a);
                worst_position = std::max({worst_position, std::fabs(source.u.grid.lat_at(j, i) - lat),
                                           std::fabs(source.u.grid.lon_at(j, i) - lon)});
            }
        }
        CHECK(worst_position < 1e-9);
        REQUIRE(source.grid_relative);
        REQUIRE(source.angle.has_value());
        CHECK(source.angle->name.find("grid mapping 'crs'") != std::string::npos);
        // The rotation against the closed form, at every node.
        const std::vector<double> angle = source.angle->read_slab(0, 0, GridWindow{0, source.u.grid.ny, 0, source.u.grid.nx});
        double worst_angle = 0.0, largest = 0.0;
        for (std::size_t j = 0; j < source.u.grid.ny; ++j) {
            for (std::size_t i = 0; i < source.u.grid.nx; ++i) {
                double lat, lon, a;
                closed_form(1000.0 * (500.0 + 10.0 * i), 1000.0 * (-1200.0 + 10.0 * j), lat, lon, a);
                worst_angle = std::max(worst_angle, std::fabs(std::remainder(angle[j * source.u.grid.nx + i] - a, 2 * kPi)));
                largest = std::max(largest, std::fabs(a));
            }
        }
        CHECK(largest > 0.4);  // really rotated (about 27 degrees)
        CHECK(worst_angle < 1e-5);
        std::size_t counted = 0;
        const double worst = worst_in_tile(source, counted);
        MESSAGE(attributes << ": nodes within " << worst_position << " deg, rotation within " << worst_angle * 180 / kPi
                           << " deg of the closed form; " << counted << " tile cells within " << worst * 1000 << " mm/s");
        CHECK(counted > 100);
        CHECK(worst < 0.002);
    }
}

TEST_CASE("with 2-D lat/lon beside the grid_mapping, the mapping's rotation is used and agrees with the grid lines'") {
    const TemporaryFolder folder;
    Layout layout;
    layout.with_lat_lon = true;
    write_polar(folder.path("both.nc"), layout);
    const ForecastSource source = open_forecast({folder.path("both.nc")}, {});
    REQUIRE(source.angle.has_value());
    CHECK(source.u.grid.lat_variable == "lat");  // positions from the file's own lat/lon
    CHECK(source.angle->name.find("grid mapping 'crs'") != std::string::npos);
    const std::vector<double> by_mapping = source.angle->read_slab(0, 0, GridWindow{0, source.u.grid.ny, 0, source.u.grid.nx});
    const std::vector<double> by_lines = grid_x_angle_rad(source.u.grid);
    // The grid lines' centred differences inside, one-sided ones at the edges.
    double worst_inside = 0.0, worst_edge = 0.0;
    const std::size_t nx = source.u.grid.nx;
    for (std::size_t k = 0; k < by_lines.size(); ++k) {
        const double difference = std::fabs(std::remainder(by_mapping[k] - by_lines[k], 2 * kPi));
        const bool edge = k % nx == 0 || k % nx == nx - 1;
        (edge ? worst_edge : worst_inside) = std::max(edge ? worst_edge : worst_inside, difference);
    }
    MESSAGE("rotation by the mapping and by the grid lines agree within " << worst_inside * 180 / kPi << " deg inside, "
            << worst_edge * 180 / kPi << " deg at the edges");
    CHECK(worst_inside < 0.02 * kPi / 180);
    CHECK(worst_edge < 0.01 * kPi / 180);
}

TEST_CASE("a grid_mapping that cannot place the grid is refused, naming it") {
    const TemporaryFolder folder;
    Layout rotated;
    rotated.mapping_attributes = "rotated";
    write_polar(folder.path("rotated.nc"), rotated);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("rotated.nc")}, {}),
                         doctest::Contains("grid_mapping_name 'rotated_latitude_longitude' is not supported"), InputError);
    Layout missing;
    missing.grid_mapping = "polar_crs";
    write_polar(folder.path("missing.nc"), missing);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("missing.nc")}, {}),
                         doctest::Contains("its grid_mapping 'polar_crs' is not a variable of the file"), InputError);
    Layout none;
    none.grid_mapping = "";
    write_polar(folder.path("none.nc"), none);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("none.nc")}, {}),
                         doctest::Contains("its axes are projection coordinates but it names no grid_mapping"), InputError);
}
