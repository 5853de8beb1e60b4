// The simulation harness on analytic oceans: truth equal to the forecast, and
// a truth whose jet the forecast misplaces.
#include <doctest/doctest.h>

#include "fixture_writer.hpp"
#include "ingest/forecast_source.hpp"
#include "sim/mission_simulation.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"

using namespace glidepath;

namespace {

LoadedTile flow_tile(const std::string& folder, const std::string& name, const fixtures::FlowParameters& p) {
    const fixtures::AnalyticFlow flow(p, fixtures::FixtureBox{});
    fixtures::FixtureGrid grid;
    grid.duration_h = 240;
    grid.step_h = 12;
    grid.depths_m = {0, 100, 200};
    fixtures::write_fixture(folder + "/" + name + ".nc", flow, grid, {}, "simulation test");
    const ForecastSource source = open_forecast({folder + "/" + name + ".nc"}, {});
    TileRequest request;
    request.region = GeoBox{47.6, -52.4, 48.9, -49.6};
    request.spacing_m = 3000;
    TileBuildReport report;
    return load_tile_bytes(encode_tile(build_tile(source, request, report)), name);
}

LoadedTile jet_tile(const std::string& folder, const std::string& name, double offset_km) {
    fixtures::FlowParameters p;
    p.kind = fixtures::FlowKind::jet;
    p.speed_m_s = 0.25;
    p.jet_offset_m = offset_km * 1000.0;
    p.island = false;
    p.bank = false;
    return flow_tile(folder, name, p);
}

// The same current everywhere: speed_m_s toward direction_deg.
LoadedTile uniform_tile(const std::string& folder, const std::string& name, double speed_m_s, double direction_deg) {
    fixtures::FlowParameters p;
    p.kind = fixtures::FlowKind::uniform;
    p.speed_m_s = speed_m_s;
    p.direction_deg = direction_deg;
    p.island = false;
    p.bank = false;
    return flow_tile(folder, name, p);
}

Mission jet_mission(double lat) {
    Mission m;
    m.start = GeoPosition{lat, -51.9};
    m.goal = GeoPosition{lat, -50.1};
    m.depart_utc_s = 1704067200;
    m.lattice_spacing_m = 3000;
    m.stencil_radius = 2;
    m.dive.climb_to_levels = 1;
    m.dive.dive_to_levels = 1;
    return m;
}

}  // namespace

TEST_CASE("with the truth equal to the forecast, the planned routes arrive as predicted") {
    const test::TemporaryFolder folder;
    const LoadedTile ocean = jet_tile(folder.path(), "ocean", 0.0);
    const MissionSimulation sim = simulate_mission(ocean, ocean, jet_mission(48.15), GliderModel{}, 20 * 86400.0);
    for (const ScenarioResult& s : sim.scenarios) REQUIRE_MESSAGE(s.outcome.arrived, s.name << ": " << s.outcome.stop_reason << " planned " << s.planned_travel_s << " last at " << s.outcome.track.back().x_m << "," << s.outcome.track.back().y_m << " surfacings " << s.outcome.surfacings);
    MESSAGE(simulation_table(sim));
    // The plan predicts the glider as it flies (surfacings, drift at the
    // surface, steering by the last dive's current), so the harness, with
    // its own integration of that rule, arrives within 2% of the plan's
    // prediction for the plan (b) and the truth's plan (d).
    for (std::size_t k : {1u, 3u}) {
        const SimulationOutcome& o = sim.scenarios[k].outcome;
        CAPTURE(sim.scenarios[k].name);
        CHECK(o.arrival_utc_s - sim.depart_utc_s == doctest::Approx(sim.scenarios[k].planned_travel_s).epsilon(0.02));
    }
    // The plan flown is never more than 1% slower than the straight line flown.
    CHECK(sim.scenarios[3].outcome.arrival_utc_s - sim.depart_utc_s <=
          1.01 * (sim.scenarios[0].outcome.arrival_utc_s - sim.depart_utc_s));
}

TEST_CASE("when the forecast misplaces the jet, replanning beats the plan and the truth's plan beats both") {
    const test::TemporaryFolder folder;
    const LoadedTile forecast = jet_tile(folder.path(), "forecast", 0.0);
    const LoadedTile truth = jet_tile(folder.path(), "truth", 20.0);  // the real jet is 20 km further north
    // Start and goal sit on the true jet's axis, 20 km north of the forecast's.
    const MissionSimulation sim = simulate_mission(forecast, truth, jet_mission(48.25 + 20.0 / 111.2), GliderModel{}, 20 * 86400.0);
    for (const ScenarioResult& s : sim.scenarios) REQUIRE_MESSAGE(s.outcome.arrived, s.name << ": " << s.outcome.stop_reason << " planned " << s.planned_travel_s << " last at " << s.outcome.track.back().x_m << "," << s.outcome.track.back().y_m << " surfacings " << s.outcome.surfacings);
    MESSAGE(simulation_table(sim));
    const auto travel = [&](std::size_t k) { return sim.scenarios[k].outcome.arrival_utc_s - sim.depart_utc_s; };
    CHECK(travel(2) < travel(1));           // (c) earlier than (b)
    CHECK(travel(3) <= travel(2) * 1.01);   // (d) no later than (c), within 1%
    // Each of (c)'s surfacings says what the replanner did and estimated.
    const std::vector<SurfacingRecord>& log = sim.scenarios[2].outcome.surfacing_log;
    REQUIRE_FALSE(log.empty());
    for (const SurfacingRecord& r : log) {
        CHECK((r.replan_note.rfind("planned", 0) == 0 || r.replan_note.rfind("kept", 0) == 0 ||
               r.replan_note.rfind("partial", 0) == 0 || r.replan_note.rfind("stale", 0) == 0 ||
               r.replan_note.rfind("no_target_left", 0) == 0));
    }
    CHECK(log.back().replan_note.find("dives=") != std::string::npos);
}

TEST_CASE("a forecast that admits no route is not launched: (b) and (c) do not arrive, (a) and (d) fly the truth") {
    const test::TemporaryFolder folder;
    // The forecast: 0.8 m/s westward everywhere, against a 0.3 m/s glider
    // bound east; the truth: calm.
    const LoadedTile forecast = uniform_tile(folder.path(), "forecast", 0.8, 270.0);
    const LoadedTile truth = uniform_tile(folder.path(), "truth", 0.0, 0.0);
    const MissionSimulation sim = simulate_mission(forecast, truth, jet_mission(48.15), GliderModel{}, 20 * 86400.0);
    REQUIRE(sim.scenarios.size() == 4);
    for (std::size_t k : {1u, 2u}) {
        CAPTURE(sim.scenarios[k].name);
        CHECK_FALSE(sim.scenarios[k].outcome.arrived);
        CHECK(sim.scenarios[k].outcome.stop_reason.rfind("not launched: the forecast admits no route (no route from", 0) == 0);
        CHECK(sim.scenarios[k].outcome.track.empty());
        CHECK(sim.scenarios[k].planned_travel_s == 0.0);
    }
    CHECK(sim.scenarios[0].outcome.arrived);
    CHECK(sim.scenarios[3].outcome.arrived);
    // 133 km in calm water at 0.3 m/s, surfacings included: about 5.5 days.
    CHECK(sim.scenarios[3].outcome.arrival_utc_s - sim.depart_utc_s == doctest::Approx(sim.scenarios[3].planned_travel_s).epsilon(0.02));
    MESSAGE(simulation_table(sim));
}
