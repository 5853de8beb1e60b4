// Bad and unusual inputs to forecast ingestion, built as small netCDF files.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include "ingest/forecast_source.hpp"
#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/tile_builder.hpp"

using namespace glidepath;
using glidepath::test::NetcdfBuilder;
using glidepath::test::TemporaryFolder;

namespace {

struct Layout {
    std::string u_name = "uo", v_name = "vo";
    std::string u_standard = "eastward_sea_water_velocity", v_standard = "northward_sea_water_velocity";
    std::string time_units = "hours since 2024-01-01 00:00:00";
    std::vector<double> times = {0, 1};
    std::vector<double> depths = {0, 50};
    std::vector<double> lats = {47.0, 47.1, 47.2};
    std::string velocity_units = "m s-1";
    bool with_time_units = true;
    bool depth_positive = true;
    std::vector<double> u_by_time;          // when given: u at each time step (else 0.1)
    std::optional<double> reference_hours;  // a forecast_reference_time variable, hours since 2024-01-01
};

// A 2-time, 2-depth, 3x3 forecast with u = 0.1, v = -0.2 everywhere.
void write_forecast(const std::string& path, const Layout& layout) {
    NetcdfBuilder nc(path);
    nc.dim("time", layout.times.size()).dim("depth", layout.depths.size()).dim("lat", layout.lats.size()).dim("lon", 3);
    std::map<std::string, std::string> time_attributes = {{"standard_name", "time"}};
    if (layout.with_time_units) time_attributes["units"] = layout.time_units;
    nc.var("time", NC_DOUBLE, {"time"}, layout.times, time_attributes);
    std::map<std::string, std::string> depth_attributes = {{"units", "m"}, {"axis", "Z"}};
    if (layout.depth_positive) depth_attributes["positive"] = "down";
    nc.var("depth", NC_DOUBLE, {"depth"}, layout.depths, depth_attributes);
    nc.var("lat", NC_DOUBLE, {"lat"}, layout.lats, {{"units", "degrees_north"}});
    nc.var("lon", NC_DOUBLE, {"lon"}, {-52.0, -51.9, -51.8}, {{"units", "degrees_east"}});
    const std::size_t n = layout.times.size() * layout.depths.size() * layout.lats.size() * 3;
    std::map<std::string, std::string> u_attributes = {{"units", layout.velocity_units}};
    std::map<std::string, std::string> v_attributes = {{"units", layout.velocity_units}};
    if (!layout.u_standard.empty()) u_attributes["standard_name"] = layout.u_standard;
    if (!layout.v_standard.empty()) v_attributes["standard_name"] = layout.v_standard;
    std::vector<double> u(n, 0.1);
    for (std::size_t k = 0; k < n && !layout.u_by_time.empty(); ++k) u[k] = layout.u_by_time[k / (n / layout.times.size())];
    nc.var(layout.u_name, NC_FLOAT, {"time", "depth", "lat", "lon"}, u, u_attributes);
    if (layout.reference_hours) {
        nc.var("forecast_reference_time", NC_DOUBLE, {}, {*layout.reference_hours},
               {{"standard_name", "forecast_reference_time"}, {"units", "hours since 2024-01-01 00:00:00"}});
    }
    nc.var(layout.v_name, NC_FLOAT, {"time", "depth", "lat", "lon"}, std::vector<double>(n, -0.2), v_attributes);
}

ForecastSource open(const std::string& path, const std::string& u = "", const std::string& v = "") {
    ForecastOpenOptions options;
    options.u_name = u;
    options.v_name = v;
    return open_forecast({path}, options);
}

}  // namespace

TEST_CASE("velocity variables are found by standard name, then by common names, or as told") {
    const TemporaryFolder folder;
    Layout layout;
    layout.u_name = "eastward_current";
    layout.v_name = "northward_current";
    write_forecast(folder.path("a.nc"), layout);
    ForecastSource source = open(folder.path("a.nc"));
    CHECK(source.u.name == "eastward_current");
    CHECK(source.v.name == "northward_current");
    CHECK_FALSE(source.grid_relative);
    CHECK(source.depths_m == std::vector<double>{0, 50});
    CHECK(source.times_utc_s[1] - source.times_utc_s[0] == 3600.0);

    layout = Layout{};
    layout.u_name = "water_u";
    layout.v_name = "water_v";
    layout.u_standard = layout.v_standard = "";
    write_forecast(folder.path("b.nc"), layout);
    source = open(folder.path("b.nc"));
    CHECK(source.u.name == "water_u");

    layout.u_name = "speed_east";
    layout.v_name = "speed_north";
    write_forecast(folder.path("c.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("c.nc")), doctest::Contains("no eastward (u) velocity variable found"), InputError);
    source = open(folder.path("c.nc"), "speed_east", "speed_north");
    CHECK(source.v.name == "speed_north");
    CHECK_THROWS_WITH_AS(open(folder.path("c.nc"), "speed_east", ""), doctest::Contains("--u and --v"), InputError);
    CHECK_THROWS_WITH_AS(open(folder.path("c.nc"), "speed_east", "nope"), doctest::Contains("'nope'"), InputError);
}

TEST_CASE("time axes without an epoch, with duplicates or going backwards are refused") {
    const TemporaryFolder folder;
    Layout layout;
    layout.time_units = "hours";
    write_forecast(folder.path("a.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("a.nc")), doctest::Contains("no epoch"), InputError);
    layout = Layout{};
    layout.with_time_units = false;
    write_forecast(folder.path("b.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("b.nc")), doctest::Contains("time coordinate 'time' has no units"), InputError);
    layout = Layout{};
    layout.times = {1, 1};
    write_forecast(folder.path("c.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("c.nc")), doctest::Contains("duplicates"), InputError);
    layout.times = {2, 1};
    write_forecast(folder.path("d.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("d.nc")), doctest::Contains("backwards"), InputError);
}

TEST_CASE("depth axes must say which way is down and be monotonic") {
    const TemporaryFolder folder;
    Layout layout;
    layout.depth_positive = false;
    layout.depths = {-10, 50};  // negative values and no 'positive': cannot tell
    write_forecast(folder.path("a.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("a.nc")), doctest::Contains("positive"), InputError);
    layout = Layout{};
    layout.depths = {50, 10};
    write_forecast(folder.path("b.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("b.nc")), doctest::Contains("not strictly monotonic"), InputError);
}

TEST_CASE("velocity and depth units go through UDUNITS-2: any spelling it knows converts, others are refused") {
    const TemporaryFolder folder;
    Layout layout;
    // Spellings the old hand-written lists lacked, and their factors to m/s.
    const std::pair<const char*, double> spellings[] = {{"cm/s", 0.01}, {"knots", 1852.0 / 3600.0}, {"m sec^-1", 1.0},
                                                        {"cm.s-1", 0.01}, {"mm s-1", 0.001}, {"km/h", 1.0 / 3.6},
                                                        {"meters per second", 1.0}, {"m s**-1", 1.0}};
    int k = 0;
    for (const auto& spelling : spellings) {
        const char* const units = spelling.first;
        const double factor = spelling.second;
        CAPTURE(units);
        layout.velocity_units = units;
        const std::string path = folder.path("v" + std::to_string(k++) + ".nc");
        write_forecast(path, layout);
        CHECK(open(path).u.to_si == doctest::Approx(factor));
    }
    layout.velocity_units = "degC";
    write_forecast(folder.path("a.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("a.nc")), doctest::Contains("'degC', which are not a velocity"), InputError);
    layout.velocity_units = "furlongs per sneeze";
    write_forecast(folder.path("b.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("b.nc")), doctest::Contains("UDUNITS-2 cannot parse"), InputError);
}

TEST_CASE("NaN coordinates and zero-length dimensions are refused") {
    const TemporaryFolder folder;
    Layout layout;
    layout.lats = {47.0, std::nan(""), 47.2};
    write_forecast(folder.path("a.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("a.nc")), doctest::Contains("latitude missing, NaN"), InputError);
    layout = Layout{};
    layout.lats = {};
    write_forecast(folder.path("b.nc"), layout);
    CHECK_THROWS_WITH_AS(open(folder.path("b.nc")), doctest::Contains("zero length"), InputError);
}

TEST_CASE("a file that is not netCDF is refused with its name") {
    const TemporaryFolder folder;
    {
        NetcdfBuilder nothing(folder.path("empty.nc"));
    }
    CHECK_THROWS_WITH_AS(open(folder.path("empty.nc")), doctest::Contains("no eastward"), InputError);
    const std::string text = folder.path("text.nc");
    FILE* file = std::fopen(text.c_str(), "w");
    std::fputs("not netcdf", file);
    std::fclose(file);
    CHECK_THROWS_WITH_AS(open(text), doctest::Contains("text.nc: cannot open as netCDF"), InputError);
}

TEST_CASE("values that are neither plausible currents nor declared fill are refused") {
    const TemporaryFolder folder;
    NetcdfBuilder nc(folder.path("a.nc"));
    nc.dim("time", 1).dim("lat", 2).dim("lon", 2);
    nc.var("time", NC_DOUBLE, {"time"}, {0}, {{"units", "hours since 2024-01-01"}});
    nc.var("lat", NC_DOUBLE, {"lat"}, {47.0, 47.1}, {{"units", "degrees_north"}});
    nc.var("lon", NC_DOUBLE, {"lon"}, {-52.0, -51.9}, {{"units", "degrees_east"}});
    nc.var("uo", NC_FLOAT, {"time", "lat", "lon"}, {0.1, 1e30, 0.1, 0.1}, {{"units", "m s-1"}});
    nc.var("vo", NC_FLOAT, {"time", "lat", "lon"}, {0.1, 0.1, 0.1, 0.1}, {{"units", "m s-1"}});
    nc.close();
    const ForecastSource source = open(folder.path("a.nc"));
    TileRequest request;
    TileBuildReport report;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("not a plausible ocean current"), InputError);
}

TEST_CASE("a truncated netCDF file and non-monotonic horizontal axes are refused, naming file and axis") {
    const TemporaryFolder folder;
    Layout layout;
    write_forecast(folder.path("whole.nc"), layout);
    {
        // The first half of a valid file: the header survives, the data does not.
        std::ifstream in(folder.path("whole.nc"), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(folder.path("cut.nc"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    bool refused = false;
    try {
        const ForecastSource source = open(folder.path("cut.nc"));
        TileRequest request;
        request.spacing_m = 5000.0;
        TileBuildReport report;
        (void)build_tile(source, request, report);
    } catch (const InputError& error) {
        refused = true;
        CHECK(std::string(error.what()).find("cut.nc") != std::string::npos);
    }
    CHECK(refused);
    layout.lats = {47.0, 47.2, 47.1};
    write_forecast(folder.path("zigzag.nc"), layout);
    const ForecastSource zigzag = open(folder.path("zigzag.nc"));
    TileRequest request;
    request.spacing_m = 2000.0;
    TileBuildReport report;
    CHECK_THROWS_WITH_AS((void)build_tile(zigzag, request, report), doctest::Contains("latitude axis 'lat' is not strictly monotonic"),
                         InputError);
}

TEST_CASE("a file with more time steps than a tile holds asks for a --time window, not blaming one") {
    const TemporaryFolder folder;
    Layout layout;
    layout.times.resize(65536);
    for (std::size_t k = 0; k < layout.times.size(); ++k) layout.times[k] = static_cast<double>(k);
    layout.depths = {0};
    write_forecast(folder.path("long.nc"), layout);
    const ForecastSource source = open(folder.path("long.nc"));
    TileRequest request;
    request.spacing_m = 5000;
    TileBuildReport report;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report),
                         doctest::Contains("the forecast has 65536 time steps, more than a tile holds (65535): give a --time"),
                         InputError);
    request.time_start_utc_s = 1704067200;
    request.time_end_utc_s = 1704067200 + 65535 * 3600LL;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("--time: the window selects"), InputError);
}

TEST_CASE("a region whose source window exceeds the memory budget is refused before reading, with its size") {
    const TemporaryFolder folder;
    write_forecast(folder.path("a.nc"), Layout{});
    const ForecastSource source = open(folder.path("a.nc"));
    TileRequest request;
    request.spacing_m = 5000;
    request.memory_budget_bytes = 100;  // far below the 3 x 3 window's 144 bytes of u and v
    TileBuildReport report;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report),
                         doctest::Contains("covers a window of 3 x 3 source points"), InputError);
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("give a smaller --region"), InputError);
    request.memory_budget_bytes = 200;
    CHECK_NOTHROW(build_tile(source, request, report));
}

TEST_CASE("a 0.0001-degree source grid (100 000 x 100 000, chunks unwritten) is refused before reading, naming the remedy") {
    const TemporaryFolder folder;
    {
        NetcdfBuilder nc(folder.path("fine.nc"));
        const std::size_t n = 100000;
        nc.dim("time", 2).dim("depth", 1).dim("lat", n).dim("lon", n);
        nc.var("time", NC_DOUBLE, {"time"}, {0, 1}, {{"standard_name", "time"}, {"units", "hours since 2024-01-01 00:00:00"}});
        nc.var("depth", NC_DOUBLE, {"depth"}, {0}, {{"units", "m"}, {"axis", "Z"}, {"positive", "down"}});
        std::vector<double> lats(n), lons(n);
        for (std::size_t k = 0; k < n; ++k) {
            lats[k] = 45.0 + 1e-4 * static_cast<double>(k);
            lons[k] = -55.0 + 1e-4 * static_cast<double>(k);
        }
        nc.var("lat", NC_DOUBLE, {"lat"}, lats, {{"units", "degrees_north"}});
        nc.var("lon", NC_DOUBLE, {"lon"}, lons, {{"units", "degrees_east"}});
        nc.var("uo", NC_FLOAT, {"time", "depth", "lat", "lon"}, {}, {{"units", "m s-1"}, {"standard_name", "eastward_sea_water_velocity"}});
        nc.var("vo", NC_FLOAT, {"time", "depth", "lat", "lon"}, {}, {{"units", "m s-1"}, {"standard_name", "northward_sea_water_velocity"}});
    }
    CHECK(std::filesystem::file_size(folder.path("fine.nc")) < 20u * 1024 * 1024);  // small on disk
    const ForecastSource source = open(folder.path("fine.nc"));
    TileRequest request;  // the default budget (4 GiB) and no --region: the whole 10 x 10 degrees
    request.spacing_m = 20000;
    TileBuildReport report;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("the forecast's coverage (no --region given) covers a window of 100000 x 100000 source points"),
                         InputError);
    request.region = GeoBox{46.0, -54.0, 50.0, -50.0};  // still 40 000 x 40 000 points
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("give a smaller --region"), InputError);
}

TEST_CASE("an ensemble file's realization dimension: one member is read as asked, and a choice is required") {
    const TemporaryFolder folder;
    // (realization=3, time=2, lat=3, lon=3): member k has u = 0.1 (k + 1).
    NetcdfBuilder nc(folder.path("ens.nc"));
    nc.dim("realization", 3).dim("time", 2).dim("lat", 3).dim("lon", 3);
    nc.var("realization", NC_INT, {"realization"}, {0, 1, 2}, {{"standard_name", "realization"}});
    nc.var("time", NC_DOUBLE, {"time"}, {0, 1}, {{"standard_name", "time"}, {"units", "hours since 2024-01-01 00:00:00"}});
    nc.var("lat", NC_DOUBLE, {"lat"}, {47.0, 47.1, 47.2}, {{"units", "degrees_north"}});
    nc.var("lon", NC_DOUBLE, {"lon"}, {-52.0, -51.9, -51.8}, {{"units", "degrees_east"}});
    std::vector<double> u, v;
    for (int member = 0; member < 3; ++member) {
        for (int k = 0; k < 2 * 9; ++k) {
            u.push_back(0.1 * (member + 1));
            v.push_back(-0.05);
        }
    }
    nc.var("uo", NC_FLOAT, {"realization", "time", "lat", "lon"}, u, {{"units", "m s-1"}, {"standard_name", "eastward_sea_water_velocity"}});
    nc.var("vo", NC_FLOAT, {"realization", "time", "lat", "lon"}, v, {{"units", "m s-1"}, {"standard_name", "northward_sea_water_velocity"}});
    nc.close();

    ForecastOpenOptions options;
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("ens.nc")}, options),
                         doctest::Contains("has a realization dimension 'realization' of 3 ensemble members: choose one with "
                                           "--realization K (0 to 2)"),
                         InputError);
    options.realization = 3;
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("ens.nc")}, options), doctest::Contains("--realization 3: "), InputError);
    for (std::size_t member = 0; member < 3; ++member) {
        options.realization = member;
        const ForecastSource source = open_forecast({folder.path("ens.nc")}, options);
        CHECK(source.u.realization_index == member);
        CHECK(source.times_utc_s.size() == 2);
        const std::vector<double> slab = source.u.read_slab(1, 0, GridWindow{0, 3, 0, 3});
        REQUIRE(slab.size() == 9);
        for (double value : slab) CHECK(value == doctest::Approx(0.1 * (member + 1)).epsilon(1e-6));
    }
    // A file without one refuses the choice.
    Layout layout;
    write_forecast(folder.path("single.nc"), layout);
    options.realization = 0;
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("single.nc")}, options),
                         doctest::Contains("has no realization (ensemble member) dimension"), InputError);
}

TEST_CASE("a forecast in several files is aggregated along time, whatever order the files are given in") {
    const TemporaryFolder folder;
    Layout a, b;
    a.times = {0, 1, 2}, a.u_by_time = {0.0, 0.01, 0.02};
    b.times = {3, 4, 5}, b.u_by_time = {0.03, 0.04, 0.05};
    write_forecast(folder.path("a.nc"), a);
    write_forecast(folder.path("b.nc"), b);
    const ForecastSource source = open_forecast({folder.path("b.nc"), folder.path("a.nc")}, {});
    REQUIRE(source.times_utc_s.size() == 6);
    GridWindow window;
    window.j1 = 3, window.i1 = 3;
    for (std::size_t t = 0; t < 6; ++t) {
        CHECK(source.times_utc_s[t] == doctest::Approx(1704067200.0 + 3600.0 * t));
        CHECK(source.u.read_slab(t, 1, window)[4] == doctest::Approx(0.01 * t).epsilon(1e-5));
        CHECK(source.v.read_slab(t, 1, window)[4] == doctest::Approx(-0.2));
    }
}

TEST_CASE("overlapping files: the later forecast reference time wins, else the later first time, ties the later file") {
    const TemporaryFolder folder;
    Layout early, late;
    early.times = {0, 1, 2, 3, 4}, early.u_by_time = {0.1, 0.1, 0.1, 0.1, 0.1};
    late.times = {3, 4, 5, 6}, late.u_by_time = {0.2, 0.2, 0.2, 0.2};
    write_forecast(folder.path("early.nc"), early);
    write_forecast(folder.path("late.nc"), late);
    GridWindow window;
    window.j1 = 3, window.i1 = 3;
    const auto u_at = [&](const ForecastSource& s, std::size_t t) { return s.u.read_slab(t, 0, window)[0]; };
    // No reference times: the file starting later is the newer forecast.
    const ForecastSource by_start = open_forecast({folder.path("late.nc"), folder.path("early.nc")}, {});
    REQUIRE(by_start.times_utc_s.size() == 7);
    CHECK(u_at(by_start, 2) == doctest::Approx(0.1));
    CHECK(u_at(by_start, 3) == doctest::Approx(0.2));
    CHECK(u_at(by_start, 4) == doctest::Approx(0.2));
    bool noted = false;
    for (const std::string& note : by_start.notes) noted = noted || note.find("overlapping steps replaced") != std::string::npos;
    CHECK(noted);
    // A later forecast_reference_time makes the early-starting file win.
    early.reference_hours = 12.0;
    late.reference_hours = 0.0;
    write_forecast(folder.path("early_ref.nc"), early);
    write_forecast(folder.path("late_ref.nc"), late);
    const ForecastSource by_reference = open_forecast({folder.path("early_ref.nc"), folder.path("late_ref.nc")}, {});
    CHECK(u_at(by_reference, 3) == doctest::Approx(0.1));
    // The same reference time: the file given later wins.
    late.reference_hours = 12.0;
    write_forecast(folder.path("late_same.nc"), late);
    CHECK(u_at(open_forecast({folder.path("early_ref.nc"), folder.path("late_same.nc")}, {}), 3) == doctest::Approx(0.2));
    CHECK(u_at(open_forecast({folder.path("late_same.nc"), folder.path("early_ref.nc")}, {}), 3) == doctest::Approx(0.1));
}

TEST_CASE("several files of one forecast: a different grid is refused, a gap is reported") {
    const TemporaryFolder folder;
    Layout a, b;
    a.times = {0, 1, 2};
    b.times = {3, 4};
    b.lats = {47.0, 47.1, 47.3};
    write_forecast(folder.path("a.nc"), a);
    write_forecast(folder.path("b.nc"), b);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("a.nc"), folder.path("b.nc")}, {}),
                         doctest::Contains("b.nc: uo: the horizontal grid (3 x 3 points, or their longitudes and latitudes) differs from that of"),
                         InputError);
    Layout c;
    c.times = {10, 11};
    write_forecast(folder.path("c.nc"), c);
    const ForecastSource gapped = open_forecast({folder.path("a.nc"), folder.path("c.nc")}, {});
    bool warned = false;
    for (const std::string& note : gapped.notes) warned = warned || note.find("warning: a gap of 8 h") != std::string::npos;
    CHECK(warned);
    Layout d;
    d.times = {3, 4};
    d.depths = {0, 40};
    write_forecast(folder.path("d.nc"), d);
    CHECK_THROWS_WITH_AS(open_forecast({folder.path("a.nc"), folder.path("d.nc")}, {}), doctest::Contains("the depth levels differ"),
                         InputError);
}

namespace {

// A 0.001-degree (about 110 x 75 m) forecast whose u alternates between
// 0.3 and -0.1 m/s from node to node (mean 0.1): what a stride would alias.
void write_checkerboard(const std::string& path) {
    NetcdfBuilder nc(path);
    const std::size_t n = 201;
    nc.dim("time", 2).dim("depth", 1).dim("lat", n).dim("lon", n);
    nc.var("time", NC_DOUBLE, {"time"}, {0, 1}, {{"standard_name", "time"}, {"units", "hours since 2024-01-01 00:00:00"}});
    nc.var("depth", NC_DOUBLE, {"depth"}, {0}, {{"units", "m"}, {"axis", "Z"}, {"positive", "down"}});
    std::vector<double> lats(n), lons(n), u(2 * n * n), v(2 * n * n, 0.0);
    for (std::size_t k = 0; k < n; ++k) lats[k] = 47.9 + 1e-3 * static_cast<double>(k), lons[k] = -51.1 + 1e-3 * static_cast<double>(k);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = ((k % n) + (k / n) % n) % 2 == 0 ? 0.3 : -0.1;
    nc.var("lat", NC_DOUBLE, {"lat"}, lats, {{"units", "degrees_north"}});
    nc.var("lon", NC_DOUBLE, {"lon"}, lons, {{"units", "degrees_east"}});
    nc.var("uo", NC_FLOAT, {"time", "depth", "lat", "lon"}, u, {{"units", "m s-1"}, {"standard_name", "eastward_sea_water_velocity"}});
    nc.var("vo", NC_FLOAT, {"time", "depth", "lat", "lon"}, v, {{"units", "m s-1"}, {"standard_name", "northward_sea_water_velocity"}});
}

}  // namespace

TEST_CASE("a source much finer than the tile is averaged over each tile cell, not strided, and read in strips") {
    const TemporaryFolder folder;
    write_checkerboard(folder.path("fine.nc"));
    const ForecastSource source = open(folder.path("fine.nc"));
    TileRequest request;
    request.spacing_m = 2000;
    request.region = GeoBox{47.95, -51.05, 48.05, -50.95};
    TileBuildReport report;
    request.keep_plane_values = true;
    const TileContent whole = build_tile(source, request, report);
    bool noted = false;
    for (const std::string& note : report.notes) noted = noted || note.find("box average") != std::string::npos;
    CHECK(noted);
    double worst = 0.0;
    std::size_t counted = 0;
    for (std::size_t k = 0; k < report.plane_values_m_s.size(); k += 2) {
        if (std::isnan(report.plane_values_m_s[k])) continue;
        const double speed = std::hypot(report.plane_values_m_s[k], report.plane_values_m_s[k + 1]);
        worst = std::max(worst, std::fabs(speed - 0.1));
        ++counted;
    }
    MESSAGE("cells " << counted << ", worst departure from the mean 0.1 m/s: " << worst);
    CHECK(counted > 0);
    CHECK(worst < 0.02);  // a stride would give 0.3 or -0.1 (0.2 off)
    // A memory budget of a few rows: read in strips, the same tile.
    request.memory_budget_bytes = 20000;
    TileBuildReport strips_report;
    const TileContent in_strips = build_tile(source, request, strips_report);
    CHECK(in_strips.samples == whole.samples);
    request.memory_budget_bytes = 5000;  // not even the narrowest strip
    CHECK_THROWS_WITH_AS(build_tile(source, request, strips_report), doctest::Contains("even its narrowest strip of rows"), InputError);
}

TEST_CASE("grid-relative currents on a curvilinear grid without 'angle' are rotated by the grid lines' own orientation") {
    const TemporaryFolder folder;
    const std::size_t n = 20;
    const double rotation = 30.0 * 3.14159265358979 / 180.0;
    {
        NetcdfBuilder nc(folder.path("rotated.nc"));
        nc.dim("time", 2).dim("y", n).dim("x", n);
        nc.var("time", NC_DOUBLE, {"time"}, {0, 1}, {{"standard_name", "time"}, {"units", "hours since 2024-01-01 00:00:00"}});
        std::vector<double> lon(n * n), lat(n * n);
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t i = 0; i < n; ++i) {
                const double x = 1000.0 * i, y = 1000.0 * j;
                const double east = x * std::cos(rotation) - y * std::sin(rotation), north = x * std::sin(rotation) + y * std::cos(rotation);
                lat[j * n + i] = 48.0 + north / 111320.0;
                lon[j * n + i] = -51.0 + east / (111320.0 * std::cos(48.0 * 3.14159265358979 / 180.0));
            }
        }
        nc.var("lon", NC_DOUBLE, {"y", "x"}, lon, {{"units", "degrees_east"}, {"standard_name", "longitude"}});
        nc.var("lat", NC_DOUBLE, {"y", "x"}, lat, {{"units", "degrees_north"}, {"standard_name", "latitude"}});
        nc.var("u", NC_FLOAT, {"time", "y", "x"}, std::vector<double>(2 * n * n, 0.2),
               {{"units", "m s-1"}, {"standard_name", "sea_water_x_velocity"}, {"coordinates", "lon lat"}});
        nc.var("v", NC_FLOAT, {"time", "y", "x"}, std::vector<double>(2 * n * n, 0.0),
               {{"units", "m s-1"}, {"standard_name", "sea_water_y_velocity"}, {"coordinates", "lon lat"}});
    }
    const ForecastSource source = open(folder.path("rotated.nc"));
    REQUIRE(source.grid_relative);
    REQUIRE(source.angle.has_value());
    CHECK(source.angle->name == "grid angle derived from lon/lat");
    TileRequest request;
    request.spacing_m = 2000;
    request.keep_plane_values = true;
    TileBuildReport report;
    (void)build_tile(source, request, report);
    std::size_t counted = 0;
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < report.plane_values_m_s.size(); k += 2) {
        if (std::isnan(report.plane_values_m_s[k])) continue;
        // The tile frame's x/y are east/north to within its small convergence here.
        worst = std::max(worst, std::hypot(report.plane_values_m_s[k] - 0.2 * std::cos(rotation),
                                           report.plane_values_m_s[k + 1] - 0.2 * std::sin(rotation)));
        ++counted;
    }
    MESSAGE(counted << " samples, worst error " << worst * 1000 << " mm/s");
    CHECK(counted > 0);
    CHECK(worst < 0.004);
}

TEST_CASE("unstructured meshes are recognised by what they are: FVCOM converted, UGRID refused") {
    const TemporaryFolder folder;
    {
        // FVCOM's layout: nodes, elements, triangles, sigma layers.
        NetcdfBuilder nc(folder.path("fvcom.nc"));
        nc.dim("time", 1).dim("node", 4).dim("nele", 2).dim("siglay", 2).dim("three", 3);
        nc.var("lon", NC_FLOAT, {"node"}, {-70.0, -69.9, -70.0, -69.9}, {{"units", "degrees_east"}});
        nc.var("lat", NC_FLOAT, {"node"}, {42.0, 42.0, 42.1, 42.1}, {{"units", "degrees_north"}});
        nc.var("lonc", NC_FLOAT, {"nele"}, {-69.97, -69.93});
        nc.var("latc", NC_FLOAT, {"nele"}, {42.03, 42.07});
        nc.var("nv", NC_INT, {"three", "nele"}, {1, 2, 2, 4, 3, 3});
        nc.var("siglay", NC_FLOAT, {"siglay", "node"}, {-0.25, -0.25, -0.25, -0.25, -0.75, -0.75, -0.75, -0.75});
        nc.var("u", NC_FLOAT, {"time", "siglay", "nele"}, {0.1, 0.2, 0.1, 0.2}, {{"units", "m s-1"}});
        nc.var("v", NC_FLOAT, {"time", "siglay", "nele"}, {0.0, 0.1, 0.0, 0.1}, {{"units", "m s-1"}});
    }
    // FVCOM goes to its converter (fvcom_mesh_test.cpp), which says what this one lacks.
    CHECK_THROWS_WITH_AS(open(folder.path("fvcom.nc")), doctest::Contains("fvcom.nc: FVCOM mesh: no seabed depth ('h')"), InputError);
    {
        NetcdfBuilder nc(folder.path("ugrid.nc"));
        nc.dim("time", 1).dim("nMesh2_face", 2);
        nc.var("Mesh2", NC_INT, {}, {0.0}, {{"cf_role", "mesh_topology"}, {"topology_dimension", "2"}});
        nc.var("u", NC_FLOAT, {"time", "nMesh2_face"}, {0.1, 0.2}, {{"mesh", "Mesh2"}, {"location", "face"}});
    }
    CHECK_THROWS_WITH_AS(open(folder.path("ugrid.nc")), doctest::Contains("UGRID unstructured mesh (mesh topology variable 'Mesh2')"),
                         InputError);
}
