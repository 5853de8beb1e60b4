// "No route" only when it is true: the default region grown before that
// is reported (plan/region_growth.hpp), on the Copernicus file's Gulf Stream.
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "common/utc_time.hpp"
#include "fixture_paths.hpp"
#include "ingest/forecast_loading.hpp"
#include "plan/region_growth.hpp"

using namespace glidepath;

namespace {

std::string cmems_file() {
    return test::shared_data_dir() + "/cmems/cmems_mod_glo_phy-cur_anfc_0.083deg_P1D-m_2024-01_100W-020E_10N-65N.nc";
}

Mission crossing(GeoPosition start, GeoPosition goal) {
    Mission m;
    m.start = start;
    m.goal = goal;
    m.depart_utc_s = parse_iso8601_utc("2024-01-01T00:00:00Z", "test");
    return m;
}

ForecastLoader loader_of(const std::string& file) {
    return [file](const ForecastArea& area) { return std::make_unique<LoadedTile>(load_forecast({file}, "", "", area)); };
}

}  // namespace

TEST_CASE("the grown margins: 4x the margin (at least half the distance), then 16x (at least 1.5x)") {
    CHECK(grown_margins_km(50, 610) == std::vector<double>{305, 915});
    CHECK(grown_margins_km(50, 100) == std::vector<double>{200, 800});
    CHECK(grown_margins_km(0, 0).empty());
}

TEST_CASE("a Gulf Stream crossing with no route in the default region plans in a grown one, and says so" * doctest::test_suite("shared_data")) {
    REQUIRE_MESSAGE(std::filesystem::exists(cmems_file()), "missing " << cmems_file() << " (CI always has ../shared/data)");
    // 333 km north across the Stream at 60W: the jet (about 1.5 m/s at
    // 0.3 m/s of glider) carries the glider far east of the start-goal box.
    const Mission mission = crossing(GeoPosition{37.5, -60.0}, GeoPosition{40.5, -60.0});
    const ForecastLoader load = loader_of(cmems_file());
    const std::unique_ptr<LoadedTile> tile = load(forecast_area(mission));
    const MissionField field(*tile, mission);
    CHECK_THROWS_AS(plan_mission(*tile, field, mission), NoRouteError);
    const GrownPlan grown = plan_mission_growing_region(*tile, field, mission, load);
    REQUIRE(grown.tile != nullptr);
    const PlannedMission& plan = grown.plan;
    REQUIRE(plan.search.status == PlanStatus::reached);
    REQUIRE_FALSE(plan.notes.empty());
    CHECK(plan.notes.front().rfind("no route within the start-goal box + 50 km: planned in the box + 200 km", 0) == 0);
    CHECK(plan.search.fan_vertices > 0);
    // The search's route uses the Stream: sooner than still water would be.
    const double searched_s = plan.search.arrival_utc_s - *mission.depart_utc_s;
    MESSAGE("60W crossing: searched " << format_duration(searched_s) << ", still water "
                                      << format_duration(plan.straight_line_no_current_s));
    CHECK(searched_s < plan.straight_line_no_current_s);
}

TEST_CASE("a goal walled off by restricted areas is reported as no route, naming the largest region tried" * doctest::test_suite("shared_data")) {
    REQUIRE_MESSAGE(std::filesystem::exists(cmems_file()), "missing " << cmems_file() << " (CI always has ../shared/data)");
    Mission mission = crossing(GeoPosition{30.0, -60.0}, GeoPosition{30.5, -60.0});
    // Four thin walls around the goal: a box the glider cannot enter.
    const auto wall = [](double s, double w, double n, double e) {
        NamedPolygon p;
        p.name = "wall";
        p.vertices = {GeoPosition{s, w}, GeoPosition{s, e}, GeoPosition{n, e}, GeoPosition{n, w}};
        return p;
    };
    mission.restricted_areas = {wall(30.3, -60.2, 30.32, -59.8), wall(30.68, -60.2, 30.7, -59.8),
                                wall(30.3, -60.2, 30.7, -60.18), wall(30.3, -59.82, 30.7, -59.8)};
    mission.region_margin_km = 20.0;
    const ForecastLoader load = loader_of(cmems_file());
    const std::unique_ptr<LoadedTile> tile = load(forecast_area(mission));
    const MissionField field(*tile, mission);
    try {
        (void)plan_mission_growing_region(*tile, field, mission, load);
        FAIL("a walled-off goal was planned to");
    } catch (const NoRouteError& error) {
        const std::string message = error.what();
        CAPTURE(message);
        CHECK(message.find("no route from 30.0000,-60.0000 to 30.5000,-60.0000") != std::string::npos);
        CHECK(message.find("grown by up to 320 km and no route was found") != std::string::npos);
    }
}
