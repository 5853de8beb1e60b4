// Whole missions on the host: the demo mission end to end with every output
// read back, and a real-data crossing on the Copernicus file re-simulated
// from the goto files it wrote.
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/utc_time.hpp"
#include "base/gliderdos_files.hpp"
#include "replan/replan_inputs.hpp"
#include "replan/replanner.hpp"
#include "fixture_paths.hpp"
#include "fixture_writer.hpp"
#include "ingest/forecast_source.hpp"
#include "common/input_error.hpp"
#include "plan/mission.hpp"
#include "plan/flown_plan.hpp"
#include "plan/mission_planner.hpp"
#include "plan/onboard_mission_plan.hpp"
#include "plan/pilot_goto_list.hpp"
#include "host/netcdf_builder.hpp"
#include "tiles/tile_frame.hpp"
#include "outputs/plan_outputs.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"

using namespace glidepath;

namespace {

nlohmann::json read_json(const std::string& path) {
    std::ifstream stream(path);
    REQUIRE_MESSAGE(stream.good(), "missing " << path);
    return nlohmann::json::parse(stream);  // throws on malformed JSON
}

// The demo forecast (as scripts/demo.sh makes it), converted in memory;
// shorter than the demo's ten days with `duration_h`.
LoadedTile demo_tile(const std::string& folder, double duration_h = 240) {
    fixtures::FlowParameters p;
    p.kind = fixtures::FlowKind::tidal_jet;
    p.speed_m_s = 0.35;
    const fixtures::AnalyticFlow flow(p, fixtures::FixtureBox{});
    fixtures::FixtureGrid grid;
    grid.duration_h = duration_h;
    grid.step_h = 3;
    fixtures::write_fixture(folder + "/demo.nc", flow, grid, {}, "plan test");
    const ForecastSource source = open_forecast({folder + "/demo.nc"}, {});
    TileRequest request;
    request.region = GeoBox{47.6, -52.4, 48.9, -49.6};
    request.depth_max_m = 200;
    TileBuildReport report;
    return load_tile_bytes(encode_tile(build_tile(source, request, report)), "demo");
}

// The Labrador shelf of the Copernicus file in ../shared/data, on a 2 km tile.
LoadedTile labrador_shelf_tile() {
    const std::string cmems =
        test::shared_data_dir() + "/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc";
    REQUIRE_MESSAGE(std::filesystem::exists(cmems), "missing " << cmems << " (CI always has ../shared/data)");
    const ForecastSource source = open_forecast({cmems}, {});
    TileRequest request;
    request.region = GeoBox{52.4, -56.2, 55.1, -51.8};
    request.spacing_m = 2000;
    TileBuildReport report;
    return load_tile_bytes(encode_tile(build_tile(source, request, report)), "cmems");
}

}  // namespace

TEST_CASE("the demo mission plans end to end and every output reads back") {
    const test::TemporaryFolder folder;
    const LoadedTile tile = demo_tile(folder.path());
    const Mission mission = read_mission_file(test::fixtures_dir() + "/demo/mission.toml");
    const MissionField field(tile, mission);
    const PlannedMission plan = plan_mission(tile, field, mission);
    REQUIRE(plan.search.status == PlanStatus::reached);
    const std::string out = folder.path("out");
    std::filesystem::create_directory(out);
    write_plan_outputs(out, plan, tile, field, PlanContext{"demo.nc", "test", 0});

    const nlohmann::json json = read_json(out + "/plan.json");
    CHECK(json["status"] == "reached");
    CHECK(json["departure"] == "2024-01-01T00:00:00Z");
    CHECK(json["travel_time_s"].get<double>() > 0);
    CHECK(json["waypoints"].size() == plan.route.size());
    CHECK(json["waypoints_unsmoothed"].get<std::size_t>() > json["waypoints"].size());
    CHECK(json["waypoints"][0]["lat"].get<double>() == doctest::Approx(47.90));
    CHECK(json["straight_line"]["length_m"].get<double>() > 150000);
    // The straight line's time is a number exactly when the plan could cost
    // it as one leg (null when impassable, as the demo's is), and then it is
    // the plan's own costing and slower than the plan.
    REQUIRE(json["straight_line"].contains("travel_time_s"));
    CHECK(json["straight_line"]["travel_time_s"].is_null() == !plan.straight_line_time_s.has_value());
    if (plan.straight_line_time_s) {
        CHECK(json["straight_line"]["travel_time_s"].get<double>() == doctest::Approx(*plan.straight_line_time_s));
        CHECK(json["travel_time_s"].get<double>() < *plan.straight_line_time_s);
    }
    CHECK(json["straight_line"]["travel_time_no_current_s"].get<double>() ==
          doctest::Approx(json["straight_line"]["length_m"].get<double>() / plan.mission.speed_m_s));
    CHECK(json["settings"]["graph"]["directions"] == 32);
    CHECK(json["used_forecast_beyond_its_end"] == false);  // 7.8 days on a 10-day forecast
    CHECK(json["forecast_held_from_waypoint"].is_null());
    CHECK(onboard_mission_plan(plan).forecast_hold_s == 0.0);  // so the replanner refuses a stale tile
    // The replanner's error flights fly the plan's estimate errors.
    const MissionPlanFile onboard_file = onboard_mission_plan(plan);
    CHECK(onboard_file.estimate_errors.dr_speed_error_fraction == plan.mission.estimate_errors.dr_speed_error_fraction);
    CHECK(onboard_file.estimate_errors.compass_bias_deg == plan.mission.estimate_errors.compass_bias_deg);
    CHECK(onboard_file.estimate_errors.surface_drift_in_dac_fraction ==
          plan.mission.estimate_errors.surface_drift_in_dac_fraction);
    CHECK(json["flight"]["list_when_wpt_dist_m"] == plan.switch_radius_m());
    CHECK(json["projection"]["proj"].get<std::string>().find("+proj=tmerc") == 0);
    CHECK_FALSE(json["subordinate_targets"].empty());

    const nlohmann::json geo = read_json(out + "/route.geojson");
    CHECK(geo["type"] == "FeatureCollection");
    CHECK(geo["features"][0]["geometry"]["coordinates"].size() == plan.route.size());
    CHECK(geo["features"][0]["geometry"]["coordinates"][0][0].get<double>() == doctest::Approx(-52.20));  // lon first

    // Goto lists: at most 8 waypoints each, together the whole route after
    // the start, read back to the points they command (the planned ones, or
    // where displaced the commanded ones) to 1e-4 minutes.
    std::vector<GeoPosition> read_back;
    std::string goto_text;
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        const std::string file = out + "/goto_l" + std::to_string(10 + k) + ".ma";
        const std::vector<GeoPosition> list = read_goto_file(file);
        CHECK(list.size() <= 8);
        CHECK(std::filesystem::exists(out + "/yo" + std::to_string(10 + k) + ".ma"));
        read_back.insert(read_back.end(), list.begin(), list.end());
        std::ifstream stream(file);
        goto_text += std::string(std::istreambuf_iterator<char>(stream), {});
    }
    REQUIRE(read_back.size() == plan.route.size() - 1);
    std::size_t displaced = 0;
    for (std::size_t k = 0; k < read_back.size(); ++k) {
        const RouteWaypoint& w = plan.route[k + 1];
        const GeoPosition commanded = w.commanded ? *w.commanded : w.geo;
        displaced += w.commanded ? 1 : 0;
        CHECK(std::fabs(read_back[k].lat_deg - commanded.lat_deg) * 60 <= 1e-4);
        CHECK(std::fabs(read_back[k].lon_deg - commanded.lon_deg) * 60 <= 1e-4);
    }
    // Each displaced line names the planned point it stands for; plan.json
    // carries both.
    std::size_t named = 0;
    for (std::size_t at = goto_text.find("commanded for planned point"); at != std::string::npos;
         at = goto_text.find("commanded for planned point", at + 1)) {
        ++named;
    }
    CHECK(displaced > 0);  // the demo through its tide: the glider is carried off points it aims at
    CHECK(named == displaced);
    std::size_t json_commanded = 0;
    for (const auto& w : json["waypoints"]) json_commanded += w.contains("commanded") ? 1 : 0;
    CHECK(json_commanded == displaced);
    // The restricted area in the mission is respected by every leg.
    const PlanRequest& r = plan.request;
    REQUIRE(plan.areas.size() == 1);
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        for (int s = 0; s <= 100; ++s) {
            const double f = s / 100.0;
            const PlanePoint p{plan.route[k - 1].plan.position.x_m + f * (plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m),
                               plan.route[k - 1].plan.position.y_m + f * (plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m)};
            const PlanePoint* v = plan.areas[0].vertices;
            double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
            for (std::size_t i = 0; i < 4; ++i) {
                xmin = std::fmin(xmin, v[i].x_m), xmax = std::fmax(xmax, v[i].x_m);
                ymin = std::fmin(ymin, v[i].y_m), ymax = std::fmax(ymax, v[i].y_m);
            }
            const bool inside = p.x_m > xmin + 300 && p.x_m < xmax - 300 && p.y_m > ymin + 300 && p.y_m < ymax - 300;
            CHECK_FALSE(inside);
        }
    }
    (void)r;
    CHECK(plan_summary(plan).find("straight line, no current") != std::string::npos);
}

TEST_CASE("GliderDOS coordinates are degrees and decimal minutes, negative west and south") {
    CHECK(gliderdos_coordinate(-52.508333333, true) == "-5230.5000");
    CHECK(gliderdos_coordinate(44.6560, false) == "4439.3600");
    CHECK(gliderdos_coordinate(-124.102, true) == "-12406.1200");
    CHECK(gliderdos_coordinate(-0.5, false) == "-030.0000");
    CHECK(gliderdos_coordinate(10.999999999, false) == "1100.0000");
    CHECK(parse_gliderdos_coordinate("-5230.5000") == doctest::Approx(-52.508333333));
    CHECK(parse_gliderdos_coordinate("4439.36") == doctest::Approx(44.656));
    CHECK(format_duration(7 * 86400 + 4 * 3600 + 48 * 60 + 11) == "07:04:48:11");
}

TEST_CASE("a 210 km Labrador-shelf crossing on the Copernicus forecast: its goto files fly to the planned arrival within 0.5%" * doctest::test_suite("shared_data")) {
    const LoadedTile tile = labrador_shelf_tile();
    Mission mission;
    mission.start = GeoPosition{53.0, -55.0};
    mission.goal = GeoPosition{54.5, -53.0};
    mission.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    const MissionField field(tile, mission);
    const PlannedMission plan = plan_mission(tile, field, mission);
    REQUIRE(plan.search.status == PlanStatus::reached);
    CHECK(plan.straight_line_length_m == doctest::Approx(210000).epsilon(0.03));
    const test::TemporaryFolder folder;
    write_plan_outputs(folder.path(), plan, tile, field, PlanContext{"cmems", "test", 0});
    // The goto files as written, read back and flown by the vehicle model
    // (surfacings, steering by the last dive's current, the plan's
    // u_use_current_correction): they arrive when the plan says.
    const TransverseMercator frame = tile_frame(tile.tile.header);
    std::vector<std::vector<PlanePoint>> points;
    std::vector<double> radii_m;  // each file's list_when_wpt_dist
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        const std::string name = folder.path("goto_l" + std::to_string(10 + k) + ".ma");
        points.emplace_back();
        for (const GeoPosition& g : read_goto_file(name)) {
            points.back().push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
        }
        std::ifstream stream(name);
        const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
        radii_m.push_back(parse_goto_list_when_wpt_dist(text.data(), text.size()));
        CHECK(radii_m.back() == plan.switch_radius_m());
    }
    std::vector<FlightList> lists;
    for (std::size_t k = 0; k < points.size(); ++k) {
        lists.push_back(FlightList{points[k].data(), points[k].size(), plan.goto_lists[k].climb_to_m,
                                   plan.goto_lists[k].dive_to_m, radii_m[k]});
    }
    const FlightPrediction flown =
        predict_flight(field.field(), vehicle_model(plan.mission, plan.current_correction), plan.request.start,
                       plan.request.depart_utc_s, plan.request.goal, lists.data(), lists.size(), 60 * 86400.0);
    REQUIRE(flown.arrived());
    const double planned_s = plan.route.back().plan.arrival_utc_s - plan.request.depart_utc_s;
    const double resimulated_s = flown.arrival_utc_s - plan.request.depart_utc_s;
    MESSAGE("Labrador crossing: planned " << format_duration(planned_s) << ", the goto files flown "
                                          << format_duration(resimulated_s) << ", ideal steering "
                                          << format_duration(plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s));
    CHECK(resimulated_s == doctest::Approx(planned_s).epsilon(0.005));
    // The file holds one daily step: the plan outlasts it from its first leg
    // on, and says so (plan.json and the notes); the demo plan does not.
    REQUIRE(plan.forecast_held_from_waypoint.has_value());
    CHECK(*plan.forecast_held_from_waypoint == 1);
    const nlohmann::json json = read_json(folder.path("plan.json"));
    CHECK(json["used_forecast_beyond_its_end"] == true);
    CHECK(json["forecast_held_from_waypoint"] == 1);
    // One time step: a steady forecast, so the onboard replanner holds it
    // for the whole mission too (forecast_hold_s at its largest), and the
    // notes and plan.json say so.
    CHECK(json["forecast_one_step"] == true);
    std::ifstream gpm(folder.path("mission_plan.gpm"));
    const std::string gpm_text((std::istreambuf_iterator<char>(gpm)), std::istreambuf_iterator<char>());
    MissionPlanFile plan_file;
    REQUIRE(parse_mission_plan(gpm_text.data(), gpm_text.size(), plan_file).ok());
    CHECK(plan_file.forecast_hold_s == 365 * 86400.0);
    CHECK(plan_file.waypoint_radius_m == plan.mission.waypoint_radius_m);
    bool noted = false;  // and the pilot is told where to find it
    for (const std::string& note : plan.notes) {
        noted = noted || (note.find("one time step") != std::string::npos &&
                          note.find("forecast_hold_s 31536000 in mission_plan.gpm") != std::string::npos);
    }
    CHECK(noted);
}

TEST_CASE("in currents over 2.2x the glider's speed the default lattice is 0.5 km with 16 directions, 2 km in gentler water; given settings are kept" * doctest::test_suite("shared_data")) {
    const LoadedTile tile = labrador_shelf_tile();
    Mission mission;  // 60 km on the Labrador shelf, whose currents reach 0.9 m/s (3 V)
    mission.start = GeoPosition{53.6, -55.0};
    mission.goal = GeoPosition{54.0, -54.3};
    mission.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    const MissionField field(tile, mission);
    REQUIRE(field.field().speed_bound_m_s() > 2.2 * mission.speed_m_s);
    const auto noted = [](const PlannedMission& plan) {
        for (const std::string& note : plan.notes) {
            if (note.find("km lattice with 16 directions and the strong-current fan") != std::string::npos) return true;
        }
        return false;
    };
    // Neither given: the search's lattice is 0.5 km with 16 directions,
    // coarsened 4 times where the current stays below the glider's speed,
    // and the plan says so; the onboard plan keeps the forecast's spacing.
    const PlannedMission strong = plan_mission(tile, field, mission);
    REQUIRE(strong.search.status == PlanStatus::reached);
    CHECK(strong.request.lattice_spacing_m == 500.0);
    CHECK(strong.request.stencil_radius == 2);
    CHECK(strong.request.coarse_factor == 4);
    CHECK(strong.request.search_weight == 1.1);  // A* weighted there, unless the mission gives a weight
    CHECK(noted(strong));
    Mission exact = mission;
    exact.search_weight = 1.0;
    CHECK(plan_mission(tile, field, exact).request.search_weight == 1.0);
    const MissionPlanFile onboard = onboard_mission_plan(strong);
    CHECK(onboard.lattice_spacing_m == 2000.0);
    CHECK(onboard.stencil_radius == 3);
    // `changed` planned: the lattice it searched, and no strong-current note.
    const auto check_lattice = [&](const Mission& changed, double spacing_m, int stencil_radius) {
        const PlannedMission plan = plan_mission(tile, field, changed);
        CHECK(plan.request.lattice_spacing_m == spacing_m);
        CHECK(plan.request.stencil_radius == stencil_radius);
        CHECK(plan.request.coarse_factor == 1);
        CHECK(plan.request.search_weight == 1.0);
        CHECK_FALSE(noted(plan));
    };
    Mission given_stencil = mission;  // the forecast's spacing and that stencil
    given_stencil.stencil_radius = 3;
    check_lattice(given_stencil, 2000.0, 3);
    Mission given_spacing = mission;  // that spacing and the default stencil
    given_spacing.lattice_spacing_m = 4000.0;
    check_lattice(given_spacing, 4000.0, 3);
    Mission fast = mission;  // 1 m/s: the currents are under 2.2 V
    fast.speed_m_s = 1.0;
    check_lattice(fast, 2000.0, 3);
}

TEST_CASE("in strong currents the weighted search's plan flies no later than the search's best" * doctest::test_suite("shared_data")) {
    // The closed-loop study's Labrador mission (bench/closed_loop_study.sh's
    // tile): the weighted search's track needs a slower glider there, so the
    // plan falls back to the unweighted track at the glider's own speed.
    const std::string cmems =
        test::shared_data_dir() + "/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc";
    REQUIRE_MESSAGE(std::filesystem::exists(cmems), "missing " << cmems << " (CI always has ../shared/data)");
    TileRequest request;
    request.region = GeoBox{52.0, -56.6, 55.5, -51.4};
    request.spacing_m = 2000;
    request.depth_min_m = 0.0;
    request.depth_max_m = 200.0;
    TileBuildReport report;
    const LoadedTile tile = load_tile_bytes(encode_tile(build_tile(open_forecast({cmems}, {}), request, report)), "cmems");
    Mission mission;
    mission.start = GeoPosition{53.0, -55.0};
    mission.goal = GeoPosition{54.5, -53.0};
    mission.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    mission.dive.max_depth_m = 200.0;
    const MissionField field(tile, mission);
    const PlannedMission weighted = plan_mission(tile, field, mission);
    Mission exact_mission = mission;
    exact_mission.search_weight = 1.0;
    const PlannedMission exact = plan_mission(tile, field, exact_mission);
    CHECK(weighted.request.search_weight == 1.1);
    REQUIRE(weighted.flight.arrived());
    REQUIRE(exact.flight.arrived());
    const double weighted_days = (weighted.flight.arrival_utc_s - *mission.depart_utc_s) / 86400.0;
    const double exact_days = (exact.flight.arrival_utc_s - *mission.depart_utc_s) / 86400.0;
    bool gave_way = false;
    for (const std::string& note : weighted.notes) gave_way = gave_way || note.find("the search's best track") != std::string::npos;
    MESSAGE("flown: " << weighted_days << " days by default, " << exact_days << " unweighted; gave way: " << gave_way);
    CHECK(weighted_days <= exact_days + 1e-9);
}

TEST_CASE("mission files: unknown keys and wrong types are refused, naming the key") {
    const test::TemporaryFolder folder;
    const auto write = [&](const std::string& text) {
        std::ofstream(folder.path("m.toml")) << text;
        return folder.path("m.toml");
    };
    CHECK_THROWS_WITH_AS(read_mission_file(write("[glider]\nspeed = 0.3\n")), doctest::Contains("unknown key 'glider.speed'"),
                         InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[mission]\nstart = \"north\"\n")), doctest::Contains("'mission.start'"),
                         InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[graph]\nstencil_radius = 9\n")), doctest::Contains("between 1 and 5"),
                         InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[graph]\nsearch_weight = 0.5\n")),
                         doctest::Contains("'graph.search_weight' must be between 1 and 4"), InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[mission\n")), doctest::Contains("m.toml:1"), InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[[restricted_areas]]\npolygon = [[1, 2], [3, 4]]\n")),
                         doctest::Contains("at least 3"), InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[mission]\nstart = [nan, -52.2]\n")), doctest::Contains("must be finite"),
                         InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(folder.path("absent.toml")), doctest::Contains("absent.toml: cannot open"),
                         InputError);
    // A bow tie: edges 1 and 3 cross.
    CHECK_THROWS_WITH_AS(
        read_mission_file(write("[[restricted_areas]]\nname = \"tie\"\npolygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n")),
        doctest::Contains("('tie') crosses itself: edges 1 (points 1-2) and 3 (points 3-4)"), InputError);
    // A vertex touching a non-neighbouring edge, and a repeated point.
    CHECK_THROWS_WITH_AS(read_mission_file(write("[[restricted_areas]]\npolygon = [[0, 0], [0, 2], [1, 1], [0, 1], [-1, 1]]\n")),
                         doctest::Contains("crosses itself"), InputError);
    CHECK_THROWS_WITH_AS(read_mission_file(write("[[restricted_areas]]\npolygon = [[0, 0], [0, 0], [1, 1], [1, 0]]\n")),
                         doctest::Contains("points 1 and 2 are the same"), InputError);
    // Simple polygons pass, convex or not, and an explicitly closed ring is the same polygon.
    CHECK(read_mission_file(write("[[restricted_areas]]\npolygon = [[0, 0], [0, 2], [2, 2], [1, 1], [2, 0]]\n"))
              .restricted_areas.at(0).vertices.size() == 5);
    CHECK(read_mission_file(write("[[restricted_areas]]\npolygon = [[0, 0], [0, 1], [1, 1], [0, 0]]\n"))
              .restricted_areas.at(0).vertices.size() == 3);
    const Mission m = read_mission_file(write("[mission]\nstart = [47.9, -52.2]\ndepart = \"2024-01-01T00:00:00Z\"\n"));
    CHECK(m.start->lat_deg == 47.9);
    CHECK(*m.depart_utc_s == 1704067200);
}

TEST_CASE("bad plans are refused with the reason: start on land, departure outside the forecast, goal outside") {
    const test::TemporaryFolder folder;
    const LoadedTile tile = demo_tile(folder.path());
    Mission mission = read_mission_file(test::fixtures_dir() + "/demo/mission.toml");
    mission.restricted_areas.clear();
    const MissionField field(tile, mission);
    Mission on_land = mission;
    on_land.start = GeoPosition{48.55, -51.6};  // the island
    CHECK_THROWS_WITH_AS(plan_mission(tile, field, on_land), doctest::Contains("is on land"), InputError);
    Mission late = mission;
    late.depart_utc_s = parse_iso8601_utc("2025-01-01T00:00:00Z", "test");
    CHECK_THROWS_WITH_AS(plan_mission(tile, field, late), doctest::Contains("outside the forecast"), InputError);
    Mission outside = mission;
    outside.goal = GeoPosition{52.0, -40.0};
    CHECK_THROWS_AS(plan_mission(tile, field, outside), InputError);
}

TEST_CASE("a forecast of several steps that the plan outlasts is held on board as long again, plus a day; not a steady one") {
    // The demo mission (about 8 days) on the first 4 days of its forecast.
    const test::TemporaryFolder folder;
    const LoadedTile tile = demo_tile(folder.path(), 96);
    const Mission mission = read_mission_file(test::fixtures_dir() + "/demo/mission.toml");
    const MissionField field(tile, mission);
    const PlannedMission plan = plan_mission(tile, field, mission);
    REQUIRE(plan.search.status == PlanStatus::reached);
    CHECK_FALSE(plan.forecast_one_step);
    REQUIRE(plan.forecast_held_from_waypoint.has_value());
    const double end_utc_s = static_cast<double>(tile.tile.times_utc_s[tile.tile.header.nt - 1]);
    CHECK(plan.forecast_end_utc_s == end_utc_s);
    const double held_s = plan.route.back().plan.arrival_utc_s - end_utc_s;
    REQUIRE(held_s > 86400.0);
    CHECK(onboard_mission_plan(plan).forecast_hold_s == doctest::Approx(2.0 * held_s + 86400.0).epsilon(1e-9));
    bool noted = false;
    for (const std::string& note : plan.notes) {
        noted = noted || note.find("the plan outlasts the forecast") != std::string::npos;
        CHECK(note.find("one time step") == std::string::npos);
    }
    CHECK(noted);
}

TEST_CASE("the demo's restricted area goes to the onboard replanner with the mission plan: a replan beside it goes around, one without it crosses") {
    const test::TemporaryFolder folder;
    const LoadedTile tile = demo_tile(folder.path());
    const Mission mission = read_mission_file(test::fixtures_dir() + "/demo/mission.toml");
    REQUIRE(mission.restricted_areas.size() == 1);
    const MissionField field(tile, mission);
    const PlannedMission plan = plan_mission(tile, field, mission);
    const std::string text = onboard_mission_plan_text(plan);
    std::vector<GeoPoint> area_geo(64);
    std::vector<std::uint32_t> area_starts(3);
    GeoPolylines area_lines{area_geo.data(), area_geo.size(), area_starts.data(), 2};
    MissionPlanFile plan_file;
    REQUIRE(parse_mission_plan(text.data(), text.size(), plan_file, nullptr, &area_lines).ok());
    REQUIRE(area_lines.line_count == 1);
    REQUIRE(area_lines.point_count == mission.restricted_areas[0].vertices.size());
    for (std::size_t k = 0; k < area_lines.point_count; ++k) {
        CHECK(area_geo[k].lat_deg == doctest::Approx(mission.restricted_areas[0].vertices[k].lat_deg).epsilon(1e-8));
        CHECK(area_geo[k].lon_deg == doctest::Approx(mission.restricted_areas[0].vertices[k].lon_deg).epsilon(1e-8));
    }
    const TransverseMercator frame = tile_frame(tile.tile.header);
    std::vector<PlanePoint> polygon;
    for (std::size_t k = 0; k < area_lines.point_count; ++k) polygon.push_back(frame.forward(area_geo[k]));
    const RestrictedArea area{polygon.data(), polygon.size()};

    // A fix west of the area (48.17 N, 51.25 W), the goal (the last target)
    // due east beyond it: the straight way runs through the closure.
    std::vector<std::uint8_t> memory(Replanner::required_bytes(plan_file));
    Replanner replanner;
    REQUIRE(replanner.setup(memory.data(), memory.size(), plan_file) == Status::ok);
    plan_file.target_count = 1;
    plan_file.targets[0] = MissionTarget{48.17, -50.60, *mission.depart_utc_s + 3 * 86400.0};
    SurfacingState state;
    state.time_utc_s = *mission.depart_utc_s + 86400.0;
    state.lat_deg = 48.17;
    state.lon_deg = -51.25;
    const auto enters_area = [&](const ReplanResult& r) {
        PlanePoint from = frame.forward(GeoPoint{state.lat_deg, state.lon_deg});
        for (std::size_t k = 0; k < r.waypoint_count; ++k) {
            const PlanePoint to = r.waypoints[k].position;
            for (int s = 0; s <= 200; ++s) {
                const PlanePoint p{from.x_m + (to.x_m - from.x_m) * s / 200.0, from.y_m + (to.y_m - from.y_m) * s / 200.0};
                bool inside = false;
                for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
                    if ((polygon[i].y_m > p.y_m) != (polygon[j].y_m > p.y_m) &&
                        p.x_m < (polygon[j].x_m - polygon[i].x_m) * (p.y_m - polygon[i].y_m) / (polygon[j].y_m - polygon[i].y_m) + polygon[i].x_m) {
                        inside = !inside;
                    }
                }
                if (inside) return true;
            }
            from = to;
        }
        return false;
    };
    const ReplanResult blind = replanner.replan(tile.tile, plan_file, state);
    REQUIRE((blind.status == ReplanStatus::planned || blind.status == ReplanStatus::partial));
    CHECK(enters_area(blind));
    replanner.set_restricted_areas(&area, 1);
    const ReplanResult keeps_out = replanner.replan(tile.tile, plan_file, state);
    REQUIRE((keeps_out.status == ReplanStatus::planned || keeps_out.status == ReplanStatus::partial));
    CHECK_FALSE(enters_area(keeps_out));
}
