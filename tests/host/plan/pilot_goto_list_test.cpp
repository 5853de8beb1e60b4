// A pilot's goto list as a mission's targets (--waypoints-from): a real
// Slocum's stock lists (electa, 2021, ../shared/data/gliders/mission-files),
// lists written here, and a plan through one.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "fixture_paths.hpp"
#include "fixture_writer.hpp"
#include "host/netcdf_builder.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "plan/mission.hpp"
#include "plan/mission_planner.hpp"
#include "plan/onboard_mission_plan.hpp"
#include "plan/pilot_goto_list.hpp"
#include "replan/replan_inputs.hpp"
#include "tiles/tile_frame.hpp"

using namespace glidepath;

namespace {

std::string electa(const std::string& name) {
    const std::string path = test::shared_data_dir() + "/gliders/mission-files/electa-2021/mafiles/" + name;
    REQUIRE_MESSAGE(std::filesystem::exists(path), "missing " << path << " (CI always has ../shared/data)");
    return path;
}

std::string written(const test::TemporaryFolder& folder, const std::string& name, const std::string& text) {
    const std::string path = folder.path(name);
    std::ofstream(path) << text;
    return path;
}

const char* kPilotList =
    "behavior_name=goto_list\n"
    "# three points across the demo shelf, looping, closest first\n"
    "<start:b_arg>\n"
    "b_arg: num_legs_to_run(nodim) -1 # loop\n"
    "b_arg: initial_wpt(enum) -2 # closest\n"
    "b_arg: num_waypoints(nodim) 3\n"
    "<end:b_arg>\n"
    "<start:waypoints>\n"
    "-5130.0000   4800.0000 # A\n"
    "-5100.0000\t4820.0000\n"
    "-5010.0000   4830.0000 # C\n"
    "<end:waypoints>\n";

}  // namespace

TEST_CASE("electa's goto_l10.ma (num_waypoints 4 over two live and two commented lines) is refused naming the mismatch; goto_l98.ma reads" *
          doctest::test_suite("shared_data")) {
    CHECK_THROWS_WITH_AS(read_pilot_goto_list(electa("goto_l10.ma")),
                         doctest::Contains("num_waypoints 4 does not match the 2 waypoint lines (2 more commented out)"), InputError);
    const PilotGotoList l98 = read_pilot_goto_list(electa("goto_l98.ma"));
    REQUIRE(l98.waypoints.size() == 2);
    CHECK(l98.waypoints[0].lon_deg == doctest::Approx(-(70 + 32.0640 / 60)));
    CHECK(l98.waypoints[0].lat_deg == doctest::Approx(41 + 38.1060 / 60));
    CHECK(l98.num_legs_to_run == -1);
    CHECK(l98.initial_wpt == -2);
    const auto note = traverse_note(l98);
    REQUIRE(note);
    CHECK(note->find("one traverse from its first point") != std::string::npos);
}

TEST_CASE("goto lists: bad coordinates, a missing block or count, extra words are refused with the file and line") {
    const test::TemporaryFolder folder;
    const auto refused = [&](const std::string& text, const std::string& what) {
        const std::string path = written(folder, "bad.ma", text);
        CHECK_THROWS_WITH_AS(read_pilot_goto_list(path), doctest::Contains(what.c_str()), InputError);
    };
    const std::string head = "behavior_name=goto_list\n<start:b_arg>\nb_arg: num_waypoints(nodim) 1\n<end:b_arg>\n";
    refused(head + "<start:waypoints>\n-5175.0000 4800.0000\n<end:waypoints>\n", "line 6: '-5175.0000' is not a GliderDOS coordinate: minutes of 60 or more");
    refused(head + "<start:waypoints>\n-5130.0000 4800.0000 12\n<end:waypoints>\n", "line 6: a waypoint line is LON LAT");
    refused(head, "no <start:waypoints>");
    refused("behavior_name=goto_list\n<start:waypoints>\n-5130.0000 4800.0000\n<end:waypoints>\n", "no b_arg: num_waypoints(nodim)");
    refused("behavior_name=yo\n", "not a goto list");
    refused(head + "<start:waypoints>\n-5130.0000 4800.0000\n-5100.0000 4800.0000\n<end:waypoints>\n",
            "num_waypoints 1 does not match the 2 waypoint lines");
    const PilotGotoList fine = read_pilot_goto_list(written(folder, "fine.ma", kPilotList));
    CHECK(fine.waypoints.size() == 3);
    CHECK(fine.commented_waypoints == 0);
}

TEST_CASE("a plan through a pilot's goto list passes each of its points in order, the last the goal, and the replanner gets them as targets") {
    const test::TemporaryFolder folder;
    fixtures::FlowParameters p;
    p.kind = fixtures::FlowKind::tidal_jet;
    p.speed_m_s = 0.35;
    fixtures::FixtureGrid grid;
    grid.duration_h = 240;
    grid.step_h = 3;
    fixtures::write_fixture(folder.path("demo.nc"), fixtures::AnalyticFlow(p, fixtures::FixtureBox{}), grid, {}, "pilot list test");
    TileRequest request;
    request.region = GeoBox{47.6, -52.4, 48.9, -49.6};
    request.depth_max_m = 200;
    TileBuildReport report;
    const LoadedTile tile = load_tile_bytes(encode_tile(build_tile(open_forecast({folder.path("demo.nc")}, {}), request, report)), "demo");

    Mission mission;
    mission.start = GeoPosition{47.9, -52.2};
    mission.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    take_targets_from_goto_list(written(folder, "pilot.ma", kPilotList), mission);
    REQUIRE(mission.via.size() == 2);
    const MissionField field(tile, mission);
    const PlannedMission plan = plan_mission(tile, field, mission);
    const PilotGotoList list = read_pilot_goto_list(folder.path("pilot.ma"));
    const TransverseMercator frame = tile_frame(tile.tile.header);
    // Each target is a waypoint of the route, in order, and a subordinate target.
    std::size_t at = 0;
    for (const GeoPosition& target : list.waypoints) {
        const PlanePoint t = frame.forward(GeoPoint{target.lat_deg, target.lon_deg});
        while (at < plan.route.size() && distance(plan.route[at].plan.position, t) > 1.0) ++at;
        INFO("target " << target.lat_deg << "," << target.lon_deg);
        REQUIRE(at < plan.route.size());
        bool subordinate = false;
        for (const RouteWaypoint& s : plan.subordinate_targets) subordinate = subordinate || distance(s.plan.position, t) <= 1.0;
        CHECK(subordinate);
    }
    CHECK(at == plan.route.size() - 1);  // the last is the goal
    // Times run on across the legs, and the whole plan flies from the start.
    for (std::size_t k = 1; k < plan.route.size(); ++k) CHECK(plan.route[k].plan.arrival_utc_s >= plan.route[k - 1].plan.arrival_utc_s);
    CHECK(plan.flight.arrived());
    bool noted = false;
    for (const std::string& note : plan.notes) noted = noted || note.find("read as one traverse from its first point") != std::string::npos;
    CHECK(noted);
    // The mission plan file the glider gets: every target, and settings resolved.
    const std::string text = onboard_mission_plan_text(plan);
    MissionPlanFile file;
    REQUIRE(parse_mission_plan(text.data(), text.size(), file).ok());
    CHECK(file.target_count >= 3);
    CHECK(file.lattice_spacing_m > 0);
}
