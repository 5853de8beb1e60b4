// Fixture -> netCDF -> tiles -> onboard reader, against the analytic flow;
// and the codec on its own, against random content.
#include <doctest/doctest.h>

#include <algorithm>

#include <random>

#include "analytic_flow.hpp"
#include "fixture_writer.hpp"
#include "flow_comparison.hpp"
#include "ingest/forecast_source.hpp"
#include "glidepath/tile_format.hpp"
#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"

using namespace glidepath;

namespace {

constexpr double kResolutionDeg = 0.05;
constexpr double kHalfStep = 0.5 / 512.0;  // half the default quantum, m/s

struct RoundTrip {
    LoadedTile loaded;
    fixtures::AnalyticFlow flow;
};

RoundTrip round_trip(const fixtures::FlowParameters& parameters, const std::string& folder, ResampleMethod method,
                     const fixtures::FixtureEncoding& encoding = {}, double step_h = 3.0, double spacing_m = 3000.0) {
    const fixtures::AnalyticFlow flow(parameters, fixtures::FixtureBox{});
    fixtures::FixtureGrid grid;
    grid.resolution_deg = kResolutionDeg;
    grid.duration_h = 12.0;
    grid.step_h = step_h;
    const std::string path = folder + "/" + fixtures::flow_kind_name(parameters.kind) + ".nc";
    fixtures::write_fixture(path, flow, grid, encoding, "round-trip test");
    const ForecastSource source = open_forecast({path}, {});
    TileRequest request;
    request.spacing_m = spacing_m;
    request.method = method;
    request.depth_max_m = 200.0;
    TileBuildReport report;
    return RoundTrip{load_tile_bytes(encode_tile(build_tile(source, request, report)), path), flow};
}

fixtures::FlowParameters flow_parameters(fixtures::FlowKind kind) {
    fixtures::FlowParameters p;
    p.kind = kind;
    p.speed_m_s = 0.3;
    p.direction_deg = 135.0;
    return p;
}

}  // namespace

TEST_CASE("flows that bilinear resampling reproduces exactly come back to quantisation accuracy") {
    const test::TemporaryFolder folder;
    for (fixtures::FlowKind kind : {fixtures::FlowKind::uniform, fixtures::FlowKind::shear, fixtures::FlowKind::depth_shear}) {
        const RoundTrip trip = round_trip(flow_parameters(kind), folder.path(), ResampleMethod::bilinear);
        const test::FlowComparison c = test::compare_with_flow(trip.loaded.tile, trip.flow, kResolutionDeg);
        CAPTURE(fixtures::flow_kind_name(kind));
        CHECK(c.compared > 50000);
        CHECK(c.worst_m_s <= kHalfStep + 1e-6);  // + float32 storage in the fixture
    }
}

TEST_CASE("curved flows come back within the stated resampling error") {
    const test::TemporaryFolder folder;
    const double h_m = kResolutionDeg * 111195.0;  // source spacing in latitude
    // Jets: bilinear error <= h^2/8 |f''| with |f''| <= 2U/w^2.
    const double jet_bound = h_m * h_m / 8 * 2 * 0.3 / (15000.0 * 15000.0);
    // Double gyre over the 222 x 167 km box: |f''| <= U pi^2 (1/H^2 + 4/W^2) per axis, both axes.
    const double gyre_bound = h_m * h_m / 8 * 0.3 * 9.87 * 2 * (1 / (167e3 * 167e3) + 4 / (222e3 * 222e3)) * 2;
    struct Case {
        fixtures::FlowKind kind;
        double bound_m_s;
    };
    for (const Case c : {Case{fixtures::FlowKind::jet, jet_bound}, Case{fixtures::FlowKind::tidal_jet, jet_bound},
                         Case{fixtures::FlowKind::double_gyre, gyre_bound}}) {
        const RoundTrip trip = round_trip(flow_parameters(c.kind), folder.path(), ResampleMethod::bilinear, {}, 1.0);
        const test::FlowComparison comparison = test::compare_with_flow(trip.loaded.tile, trip.flow, kResolutionDeg);
        CAPTURE(fixtures::flow_kind_name(c.kind));
        CAPTURE(c.bound_m_s);
        CHECK(comparison.compared > 50000);
        CHECK(comparison.worst_m_s <= c.bound_m_s + kHalfStep + 1e-6);
    }
}

TEST_CASE("bicubic resampling is closer than bilinear on a jet, and nearest is exact on uniform flow") {
    const test::TemporaryFolder folder;
    const auto jet = flow_parameters(fixtures::FlowKind::jet);
    const test::FlowComparison bilinear = test::compare_with_flow(
        round_trip(jet, folder.path(), ResampleMethod::bilinear).loaded.tile, fixtures::AnalyticFlow(jet, {}), kResolutionDeg);
    const test::FlowComparison bicubic = test::compare_with_flow(
        round_trip(jet, folder.path(), ResampleMethod::bicubic).loaded.tile, fixtures::AnalyticFlow(jet, {}), kResolutionDeg);
    MESSAGE("jet: bilinear rms " << bilinear.rms_m_s() * 1000 << " mm/s (worst " << bilinear.worst_m_s * 1000
                                 << "), bicubic rms " << bicubic.rms_m_s() * 1000 << " mm/s (worst "
                                 << bicubic.worst_m_s * 1000 << "; falls back to bilinear beside land)");
    CHECK(bicubic.rms_m_s() < 0.5 * bilinear.rms_m_s());
    const auto uniform = flow_parameters(fixtures::FlowKind::uniform);
    const RoundTrip nearest = round_trip(uniform, folder.path(), ResampleMethod::nearest);
    CHECK(test::compare_with_flow(nearest.loaded.tile, nearest.flow, kResolutionDeg).worst_m_s <= kHalfStep + 1e-6);
}

TEST_CASE("packed int16 sources and 0-360 longitudes convert to the same currents") {
    const test::TemporaryFolder folder;
    fixtures::FixtureEncoding packed;
    packed.packed_int16 = true;
    packed.longitudes_0_360 = true;
    const RoundTrip trip = round_trip(flow_parameters(fixtures::FlowKind::shear), folder.path(), ResampleMethod::bilinear, packed);
    const test::FlowComparison c = test::compare_with_flow(trip.loaded.tile, trip.flow, kResolutionDeg);
    CHECK(c.compared > 50000);
    CHECK(c.worst_m_s <= kHalfStep + 0.0005 + 1e-6);  // the source itself is rounded to 1 mm/s
    CHECK(trip.loaded.tile.header.projection_lon0_deg == doctest::Approx(-51.0));
}

TEST_CASE("depth and time windows keep the levels and steps inside plus one beyond each bound") {
    const test::TemporaryFolder folder;
    const fixtures::AnalyticFlow flow(flow_parameters(fixtures::FlowKind::tidal_jet), fixtures::FixtureBox{});
    fixtures::FixtureGrid grid;
    grid.duration_h = 24;
    grid.step_h = 3;
    fixtures::write_fixture(folder.path("f.nc"), flow, grid, {}, "windows");
    const ForecastSource source = open_forecast({folder.path("f.nc")}, {});
    TileRequest request;
    request.spacing_m = 10000.0;
    request.depth_min_m = 15.0;
    request.depth_max_m = 120.0;
    request.time_start_utc_s = 1704067200 + 4 * 3600;
    request.time_end_utc_s = 1704067200 + 9 * 3600;
    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    CHECK(content.depths_m == std::vector<float>{10, 20, 50, 100, 150});
    CHECK(content.times_utc_s == std::vector<std::int64_t>{1704067200 + 3 * 3600, 1704067200 + 6 * 3600,
                                                           1704067200 + 9 * 3600});
    request.depth_min_m = 10.0;
    request.depth_max_m = 100.0;
    CHECK(build_tile(source, request, report).depths_m == std::vector<float>{10, 20, 50, 100});
    request.time_start_utc_s = 1804067200;
    request.time_end_utc_s = 1804067200 + 3600;
    CHECK_THROWS_WITH_AS(build_tile(source, request, report), doctest::Contains("misses the forecast"), InputError);
}

TEST_CASE("the codec reproduces arbitrary content exactly") {
    std::mt19937 random(2024);
    for (int trial = 0; trial < 12; ++trial) {
        TileContent c;
        c.nx = 1 + random() % 40;
        c.ny = 1 + random() % 40;
        c.block_cells = static_cast<std::uint16_t>(1 + random() % 20);
        const std::size_t nz = 1 + random() % 5, nt = 1 + random() % 4;
        for (std::size_t z = 0; z < nz; ++z) c.depths_m.push_back(static_cast<float>(z * 10));
        for (std::size_t t = 0; t < nt; ++t) c.times_utc_s.push_back(1704067200 + static_cast<std::int64_t>(t) * 3600);
        c.spacing_m = 1000.0;
        c.projection_lat0_deg = 48.0;
        c.projection_lon0_deg = -51.0;
        c.valid_levels.resize(static_cast<std::size_t>(c.nx) * c.ny);
        for (auto& levels : c.valid_levels) levels = static_cast<std::uint8_t>(random() % 3 == 0 ? 0 : random() % (nz + 1));
        c.samples.assign(c.valid_levels.size() * nz * nt * 2, tile::kNoDataSample);
        const bool extreme = trial % 3 == 0;  // full-range noise stresses the escape code
        for (std::size_t t = 0; t < nt; ++t) {
            for (std::size_t z = 0; z < nz; ++z) {
                for (std::size_t y = 0; y < c.ny; ++y) {
                    for (std::size_t x = 0; x < c.nx; ++x) {
                        if (c.valid_levels[y * c.nx + x] <= z) continue;
                        for (std::size_t comp = 0; comp < 2; ++comp) {
                            const int value = extreme ? static_cast<int>(random() % 65535) - 32767
                                                      : static_cast<int>(100 * std::sin(0.3 * x + 0.2 * y + t) + random() % 5);
                            c.samples[tile::sample_index(t, z, y, x, comp, c.nx, c.ny, nz)] = static_cast<std::int16_t>(value);
                        }
                    }
                }
            }
        }
        const LoadedTile loaded = load_tile_bytes(encode_tile(c), "random content");
        CAPTURE(trial);
        REQUIRE(loaded.tile.header.cell_count() == c.valid_levels.size());
        REQUIRE(loaded.tile.header.sample_count() == c.samples.size());
        CHECK(std::equal(c.valid_levels.begin(), c.valid_levels.end(), loaded.tile.valid_levels));
        CHECK(std::equal(c.samples.begin(), c.samples.end(), loaded.tile.samples));
    }
}
