// Land the forecast grid misses: Sable Island, 40 km of sand a kilometre
// wide that the Copernicus 1/12-degree file holds as one land cell, on the
// straight line of a crossing. Without the coastline the plan runs across
// it; with GSHHG (full resolution) the plan, the onboard replanner fed the
// mission plan file, and the harness's truth all keep to the water.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/utc_time.hpp"
#include "fixture_paths.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/gshhg_coastline.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "outputs/plan_outputs.hpp"
#include "plan/mission.hpp"
#include "plan/mission_planner.hpp"
#include "plan/onboard_mission_plan.hpp"
#include "replan/replanner.hpp"
#include "sim/mission_simulation.hpp"
#include "tiles/tile_frame.hpp"

using namespace glidepath;

namespace {

LoadedTile sable_tile() {
    const std::string cmems =
        test::shared_data_dir() + "/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc";
    REQUIRE_MESSAGE(std::filesystem::exists(cmems), "missing " << cmems << " (CI always has ../shared/data)");
    const ForecastSource source = open_forecast({cmems}, {});
    TileRequest request;
    request.region = GeoBox{43.3, -61.3, 44.6, -58.6};
    request.spacing_m = 2000;
    TileBuildReport report;
    return load_tile_bytes(encode_tile(build_tile(source, request, report)), "cmems");
}

Mission sable_crossing(const std::string& coastline) {
    Mission m;
    m.start = GeoPosition{43.93, -60.55};
    m.goal = GeoPosition{43.93, -59.35};
    m.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    m.speed_m_s = 0.3;
    m.coastline_source = coastline;
    return m;
}

// Sable Island's full-resolution shore in the tile's plane.
std::vector<std::vector<PlanePoint>> sable_shore(const TransverseMercator& frame) {
    const auto path = find_gshhg_file('f');
    REQUIRE_MESSAGE(path, "binned_GSHHS_f.nc not installed: run scripts/setup.sh (Debian gmt-gshhg-full)");
    const GshhgCoastline coast = read_gshhg_coastline(*path, GeoBox{43.8, -60.3, 44.1, -59.6});
    std::vector<std::vector<PlanePoint>> lines;
    for (const CoastlinePiece& piece : coast.pieces) {
        lines.emplace_back();
        for (const GeoPosition& g : piece.points) lines.back().push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
    }
    REQUIRE(lines.size() >= 2);
    return lines;
}

// The least distance from a polyline (sampled every 20 m) to the shore.
double nearest_to_shore(const std::vector<PlanePoint>& track, const std::vector<std::vector<PlanePoint>>& shore) {
    double nearest = 1e300;
    for (std::size_t k = 1; k < track.size(); ++k) {
        const PlanePoint a = track[k - 1], b = track[k];
        const int n = static_cast<int>(distance(a, b) / 20.0) + 1;
        for (int s = 0; s <= n; ++s) {
            const PlanePoint p{a.x_m + (b.x_m - a.x_m) * s / n, a.y_m + (b.y_m - a.y_m) * s / n};
            for (const auto& line : shore) {
                for (std::size_t e = 0; e + 1 < line.size(); ++e) {
                    nearest = std::fmin(nearest, segment_box_distance(line[e], line[e + 1], p.x_m, p.y_m, p.x_m, p.y_m));
                }
            }
        }
    }
    return nearest;
}

std::vector<PlanePoint> route_points(const PlannedMission& plan) {
    std::vector<PlanePoint> points;
    for (const RouteWaypoint& w : plan.route) points.push_back(w.plan.position);
    return points;
}

}  // namespace

TEST_CASE("Sable Island, one forecast cell: crossed without the coastline; the plan, the replanner and the harness go around it with GSHHG" *
          doctest::test_suite("shared_data")) {
    const LoadedTile tile = sable_tile();
    const TransverseMercator frame = tile_frame(tile.tile.header);
    const std::vector<std::vector<PlanePoint>> shore = sable_shore(frame);

    const Mission without_coast = sable_crossing("none");
    const MissionField field(tile, without_coast);
    const PlannedMission crossing = plan_mission(tile, field, without_coast);
    REQUIRE(crossing.search.status == PlanStatus::reached);
    CHECK_FALSE(crossing.coastline.used);
    const double crossing_nearest = nearest_to_shore(route_points(crossing), shore);
    MESSAGE("without the coastline the route comes within " << crossing_nearest << " m of Sable's shore");
    CHECK(crossing_nearest < 20.0);  // across it

    const Mission with_coast = sable_crossing("f");
    PlannedMission plan = plan_mission(tile, field, with_coast);
    relink(plan);
    REQUIRE(plan.search.status == PlanStatus::reached);
    REQUIRE(plan.coastline.used);
    CHECK(plan.coastline.resolution == 'f');
    CHECK(plan.coastline.clearance_m == kDefaultCoastlineClearanceM);
    const double planned_nearest = nearest_to_shore(route_points(plan), shore);
    MESSAGE("with it, " << planned_nearest << " m; arrival " << format_duration(plan.route.back().plan.arrival_utc_s - *with_coast.depart_utc_s)
                        << " against " << format_duration(crossing.route.back().plan.arrival_utc_s - *with_coast.depart_utc_s));
    CHECK(planned_nearest >= plan.coastline.clearance_m - 1.0);
    CHECK_FALSE(plan.straight_line_time_s.has_value());  // the straight line crosses it: impassable
    // The goto lists' legs too, commanded points included.
    for (const GotoList& list : plan.goto_lists) {
        std::vector<PlanePoint> legs;
        for (const RouteWaypoint& w : list.waypoints) legs.push_back(w.steered_position());
        CHECK(nearest_to_shore(legs, shore) > 0.5 * plan.coastline.clearance_m);
    }

    // The mission plan file carries the coastline; the replanner keeps clear of it.
    const test::TemporaryFolder folder;
    write_plan_outputs(folder.path(), plan, tile, field, PlanContext{"cmems", "test", 0});
    std::ifstream gpm(folder.path("mission_plan.gpm"));
    const std::string text((std::istreambuf_iterator<char>(gpm)), std::istreambuf_iterator<char>());
    std::vector<GeoPoint> geo(50000);
    std::vector<std::uint32_t> starts(5001);
    GeoPolylines lines{geo.data(), geo.size(), starts.data(), 5000};
    MissionPlanFile plan_file;
    REQUIRE(parse_mission_plan(text.data(), text.size(), plan_file, &lines).ok());
    CHECK(plan_file.coastline_clearance_m == plan.coastline.clearance_m);
    CHECK(lines.point_count == plan.coastline.plane_points.size());
    CHECK(lines.line_count == plan.coastline.line_count());
    CHECK(std::string(plan_file.coastline_source) == "GSHHG-2.3.7-f");
    std::vector<PlanePoint> plane;
    for (std::size_t k = 0; k < lines.point_count; ++k) plane.push_back(frame.forward(geo[k]));
    const Coastline coast{plane.data(), starts.data(), lines.line_count, plan_file.coastline_clearance_m + plan_file.coastline_tolerance_m};

    std::vector<std::uint8_t> memory(Replanner::required_bytes(plan_file));
    Replanner replanner;
    REQUIRE(replanner.setup(memory.data(), memory.size(), plan_file) == Status::ok);
    SurfacingState state;  // a fix north of the island (carried there), its next target south-east of it
    state.time_utc_s = *with_coast.depart_utc_s + 12 * 3600.0;
    state.lat_deg = 43.99;
    state.lon_deg = -60.05;
    const auto replanned_route = [&](const Coastline* keep_clear) {
        replanner.set_coastline(keep_clear);
        const ReplanResult r = replanner.replan(tile.tile, plan_file, state);
        REQUIRE((r.status == ReplanStatus::planned || r.status == ReplanStatus::partial));
        std::vector<PlanePoint> route{frame.forward(GeoPoint{state.lat_deg, state.lon_deg})};
        for (std::size_t k = 0; k < r.waypoint_count; ++k) route.push_back(r.waypoints[k].position);
        return route;
    };
    const double replan_blind = nearest_to_shore(replanned_route(nullptr), shore);
    const double replan_clear = nearest_to_shore(replanned_route(&coast), shore);
    MESSAGE("onboard replan: without the coastline " << replan_blind << " m from the shore, with it " << replan_clear << " m");
    CHECK(replan_blind < 20.0);
    CHECK(replan_clear >= plan_file.coastline_clearance_m - 1.0);

    // The harness: truth (here the forecast itself) runs aground on the
    // coastline; the straight line does, the plans do not.
    const MissionSimulation sim = simulate_mission(tile, tile, with_coast, GliderModel{}, 10 * 86400.0);
    REQUIRE(sim.scenarios.size() == 4);
    CHECK_FALSE(sim.scenarios[0].outcome.arrived);
    CHECK(sim.scenarios[0].outcome.stop_reason == "ran aground");
    for (std::size_t k = 1; k < 4; ++k) {
        INFO(sim.scenarios[k].name << ": " << sim.scenarios[k].outcome.stop_reason);
        CHECK(sim.scenarios[k].outcome.arrived);
    }
}
