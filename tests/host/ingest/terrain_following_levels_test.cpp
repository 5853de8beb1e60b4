// ROMS-style terrain-following levels: the level heights against the CF
// formulas worked by hand, columns interpolated to fixed depths on a small
// ROMS-shaped file whose currents are a known function of depth, staggered
// u/v placed from the RHO grid, and the refusals.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/roms_staggered_grid.hpp"
#include "ingest/terrain_following_levels.hpp"

using namespace glidepath;
using glidepath::test::NetcdfBuilder;
using glidepath::test::TemporaryFolder;

namespace {

// A ROMS-shaped file: RHO grid ny x nx, u on (eta_u, xi_u = nx - 1), v on
// (eta_v = ny - 1, xi_v), s_rho levels, h rising eastwards, zeta varying in
// space and time. Each velocity is 0.1 + 0.002 x its depth below the moving
// surface (u) or -0.05 - 0.001 x it (v), worked out here from the CF formula,
// so that reading it at a fixed depth d must give 0.1 + 0.002 d.
struct RomsLayout {
    std::size_t ny = 5, nx = 6, levels = 12, times = 2;
    int vtransform = 2;
    std::string standard_name = "ocean_s_coordinate_g2";
    std::string formula = "s: s_rho C: Cs_r eta: zeta depth: h depth_c: hc";
    double hc = 20.0;
    bool zero_lon_u = false;
    bool swap_u_mask = false;  // a u mask that contradicts the stagger
};

double seabed_at(std::size_t j, std::size_t i) { return 40.0 + 30.0 * static_cast<double>(i) + 5.0 * static_cast<double>(j); }
double surface_at(std::size_t t, std::size_t j, std::size_t i) { return 0.4 * std::sin(0.7 * static_cast<double>(i + 2 * j) + 1.3 * static_cast<double>(t)); }
double s_of(std::size_t k, std::size_t n) { return -1.0 + (static_cast<double>(k) + 0.5) / static_cast<double>(n); }
double c_of(double s) { return -std::pow(-s, 1.6); }  // a stretching curve, 0 at the surface, -1 at the seabed

// Depth below the moving surface of level k (CF ocean_s_coordinate_g1/g2).
double depth_below_surface(int vtransform, double hc, double s, double c, double h, double zeta) {
    double z;
    if (vtransform == 1) {
        const double s0 = hc * s + (h - hc) * c;
        z = s0 + zeta * (1.0 + s0 / h);
    } else {
        const double s0 = (hc * s + h * c) / (hc + h);
        z = zeta + (zeta + h) * s0;
    }
    return zeta - z;
}

void write_roms(const std::string& path, const RomsLayout& l) {
    NetcdfBuilder nc(path);
    nc.dim("ocean_time", l.times).dim("s_rho", l.levels).dim("eta_rho", l.ny).dim("xi_rho", l.nx);
    nc.dim("eta_u", l.ny).dim("xi_u", l.nx - 1).dim("eta_v", l.ny - 1).dim("xi_v", l.nx);
    std::vector<double> times;
    for (std::size_t t = 0; t < l.times; ++t) times.push_back(3600.0 * static_cast<double>(t));
    nc.var("ocean_time", NC_DOUBLE, {"ocean_time"}, times, {{"units", "seconds since 2016-02-02 00:00:00"}});
    std::vector<double> s, c;
    for (std::size_t k = 0; k < l.levels; ++k) s.push_back(s_of(k, l.levels)), c.push_back(c_of(s.back()));
    nc.var("s_rho", NC_DOUBLE, {"s_rho"}, s, {{"positive", "up"}, {"standard_name", l.standard_name}, {"formula_terms", l.formula}});
    nc.var("Cs_r", NC_DOUBLE, {"s_rho"}, c);
    nc.var("hc", NC_DOUBLE, {}, {l.hc}, {{"units", "meter"}});
    nc.var("Vtransform", NC_INT, {}, {static_cast<double>(l.vtransform)});
    std::vector<double> lon(l.ny * l.nx), lat(l.ny * l.nx), h(l.ny * l.nx), mask(l.ny * l.nx, 1.0);
    for (std::size_t j = 0; j < l.ny; ++j) {
        for (std::size_t i = 0; i < l.nx; ++i) {
            lon[j * l.nx + i] = 14.0 + 0.05 * static_cast<double>(i);
            lat[j * l.nx + i] = 67.0 + 0.02 * static_cast<double>(j);
            h[j * l.nx + i] = seabed_at(j, i);
        }
    }
    mask[0] = 0.0;  // one land point at the south-west corner
    nc.var("lon_rho", NC_DOUBLE, {"eta_rho", "xi_rho"}, lon, {{"units", "degree_east"}, {"standard_name", "longitude"}});
    nc.var("lat_rho", NC_DOUBLE, {"eta_rho", "xi_rho"}, lat, {{"units", "degree_north"}, {"standard_name", "latitude"}});
    nc.var("h", NC_DOUBLE, {"eta_rho", "xi_rho"}, h, {{"units", "meter"}});
    nc.var("mask_rho", NC_DOUBLE, {"eta_rho", "xi_rho"}, mask);
    std::vector<double> zeta;
    for (std::size_t t = 0; t < l.times; ++t) {
        for (std::size_t j = 0; j < l.ny; ++j) {
            for (std::size_t i = 0; i < l.nx; ++i) zeta.push_back(surface_at(t, j, i));
        }
    }
    nc.var("zeta", NC_DOUBLE, {"ocean_time", "eta_rho", "xi_rho"}, zeta, {{"units", "meter"}});
    // u and v at their own points, h and zeta the mean of the two RHO neighbours.
    for (const bool is_u : {true, false}) {
        const std::size_t ny = is_u ? l.ny : l.ny - 1, nx = is_u ? l.nx - 1 : l.nx;
        std::vector<double> values, point_lon, point_lat, point_mask;
        for (std::size_t t = 0; t < l.times; ++t) {
            for (std::size_t k = 0; k < l.levels; ++k) {
                for (std::size_t j = 0; j < ny; ++j) {
                    for (std::size_t i = 0; i < nx; ++i) {
                        const std::size_t j2 = is_u ? j : j + 1, i2 = is_u ? i + 1 : i;
                        const double hp = 0.5 * (seabed_at(j, i) + seabed_at(j2, i2));
                        const double zp = 0.5 * (surface_at(t, j, i) + surface_at(t, j2, i2));
                        const double d = depth_below_surface(l.vtransform, l.hc, s[k], c[k], hp, zp);
                        values.push_back(is_u ? 0.1 + 0.002 * d : -0.05 - 0.001 * d);
                    }
                }
            }
        }
        for (std::size_t j = 0; j < ny; ++j) {
            for (std::size_t i = 0; i < nx; ++i) {
                const std::size_t j2 = is_u ? j : j + 1, i2 = is_u ? i + 1 : i;
                point_lon.push_back(l.zero_lon_u && is_u ? 0.0 : 0.5 * (lon[j * l.nx + i] + lon[j2 * l.nx + i2]));
                point_lat.push_back(l.zero_lon_u && is_u ? 0.0 : 0.5 * (lat[j * l.nx + i] + lat[j2 * l.nx + i2]));
                const bool water = mask[j * l.nx + i] > 0.5 && mask[j2 * l.nx + i2] > 0.5;
                point_mask.push_back((water != (is_u && l.swap_u_mask && i < 3)) ? 1.0 : 0.0);
            }
        }
        const std::string at = is_u ? "_u" : "_v";
        const std::string eta = "eta" + at, xi = "xi" + at;
        nc.var("lon" + at, NC_DOUBLE, {eta, xi}, point_lon, {{"units", "degree_east"}});
        nc.var("lat" + at, NC_DOUBLE, {eta, xi}, point_lat, {{"units", "degree_north"}});
        nc.var("mask" + at, NC_DOUBLE, {eta, xi}, point_mask);
        nc.var(is_u ? "u" : "v", NC_DOUBLE, {"ocean_time", "s_rho", eta, xi}, values,
               {{"units", "meter second-1"}, {"coordinates", "lon" + at + " lat" + at + " s_rho ocean_time"}});
    }
}

// Every fixed depth of the source's u and v against the function the file
// was written from: returns the worst difference (m/s) and counts the
// points checked and those found below the seabed.
double worst_against_known(const ForecastSource& source, const RomsLayout& l, std::size_t& checked, std::size_t& seabed) {
    double worst = 0.0;
    checked = seabed = 0;
    for (const bool is_u : {true, false}) {
        const GriddedVariable& var = is_u ? source.u : source.v;
        const std::size_t ny = var.grid.ny, nx = var.grid.nx;
        const GridWindow window{0, ny, 0, nx};
        for (std::size_t t = 0; t < l.times; ++t) {
            for (std::size_t z = 0; z < source.depths_m.size(); ++z) {
                const std::vector<double> slab = var.read_slab(t, z, window);
                for (std::size_t j = 0; j < ny; ++j) {
                    for (std::size_t i = 0; i < nx; ++i) {
                        const std::size_t j2 = is_u ? j : j + 1, i2 = is_u ? i + 1 : i;
                        const bool land = (j == 0 && i == 0);
                        const double value = slab[j * nx + i];
                        if (land) {
                            CHECK(std::isnan(value));
                            continue;
                        }
                        const double hp = 0.5 * (seabed_at(j, i) + seabed_at(j2, i2));
                        const double zp = 0.5 * (surface_at(t, j, i) + surface_at(t, j2, i2));
                        const double d = source.depths_m[z];
                        if (d > hp + zp) {
                            CHECK(std::isnan(value));
                            ++seabed;
                            continue;
                        }
                        // Above the top level and below the deepest, the nearest level's value.
                        const double top = depth_below_surface(l.vtransform, l.hc, s_of(l.levels - 1, l.levels),
                                                               c_of(s_of(l.levels - 1, l.levels)), hp, zp);
                        const double bottom = depth_below_surface(l.vtransform, l.hc, s_of(0, l.levels), c_of(s_of(0, l.levels)), hp, zp);
                        const double at = std::clamp(d, top, bottom);
                        const double expected = is_u ? 0.1 + 0.002 * at : -0.05 - 0.001 * at;
                        REQUIRE(std::isfinite(value));
                        worst = std::max(worst, std::fabs(value - expected));
                        ++checked;
                    }
                }
            }
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("terrain-following level heights follow the CF formulas, worked by hand") {
    TerrainStretching g1;
    g1.transform = TerrainTransform::g1;
    g1.s = {-0.5};
    g1.c = {-0.3};
    g1.critical_depth_m = 10.0;
    // S = 10 (-0.5) + 90 (-0.3) = -32; z = S + zeta (1 + S / h) = -32 + 1 (1 - 0.32)
    CHECK(g1.level_height_m(0, 100.0, 1.0) == doctest::Approx(-31.32).epsilon(1e-12));
    TerrainStretching g2 = g1;
    g2.transform = TerrainTransform::g2;
    // S = (10 (-0.5) + 100 (-0.3)) / 110 = -35 / 110; z = 1 + 101 S
    CHECK(g2.level_height_m(0, 100.0, 1.0) == doctest::Approx(1.0 - 101.0 * 35.0 / 110.0).epsilon(1e-12));
    // Sigma (g2 with hc 0, C = s): the level is that fraction of the water column.
    TerrainStretching sigma;
    sigma.s = sigma.c = {-0.25};
    CHECK(sigma.level_height_m(0, 80.0, 0.0) == doctest::Approx(-20.0));
    // Surface and seabed: s = C = 0 is the free surface, s = C = -1 the seabed.
    g2.s = g2.c = {0.0};
    CHECK(g2.level_height_m(0, 100.0, 0.7) == doctest::Approx(0.7));
    g2.s = g2.c = {-1.0};
    CHECK(g2.level_height_m(0, 100.0, 0.7) == doctest::Approx(-100.0));
}

TEST_CASE("a column is interpolated linearly between levels, held to the surface and seabed, and missing below it") {
    const double depths[3] = {2.0, 10.0, 30.0}, values[3] = {0.3, 0.1, -0.1};
    CHECK(column_value_at_depth(depths, values, 3, 40.0, 0.0) == doctest::Approx(0.3));
    CHECK(column_value_at_depth(depths, values, 3, 40.0, 6.0) == doctest::Approx(0.2));
    CHECK(column_value_at_depth(depths, values, 3, 40.0, 20.0) == doctest::Approx(0.0));
    CHECK(column_value_at_depth(depths, values, 3, 40.0, 35.0) == doctest::Approx(-0.1));
    CHECK(std::isnan(column_value_at_depth(depths, values, 3, 40.0, 40.5)));
    const double with_gap[3] = {0.3, std::nan(""), -0.1};
    CHECK(std::isnan(column_value_at_depth(depths, with_gap, 3, 40.0, 5.0)));
    CHECK(column_value_at_depth(depths, with_gap, 3, 40.0, 1.0) == doctest::Approx(0.3));
}

TEST_CASE("the fixed depths start at the surface, refine near it, and reach the deepest seabed") {
    const std::vector<double> levels = standard_depth_levels_m(412.0);
    REQUIRE(levels.size() >= 3);
    CHECK(levels[0] == 0.0);
    CHECK(levels[1] == 5.0);
    CHECK(levels.back() == 500.0);  // the first at or below 412 m
    CHECK(levels[levels.size() - 2] < 412.0);
    for (std::size_t k = 1; k < levels.size(); ++k) CHECK(levels[k] > levels[k - 1]);
    CHECK(standard_depth_levels_m(3000.0).back() == 3000.0);
}

TEST_CASE("ROMS s-levels (Vtransform 1 and 2) are read at fixed depths below the moving surface, per column") {
    for (const int vtransform : {1, 2}) {
        CAPTURE(vtransform);
        const TemporaryFolder folder;
        RomsLayout layout;
        layout.vtransform = vtransform;
        layout.standard_name = vtransform == 1 ? "ocean_s_coordinate_g1" : "ocean_s_coordinate_g2";
        layout.hc = vtransform == 1 ? 10.0 : 20.0;  // Vtransform 1 needs hc below the shallowest h
        write_roms(folder.path("roms.nc"), layout);
        const ForecastSource source = open_forecast({folder.path("roms.nc")}, {});
        REQUIRE(source.u.terrain_following.get() != nullptr);
        REQUIRE(source.v.terrain_following.get() != nullptr);
        CHECK(source.u.terrain_following->stagger.stagger == GridStagger::u);
        CHECK(source.v.terrain_following->stagger.stagger == GridStagger::v);
        // The deepest seabed is 40 + 30 x 5 + 5 x 4 = 210 m, plus up to 0.4 m of surface.
        CHECK(source.depths_m.front() == 0.0);
        CHECK(source.depths_m.back() == 250.0);
        bool described = false;
        for (const std::string& note : source.notes) described = described || note.find("12 terrain-following levels") != std::string::npos;
        CHECK(described);
        std::size_t checked = 0, seabed = 0;
        const double worst = worst_against_known(source, layout, checked, seabed);
        MESSAGE("Vtransform " << vtransform << ": " << checked << " values within " << worst * 1000 << " mm/s; " << seabed
                              << " below the seabed");
        CHECK(checked > 500);
        CHECK(seabed > 100);
        CHECK(worst < 1e-9);
    }
}

TEST_CASE("a ROMS subset whose lon_u/lat_u hold zeros places u from the RHO grid, checked against the masks") {
    const TemporaryFolder folder;
    RomsLayout layout;
    layout.zero_lon_u = true;
    write_roms(folder.path("zeros.nc"), layout);
    const ForecastSource source = open_forecast({folder.path("zeros.nc")}, {});
    REQUIRE(source.u.grid.nx == layout.nx - 1);
    for (std::size_t j = 0; j < layout.ny; ++j) {
        for (std::size_t i = 0; i + 1 < layout.nx; ++i) {
            CHECK(source.u.grid.lon_at(j, i) == doctest::Approx(14.0 + 0.05 * (static_cast<double>(i) + 0.5)));
            CHECK(source.u.grid.lat_at(j, i) == doctest::Approx(67.0 + 0.02 * static_cast<double>(j)));
        }
    }
    bool noted = false;
    for (const std::string& note : source.notes) noted = noted || note.find("placed at the ROMS C-grid u points") != std::string::npos;
    CHECK(noted);

    layout.swap_u_mask = true;  // a mask that says the points lie elsewhere
    write_roms(folder.path("contradicted.nc"), layout);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("contradicted.nc")}, {}),
                         doctest::Contains("mask_u' disagrees with 'mask_rho'"), InputError);
}

TEST_CASE("a staggered grid with as many u points as RHO points is extrapolated half a cell past the last") {
    HorizontalGrid rho;
    rho.curvilinear = true;
    rho.ny = 1, rho.nx = 3;
    rho.lon_deg = {10.0, 10.2, 10.4};
    rho.lat_deg = {60.0, 60.0, 60.0};
    StaggerOnRho stagger{GridStagger::u, 1, 3};
    const HorizontalGrid u = staggered_positions(rho, stagger, 1, 3);
    CHECK(u.lon_deg[0] == doctest::Approx(10.1));
    CHECK(u.lon_deg[1] == doctest::Approx(10.3));
    CHECK(u.lon_deg[2] == doctest::Approx(10.5));
    std::size_t n[2];
    CHECK(stagger.neighbours(0, 2, n) == 1);
    CHECK(stagger.neighbours(0, 1, n) == 2);
    CHECK(n[1] == 2);
}

TEST_CASE("terrain-following coordinates that cannot be converted are refused, naming why") {
    const TemporaryFolder folder;
    const auto refused = [&](RomsLayout layout, const char* says) {
        CAPTURE(says);
        write_roms(folder.path("bad.nc"), layout);
        CHECK_THROWS_WITH_AS(open_forecast({folder.path("bad.nc")}, {}), doctest::Contains(says), InputError);
    };
    RomsLayout contradicts;
    contradicts.vtransform = 1;  // while the standard_name says g2
    refused(contradicts, "contradicts Vtransform = 1");
    RomsLayout no_depth;
    no_depth.formula = "s: s_rho C: Cs_r eta: zeta depth_c: hc";
    refused(no_depth, "has no 'depth' term");
    RomsLayout missing;
    missing.formula = "s: s_rho C: Cs_stretch eta: zeta depth: h depth_c: hc";
    refused(missing, "name variables missing from the file: Cs_stretch");
    RomsLayout old_form;
    old_form.standard_name = "ocean_s_coordinate";
    old_form.formula = "s: s_rho eta: zeta depth: h a: hc b: hc depth_c: hc";
    refused(old_form, "the ocean_s_coordinate form is not supported");
}

TEST_CASE("terrain-following levels are read at the depths asked for; --levels on z levels is refused") {
    const TemporaryFolder folder;
    RomsLayout layout;
    write_roms(folder.path("roms.nc"), layout);
    ForecastOpenOptions options;
    options.fixed_depths_m = {0.0, 12.5, 37.5, 80.0, 300.0};
    const ForecastSource source = open_forecast({folder.path("roms.nc")}, options);
    CHECK(source.depths_m == options.fixed_depths_m);
    std::size_t checked = 0, seabed = 0;
    CHECK(worst_against_known(source, layout, checked, seabed) < 1e-9);
    CHECK(checked > 100);
    CHECK(seabed > 0);  // 300 m is below every seabed
    options.fixed_depths_m = {0.0, 20.0, 10.0};
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("roms.nc")}, options), doctest::Contains("--levels: depths must be"),
                         InputError);
    {
        NetcdfBuilder nc(folder.path("z.nc"));
        nc.dim("time", 1).dim("depth", 2).dim("lat", 2).dim("lon", 2);
        nc.var("time", NC_DOUBLE, {"time"}, {0}, {{"standard_name", "time"}, {"units", "hours since 2024-01-01 00:00:00"}});
        nc.var("depth", NC_DOUBLE, {"depth"}, {0, 50}, {{"units", "m"}, {"positive", "down"}});
        nc.var("lat", NC_DOUBLE, {"lat"}, {47.0, 47.1}, {{"units", "degrees_north"}});
        nc.var("lon", NC_DOUBLE, {"lon"}, {-52.0, -51.9}, {{"units", "degrees_east"}});
        nc.var("uo", NC_FLOAT, {"time", "depth", "lat", "lon"}, std::vector<double>(8, 0.1),
               {{"units", "m s-1"}, {"standard_name", "eastward_sea_water_velocity"}});
        nc.var("vo", NC_FLOAT, {"time", "depth", "lat", "lon"}, std::vector<double>(8, 0.0),
               {{"units", "m s-1"}, {"standard_name", "northward_sea_water_velocity"}});
    }
    options.fixed_depths_m = {0.0, 10.0};
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("z.nc")}, options),
                         doctest::Contains("is not on terrain-following (s-coordinate) levels ('depth' gives its depths)"), InputError);
}
