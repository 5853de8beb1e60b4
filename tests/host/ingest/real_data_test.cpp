// Every real ocean-model file in ../shared/data either converts, with values
// checked against the netCDF at sample points, or is refused with its own
// message. Values are checked with nearest-node resampling against an
// independent brute-force nearest-node search written here.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "onboard/tile_test_support.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_time.hpp"
#include "fixture_paths.hpp"
#include "ingest/forecast_source.hpp"
#include "common/input_error.hpp"
#include "ingest/netcdf_file.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"
#include "glidepath/units.hpp"

using namespace glidepath;

namespace {

std::string data(const std::string& relative) {
    const std::string path = test::shared_data_dir() + "/" + relative;
    REQUIRE_MESSAGE(std::filesystem::exists(path), "missing shared data file " << path
                                                       << " (CI always has ../shared/data)");
    return path;
}

// Coordinates of one variable's nodes, read straight from named variables.
struct Nodes {
    std::vector<double> lon, lat;  // per node (1-D axes expanded), row-major
    std::size_t ny = 0, nx = 0;
};

Nodes read_nodes(const NetcdfFile& file, const std::string& lon_name, const std::string& lat_name) {
    Nodes nodes;
    const std::vector<double> lon = file.read_all(lon_name), lat = file.read_all(lat_name);
    const auto lon_scale = file.numeric_attribute(lon_name, "scale_factor");
    REQUIRE_FALSE(lon_scale.has_value());  // the files checked here store plain degrees
    if (file.dimensions(lon_name).size() == 1) {
        nodes.ny = lat.size();
        nodes.nx = lon.size();
        for (std::size_t j = 0; j < nodes.ny; ++j) {
            for (std::size_t i = 0; i < nodes.nx; ++i) {
                nodes.lon.push_back(lon[i]);
                nodes.lat.push_back(lat[j]);
            }
        }
    } else {
        const auto dims = file.dimensions(lon_name);
        nodes.ny = dims[0].length;
        nodes.nx = dims[1].length;
        nodes.lon = lon;
        nodes.lat = lat;
    }
    return nodes;
}

double wrap180(double degrees) {
    double d = std::fmod(degrees + 180.0, 360.0);
    if (d < 0) d += 360.0;
    return d - 180.0;
}

// Nearest node by brute force in local metres; nullopt when the second
// nearest is almost as near (the resampler may then round either way).
std::optional<std::size_t> nearest_node(const Nodes& nodes, double lat, double lon) {
    double best = 1e300, second = 1e300;
    std::size_t best_index = 0;
    const double coslat = std::cos(lat * kDegToRad);
    for (std::size_t k = 0; k < nodes.lon.size(); ++k) {
        const double dx = wrap180(nodes.lon[k] - lon) * coslat, dy = nodes.lat[k] - lat;
        const double d = std::hypot(dx, dy);
        if (d < best) {
            second = best;
            best = d;
            best_index = k;
        } else if (d < second) {
            second = d;
        }
    }
    if (nodes.lon.size() > 1 && second < 1.3 * best) return std::nullopt;
    return best_index;
}

// Physical value of var at [time, depth?, j, i], NaN where fill or masked.
double source_value(const NetcdfFile& file, const std::string& var, std::size_t t, std::size_t z, std::size_t j,
                    std::size_t i, bool has_depth, bool has_time = true) {
    std::vector<std::size_t> start, count;
    if (has_time) start.push_back(t);
    if (has_depth) start.push_back(z);
    start.push_back(j);
    start.push_back(i);
    count.assign(start.size(), 1);
    const double raw = file.read(var, start, count)[0];
    for (const char* fill_name : {"_FillValue", "missing_value"}) {
        if (const auto fill = file.numeric_attribute(var, fill_name); fill && raw == (*fill)[0]) return std::nan("");
    }
    if (std::isnan(raw)) return raw;
    const double scale = file.numeric_attribute(var, "scale_factor").value_or(std::vector<double>{1.0})[0];
    const double offset = file.numeric_attribute(var, "add_offset").value_or(std::vector<double>{0.0})[0];
    return raw * scale + offset;
}

struct Component {
    const NetcdfFile* file;
    std::string var;
    Nodes nodes;
};

struct Spec {
    Component u, v;
    std::optional<Component> angle;  // radians, rho grid
    bool has_depth = true;
    double extra_tolerance_m_s = 0.0;
};

// Builds a nearest-resampled tile and compares `samples` random water cells
// with the nearest source nodes. Returns the worst error and, for rotated
// grids, the worst error had the rotation been skipped.
std::pair<double, double> check_tile(const ForecastSource& source, const Spec& spec, TileRequest request,
                                     std::size_t samples) {
    request.method = ResampleMethod::nearest;
    TileBuildReport report;
    const LoadedTile loaded = load_tile_bytes(encode_tile(build_tile(source, request, report)), "real-data tile");
    const tile::Tile& t = loaded.tile;
    const tile::TileHeader& h = t.header;
    const TransverseMercator tm = test::projection_of(h);
    std::mt19937 random(7);
    double worst = 0.0, worst_unrotated = 0.0;
    std::size_t checked = 0;
    for (std::size_t attempt = 0; attempt < 200 * samples && checked < samples; ++attempt) {
        const std::size_t x = random() % h.nx, y = random() % h.ny;
        const std::size_t levels = t.valid_levels[y * h.nx + x];
        if (levels == 0) continue;
        const std::size_t z = random() % levels, ts = random() % h.nt;
        const GeoPoint where = tm.inverse(PlanePoint{h.origin_x_m + x * h.spacing_m, h.origin_y_m + y * h.spacing_m});
        const auto ku = nearest_node(spec.u.nodes, where.lat_deg, where.lon_deg);
        const auto kv = nearest_node(spec.v.nodes, where.lat_deg, where.lon_deg);
        if (!ku || !kv) continue;
        double east = source_value(*spec.u.file, spec.u.var, ts, z, *ku / spec.u.nodes.nx, *ku % spec.u.nodes.nx, spec.has_depth) *
                      source.u.to_si;
        double north = source_value(*spec.v.file, spec.v.var, ts, z, *kv / spec.v.nodes.nx, *kv % spec.v.nodes.nx, spec.has_depth) *
                       source.v.to_si;
        REQUIRE_MESSAGE(!std::isnan(east), "tile has data where the nearest source node is fill");
        REQUIRE(!std::isnan(north));
        double unrotated_x, unrotated_y;
        test::east_north_to_plane(tm, where, east, north, unrotated_x, unrotated_y);
        if (spec.angle) {
            const auto ka = nearest_node(spec.angle->nodes, where.lat_deg, where.lon_deg);
            if (!ka) continue;
            const double a = source_value(*spec.angle->file, spec.angle->var, 0, 0, *ka / spec.angle->nodes.nx,
                                          *ka % spec.angle->nodes.nx, false, false);
            const double grid_x = east, grid_y = north;
            east = grid_x * std::cos(a) - grid_y * std::sin(a);
            north = grid_x * std::sin(a) + grid_y * std::cos(a);
        }
        double px, py;
        test::east_north_to_plane(tm, where, east, north, px, py);
        const double su = t.samples[tile::sample_index(ts, z, y, x, 0, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
        const double sv = t.samples[tile::sample_index(ts, z, y, x, 1, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
        worst = std::max({worst, std::fabs(su - px), std::fabs(sv - py)});
        worst_unrotated = std::max({worst_unrotated, std::fabs(su - unrotated_x), std::fabs(sv - unrotated_y)});
        ++checked;
    }
    CHECK(checked == samples);
    CHECK(worst <= 0.5 * h.velocity_step_m_s + spec.extra_tolerance_m_s + 1e-6);
    return {worst, worst_unrotated};
}

}  // namespace

TEST_CASE("Copernicus GLO12 (uo/vo, scalar depth, NaN land, int64 days) converts on the Labrador shelf" * doctest::test_suite("shared_data")) {
    const ForecastSource source = open_forecast({data("cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc")}, {});
    CHECK(source.u.name == "uo");
    CHECK(source.depths_m.size() == 1);
    CHECK(source.depths_m[0] == doctest::Approx(0.494).epsilon(1e-3));
    CHECK(source.times_utc_s[0] == 1704067200.0);
    const Spec spec{{source.u.file, "uo", read_nodes(*source.u.file, "longitude", "latitude")},
                    {source.v.file, "vo", read_nodes(*source.v.file, "longitude", "latitude")}, std::nullopt, false};
    TileRequest request;
    request.region = GeoBox{52.0, -58.0, 54.7, -53.5};  // about 300 x 300 km
    check_tile(source, spec, request, 60);
}

TEST_CASE("RTOFS (water_u/water_v without units attributes, 1.27e30 fill, 3-hourly) converts" * doctest::test_suite("shared_data")) {
    const ForecastSource source = open_forecast({data("rtofs/wa_RTOFS_global.nc")}, {});
    CHECK(source.u.name == "water_u");
    CHECK(source.times_utc_s.size() == 64);
    CHECK(source.times_utc_s[1] - source.times_utc_s[0] == 10800.0);
    const Spec spec{{source.u.file, "water_u", read_nodes(*source.u.file, "lon", "lat")},
                    {source.v.file, "water_v", read_nodes(*source.v.file, "lon", "lat")}, std::nullopt, false};
    check_tile(source, spec, TileRequest{}, 60);
}

TEST_CASE("ACCESS-OM2 (u and v in two files, noleap, longitudes near -247) converts" * doctest::test_suite("shared_data")) {
    const ForecastSource source =
        open_forecast({data("access-om2/access-om2-01_u.nc"), data("access-om2/access-om2-01_v.nc")}, {});
    CHECK(source.u.file != source.v.file);
    CHECK_FALSE(source.grid_relative);  // x/y velocities on a regular lon/lat grid are east/north
    CHECK(source.times_utc_s[0] == static_cast<double>(parse_iso8601_utc("1950-01-01T12:00:00Z", "expected")));
    const Spec spec{{source.u.file, "u", read_nodes(*source.u.file, "xu_ocean", "yu_ocean")},
                    {source.v.file, "v", read_nodes(*source.v.file, "xu_ocean", "yu_ocean")}, std::nullopt, true};
    TileRequest request;
    request.spacing_m = 1000.0;
    check_tile(source, spec, request, 40);
    TileBuildReport report;
    const TileContent content = build_tile(source, TileRequest{}, report);
    CHECK(content.projection_lon0_deg == doctest::Approx(113.1).epsilon(1e-3));  // -246.9 wrapped
}

TEST_CASE("a single-point profile (50 levels, 6-hourly, 1x1 grid) converts to a one-cell tile" * doctest::test_suite("shared_data")) {
    const ForecastSource source = open_forecast({data("cmems-profile/ship_uv.nc")}, {});
    CHECK(source.depths_m.size() == 50);
    TileRequest request;
    request.depth_max_m = 5000.0;
    TileBuildReport report;
    const LoadedTile loaded = load_tile_bytes(encode_tile(build_tile(source, request, report)), "profile");
    const tile::TileHeader& h = loaded.tile.header;
    CHECK(h.nx == 1);
    CHECK(h.ny == 1);
    CHECK(h.nt == 5);
    REQUIRE(loaded.tile.valid_levels[0] > 30);
    double worst = 0.0;
    for (std::size_t t = 0; t < h.nt; ++t) {
        for (std::size_t z = 0; z < loaded.tile.valid_levels[0]; ++z) {
            const double u = source_value(*source.u.file, "uo", t, z, 0, 0, true);
            const double v = source_value(*source.v.file, "vo", t, z, 0, 0, true);
            worst = std::max(worst, std::fabs(loaded.tile.samples[tile::sample_index(t, z, 0, 0, 0, 1, 1, h.nz)] * h.velocity_step_m_s - u));
            worst = std::max(worst, std::fabs(loaded.tile.samples[tile::sample_index(t, z, 0, 0, 1, 1, 1, h.nz)] * h.velocity_step_m_s - v));
        }
    }
    CHECK(worst <= 0.5 * h.velocity_step_m_s + 1e-6);
}

TEST_CASE("NAVO PCTides (longitudes 0-360, meter/sec, no _FillValue, hourly reversing flow) converts" * doctest::test_suite("shared_data")) {
    const ForecastSource source = open_forecast({data("pctides/pctides-Ches_basin.nc")}, {});
    CHECK(source.times_utc_s.size() == 49);
    const Spec spec{{source.u.file, "water_u", read_nodes(*source.u.file, "lon", "lat")},
                    {source.v.file, "water_v", read_nodes(*source.v.file, "lon", "lat")}, std::nullopt, true};
    TileRequest request;
    request.region = GeoBox{36.5, -76.5, 38.5, -74.5};
    check_tile(source, spec, request, 60);
}

TEST_CASE("ROMS DOPPIO (sigma levels without their stretching variables) is refused, naming what is missing" * doctest::test_suite("shared_data")) {
    CHECK_THROWS_WITH_AS(open_forecast({data("doppio/ROMS3D_00_DOPPIO.nc")}, {}),
                         doctest::Contains("'s_rho' is a parametric (ocean_s_coordinate_g2) coordinate"), InputError);
    CHECK_THROWS_WITH_AS(open_forecast({data("doppio/ROMS3D_00_DOPPIO.nc")}, {}), doctest::Contains("Cs_r hc"), InputError);
}

TEST_CASE("WCOFS (ROMS C-grid, 2-D lat/lon, masks) is rotated from grid to east/north by its angle" * doctest::test_suite("shared_data")) {
    const ForecastSource source = open_forecast({data("wcofs/WCOFS_subset.nc")}, {});
    REQUIRE(source.grid_relative);
    REQUIRE(source.angle.has_value());
    CHECK(source.angle->name == "angle");
    CHECK(source.u.mask_variable == "mask_u");
    const Spec spec{{source.u.file, "u_sur", read_nodes(*source.u.file, "lon_u", "lat_u")},
                    {source.v.file, "v_sur", read_nodes(*source.v.file, "lon_v", "lat_v")},
                    Component{source.u.file, "angle", read_nodes(*source.u.file, "lon_rho", "lat_rho")},
                    false,
                    // The resampler interpolates the angle bilinearly, the
                    // check takes the nearest node's: the angle changes by
                    // about 5e-4 rad per cell, under 1 mm/s at 1 m/s.
                    0.001};
    TileRequest request;
    request.spacing_m = 1500.0;
    const auto [worst, worst_unrotated] = check_tile(source, spec, request, 60);
    MESSAGE("WCOFS worst error " << worst * 1000 << " mm/s; without the rotation it would be " << worst_unrotated * 1000
                                 << " mm/s");
    CHECK(worst_unrotated > 20 * (worst + 0.001));
}

TEST_CASE("a grid's rotation derived from its 2-D lon/lat agrees with WCOFS's own angle" * doctest::test_suite("shared_data")) {
    const NetcdfFile file(data("wcofs/WCOFS_subset.nc"));
    HorizontalGrid rho;
    rho.curvilinear = true;
    const std::vector<NetcdfDimension> dims = file.dimensions("lon_rho");
    rho.ny = dims[0].length, rho.nx = dims[1].length;
    rho.lon_deg = read_scaled(file, "lon_rho");
    rho.lat_deg = read_scaled(file, "lat_rho");
    const std::vector<double> derived = grid_x_angle_rad(rho);
    const std::vector<double> angle = read_scaled(file, "angle");
    REQUIRE(derived.size() == angle.size());
    double worst = 0.0, typical = 0.0;
    for (std::size_t k = 0; k < angle.size(); ++k) {
        worst = std::max(worst, std::fabs(std::remainder(derived[k] - angle[k], 2 * 3.14159265358979)));
        typical = std::max(typical, std::fabs(angle[k]));
    }
    MESSAGE("WCOFS angle up to " << typical * 57.2958 << " deg; derived from lon_rho/lat_rho within " << worst * 57.2958 << " deg");
    CHECK(typical > 0.1);           // a grid that is really rotated (the check means something)
    CHECK(worst < 0.01 * 0.0174533);  // within a hundredth of a degree
}

TEST_CASE("ROMS Nordic-4km: 35 s-levels read at fixed depths, each column's depth mean close to the model's own ubar/vbar" * doctest::test_suite("shared_data")) {
    const std::vector<std::string> days = {data("roms-nordic/Nordic_subset_day1.nc"), data("roms-nordic/Nordic_subset_day2.nc"),
                                           data("roms-nordic/Nordic_subset_day3.nc")};
    const ForecastSource source = open_forecast(days, {});
    REQUIRE(source.times_utc_s.size() == 3);
    REQUIRE(source.grid_relative);
    CHECK(source.angle->name == "angle");
    CHECK(source.depths_m.front() == 0.0);
    const NetcdfFile& file = *source.u.time_parts.at(0).file;
    const std::vector<double> h = read_scaled(file, "h");
    const std::size_t rho_ny = file.dimensions("h")[0].length, rho_nx = file.dimensions("h")[1].length;
    for (const bool is_u : {true, false}) {
        const GriddedVariable& var = is_u ? source.u : source.v;
        const GridWindow window{0, var.grid.ny, 0, var.grid.nx};
        std::vector<std::vector<double>> slabs;
        for (std::size_t z = 0; z < source.depths_m.size(); ++z) slabs.push_back(var.read_slab(0, z, window));
        const std::vector<double> barotropic = read_scaled(file, is_u ? "ubar" : "vbar");
        const std::vector<double> zeta = read_scaled(file, "zeta");
        const std::vector<double> top = read_scaled(file, is_u ? "u" : "v");  // (time, s_rho, eta, xi), surface level last
        const std::size_t points = var.grid.ny * var.grid.nx, levels = 35;
        double worst = 0.0, sum_squares = 0.0, worst_top = 0.0, strongest = 0.0;
        std::size_t columns = 0;
        for (std::size_t j = 0; j < var.grid.ny; ++j) {
            for (std::size_t i = 0; i < var.grid.nx; ++i) {
                const std::size_t p = j * var.grid.nx + i;
                if (std::isnan(slabs[0][p])) continue;
                // The surface value is the top s-level's, read straight from the file.
                worst_top = std::max(worst_top, std::fabs(slabs[0][p] - top[(levels - 1) * points + p]));
                // Seabed below the moving surface: the mean of the two RHO neighbours (or the one inside).
                const std::size_t a = j * rho_nx + i, b = is_u ? (i + 1 < rho_nx ? a + 1 : a) : (j + 1 < rho_ny ? a + rho_nx : a);
                const double seabed = 0.5 * (h[a] + h[b]) + 0.5 * (zeta[a] + zeta[b]);
                // Trapezoids over the fixed depths, the deepest value held to the seabed.
                double integral = 0.0, last_depth = 0.0, last_value = slabs[0][p];
                for (std::size_t z = 1; z < source.depths_m.size() && !std::isnan(slabs[z][p]); ++z) {
                    integral += 0.5 * (last_value + slabs[z][p]) * (source.depths_m[z] - last_depth);
                    last_depth = source.depths_m[z], last_value = slabs[z][p];
                }
                integral += last_value * (seabed - last_depth);
                const double error = integral / seabed - barotropic[p];
                worst = std::max(worst, std::fabs(error));
                sum_squares += error * error;
                strongest = std::max(strongest, std::fabs(barotropic[p]));
                ++columns;
            }
        }
        const double rms = std::sqrt(sum_squares / static_cast<double>(columns));
        MESSAGE((is_u ? "u" : "v") << ": " << columns << " columns; depth mean against " << (is_u ? "ubar" : "vbar") << " (up to "
                                   << strongest * 1000 << " mm/s): rms " << rms * 1000 << " mm/s, worst " << worst * 1000
                                   << " mm/s; surface against the top s-level within " << worst_top * 1000 << " mm/s");
        CHECK(columns > 400);
        CHECK(worst_top < 1e-6);
        // The fixed depths sample thin surface and bottom layers (the top
        // s-level lies 1-3 m down) coarsely: a few mm/s in the mean.
        CHECK(rms < 0.004);
        CHECK(worst < 0.03);
    }
    // Spot values worked out by hand from ncdump's numbers of day 1 (the
    // g2 formula, h and zeta averaged to the u point, linear between s-levels).
    struct Spot {
        std::size_t j, i;
        double u_at_0, u_at_20, u_at_50, u_at_100;
    };
    const GridWindow all{0, source.u.grid.ny, 0, source.u.grid.nx};
    const auto level_of = [&](double depth) {
        const auto found = std::find(source.depths_m.begin(), source.depths_m.end(), depth);
        REQUIRE(found != source.depths_m.end());
        return static_cast<std::size_t>(found - source.depths_m.begin());
    };
    for (const Spot& spot : {Spot{10, 10, 0.00680, 0.00739, 0.00161, -0.01818}, Spot{15, 8, 0.01788, 0.02206, 0.02602, 0.03172}}) {
        const std::size_t p = spot.j * source.u.grid.nx + spot.i;
        CHECK(std::fabs(source.u.read_slab(0, level_of(0), all)[p] - spot.u_at_0) < 1e-5);
        CHECK(std::fabs(source.u.read_slab(0, level_of(20), all)[p] - spot.u_at_20) < 1e-5);
        CHECK(std::fabs(source.u.read_slab(0, level_of(50), all)[p] - spot.u_at_50) < 1e-5);
        CHECK(std::fabs(source.u.read_slab(0, level_of(100), all)[p] - spot.u_at_100) < 1e-5);
    }
    // And through to a tile: the coverage, levels to the seabed, water where the model has it.
    TileRequest request;
    request.spacing_m = 4000.0;
    request.depth_max_m = 200.0;
    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    CHECK(content.depths_m.back() == 200.0f);
    CHECK(report.water_cells > 200);
    CHECK(report.max_speed_m_s > 0.2);
    CHECK(report.max_speed_m_s < 2.0);
}
