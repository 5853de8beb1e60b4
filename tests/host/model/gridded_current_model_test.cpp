#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "fixture_writer.hpp"
#include "ingest/tile_builder.hpp"
#include "model/gridded_current_model.hpp"
#include "host/netcdf_builder.hpp"
#include "onboard/synthetic_tile.hpp"
#include "search/planner.hpp"
#include "ocean/tile_current_model.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

fixtures::AnalyticFlow flow(fixtures::FlowKind kind, double speed = 0.3) {
    fixtures::FlowParameters p;
    p.kind = kind;
    p.speed_m_s = speed;
    return fixtures::AnalyticFlow(p, fixtures::FixtureBox{});
}

// Root-mean-square error against the truth over random water points.
double rms_error(const CurrentField& model, const PlaneField& truth, double t_max_s, int samples = 4000) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> ux(-60e3, 60e3), uy(-50e3, 50e3), ud(0, 200), ut(0, t_max_s);
    double sum = 0.0;
    int counted = 0;
    for (int k = 0; k < samples; ++k) {
        const double x = ux(random), y = uy(random), d = ud(random), t = ut(random);
        const PlaneCurrent e = truth(x, y, d, t);
        const CurrentSample c = model.sample(x, y, d, t);
        if (!e.water || !has_current(c.status)) continue;
        sum += (c.u_m_s - e.u_m_s) * (c.u_m_s - e.u_m_s) + (c.v_m_s - e.v_m_s) * (c.v_m_s - e.v_m_s);
        counted += 2;
    }
    return std::sqrt(sum / counted);
}

}  // namespace

TEST_CASE("host bilinear/linear/linear on a tile gives the onboard model's answers") {
    const SyntheticTile s = make_synthetic_tile(60, 50, 2000.0, {0, 20, 50, 100, 200}, 0, 3600, 6,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre)));
    const TileCurrentModel onboard(s.tile, InterpolationMethods{});
    const GriddedCurrents grid = gridded_currents_from_tile(s.tile);
    const GriddedCurrentModel host(grid, HostInterpolation{});
    std::mt19937 random(5);
    std::uniform_real_distribution<double> ux(-62e3, 62e3), uy(-52e3, 52e3), ud(0, 250), ut(-3600, 6 * 3600);
    for (int k = 0; k < 2000; ++k) {
        const double x = ux(random), y = uy(random), d = ud(random), t = ut(random);
        const CurrentSample a = onboard.sample(x, y, d, t), b = host.sample(x, y, d, t);
        REQUIRE(a.status == b.status);
        if (!has_current(a.status)) continue;
        CHECK(b.u_m_s == doctest::Approx(a.u_m_s).epsilon(1e-9).scale(1.0));
        CHECK(b.v_m_s == doctest::Approx(a.v_m_s).epsilon(1e-9).scale(1.0));
    }
    CHECK(host.seabed_depth_m(0, 0) == onboard.seabed_depth_m(0, 0));
}

TEST_CASE("higher-order methods are closer to the analytic flow than the onboard ones") {
    // Tidal jet, hourly steps: time interpolation dominates the error.
    const fixtures::AnalyticFlow tide = flow(fixtures::FlowKind::tidal_jet);
    const PlaneField truth = plane_field_of(tide);
    const SyntheticTile s = make_synthetic_tile(70, 60, 2000.0, {0, 50, 100, 200}, 0, 3600, 37, truth);
    const GriddedCurrents grid = gridded_currents_from_tile(s.tile);
    const double linear = rms_error(GriddedCurrentModel(grid, HostInterpolation{}), truth, 33 * 3600);
    const double cubic = rms_error(
        GriddedCurrentModel(grid, HostInterpolation{ResampleMethod::bicubic, AxisMethod::linear, AxisMethod::cubic}), truth,
        33 * 3600);
    const double akima = rms_error(
        GriddedCurrentModel(grid, HostInterpolation{ResampleMethod::bicubic, AxisMethod::linear, AxisMethod::akima}), truth,
        33 * 3600);
    MESSAGE("tidal jet, hourly: rms error linear " << linear * 1000 << " mm/s, cubic " << cubic * 1000
                                                       << " mm/s, Akima " << akima * 1000 << " mm/s");
    CHECK(cubic < 0.5 * linear);
    CHECK(akima < linear);
}

TEST_CASE("straight from netCDF the host model is not quantised") {
    const TemporaryFolder folder;
    fixtures::FlowParameters p;
    p.kind = fixtures::FlowKind::uniform;
    p.speed_m_s = 0.2345678;
    p.direction_deg = 0.0;  // due north: v only, u from the meridian convergence
    const fixtures::AnalyticFlow uniform(p, fixtures::FixtureBox{});
    fixtures::FixtureGrid fixture_grid;
    fixture_grid.duration_h = 6;
    fixtures::write_fixture(folder.path("u.nc"), uniform, fixture_grid, {}, "test");
    const ForecastSource source = open_forecast({folder.path("u.nc")}, {});
    TileRequest request;
    request.spacing_m = 5000;
    request.depth_max_m = 100;
    const GriddedCurrents grid = gridded_currents_from_forecast(source, request);
    const GriddedCurrentModel model(grid, HostInterpolation{});
    const CurrentSample c = model.sample(0, 0, 10, grid.times_utc_s[0] + 100);
    REQUIRE(c.status == SampleStatus::ok);
    CHECK(std::hypot(c.u_m_s, c.v_m_s) == doctest::Approx(0.2345678).epsilon(1e-6));  // float32 storage, no 1/512 steps
}

TEST_CASE("A* equals Dijkstra on a bicubic field that overshoots its grid's largest current") {
    // A jet with a sharp edge: bicubic sampling rings past 0.4 m/s beside it,
    // so a bound taken from the grid alone would not be admissible.
    const SyntheticTile s = make_synthetic_tile(41, 31, 2000.0, {0, 200}, 0, 3600, 6, [](double, double y, double, double t) {
        return PlaneCurrent{std::fabs(y) < 5000 ? 0.4 : -0.1, t > 7200 ? 0.1 : -0.1, true};
    });
    const GriddedCurrents grid = gridded_currents_from_tile(s.tile);
    const GriddedCurrentModel model(grid, HostInterpolation{ResampleMethod::bicubic, AxisMethod::linear, AxisMethod::cubic});
    const double grid_max_m_s = std::hypot(0.4, 0.1);
    double sampled_max_m_s = 0.0;
    std::mt19937 random(17);
    std::uniform_real_distribution<double> x(-38000, 38000), y(-28000, 28000), t(0, 5 * 3600);
    for (int k = 0; k < 20000; ++k) {
        const CurrentSample c = model.sample(x(random), y(random), 10, t(random));
        if (c.status == SampleStatus::ok) sampled_max_m_s = std::fmax(sampled_max_m_s, std::hypot(c.u_m_s, c.v_m_s));
    }
    MESSAGE("grid max " << grid_max_m_s << " m/s, sampled max " << sampled_max_m_s << ", bound " << model.speed_bound_m_s());
    CHECK(sampled_max_m_s > grid_max_m_s * 1.01);  // the overshoot this test is about is there
    CHECK(model.speed_bound_m_s() >= sampled_max_m_s);

    DiveProfileSet profiles;
    profiles.set_single(DiveProfile{0, 100});
    PlanRequest r;
    r.start = PlanePoint{-30000, -20000};
    r.goal = PlanePoint{30000, 20000};
    r.region_min = PlanePoint{-36000, -26000};
    r.region_max = PlanePoint{36000, 26000};
    r.lattice_spacing_m = 1500;
    r.profiles = &profiles;
    PlannerCapacity capacity;
    const std::uint32_t mask_cells = 4 * 40000;
    std::vector<std::uint8_t> memory(Planner::required_bytes(capacity)), space_memory(PlanningSpace::required_bytes(mask_cells));
    Planner planner;
    PlanningSpace space;
    REQUIRE(planner.setup(memory.data(), memory.size(), capacity) == Status::ok);
    REQUIRE(space.setup(space_memory.data(), space_memory.size(), mask_cells) == Status::ok);
    std::vector<PlanWaypoint> path(4096);
    r.algorithm = SearchAlgorithm::dijkstra;
    REQUIRE(space.build(model, r) == SpaceStatus::ready);
    const PlanResult dijkstra = planner.plan(space, path.data(), path.size());
    r.algorithm = SearchAlgorithm::astar;
    REQUIRE(space.build(model, r) == SpaceStatus::ready);
    const PlanResult astar = planner.plan(space, path.data(), path.size());
    REQUIRE(dijkstra.status == PlanStatus::reached);
    REQUIRE(astar.status == PlanStatus::reached);
    CHECK(astar.arrival_utc_s == doctest::Approx(dijkstra.arrival_utc_s).epsilon(1e-12));
    CHECK(astar.expansions < dijkstra.expansions);
}
