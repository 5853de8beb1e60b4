// The surfacing state's dive fields and the DAC history file: parsed and
// written without heap, bounded, retries replacing, bad text refused with
// the line.
#include <doctest/doctest.h>

#include <cstring>
#include <string>

#include "allocation_counter.hpp"
#include "replan/dac_history.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

SurfacingState parsed_state(const std::string& text, ParseError& error) {
    SurfacingState state;
    error = parse_surfacing_state(text.data(), text.size(), state);
    return state;
}

const char* kBase = "time_utc_s 1704103200\nlat_deg 48.1\nlon_deg -51.3\nm_water_vx 0.05\nm_water_vy -0.01\n";

}  // namespace

TEST_CASE("a surfacing state carries the dive it measured; old states are still accepted") {
    ParseError error;
    const SurfacingState old = parsed_state(kBase, error);
    REQUIRE(error.ok());
    CHECK_FALSE(old.has_previous_fix);
    CHECK_FALSE(old.has_dr_time);
    CHECK_FALSE(old.has_profile);
    const SurfacingState full = parsed_state(std::string(kBase) +
                                                 "prev_time_utc_s 1704088800\nprev_lat_deg 48.0\nprev_lon_deg -51.4\n"
                                                 "m_dr_time 13500\nclimb_to_m 5\ndive_to_m 180\n",
                                             error);
    REQUIRE(error.ok());
    CHECK(full.has_previous_fix);
    CHECK(full.previous_lon_deg == -51.4);
    CHECK(full.dr_time_s == 13500);
    CHECK(full.dive_to_m == 180);

    MissionPlanFile plan;
    const DiveRecord dive = dive_from_state(full, plan);
    CHECK(dive.track_known);
    CHECK(dive.profile_known);
    CHECK(dive.start_utc_s == 1704088800);
    CHECK(dive.end_utc_s == 1704088800 + 13500);
    CHECK(dive.start_lat_deg == 48.0);
    const DiveRecord guessed = dive_from_state(old, plan);
    CHECK_FALSE(guessed.track_known);
    CHECK(guessed.start_lat_deg == 48.1);  // the fix stands for the dive
    CHECK(guessed.end_utc_s - guessed.start_utc_s == doctest::Approx(plan.surface_interval_s));
    CHECK(guessed.dive_to_m == plan.dive.max_depth_m);

    for (const char* bad : {"prev_time_utc_s 1704088800\n", "prev_time_utc_s 1704200000\nprev_lat_deg 48\nprev_lon_deg -51\n",
                            "climb_to_m 5\n", "climb_to_m 50\ndive_to_m 20\n", "m_dr_time 0\n", "m_dr_time 0x10\n"}) {
        CAPTURE(bad);
        (void)parsed_state(std::string(kBase) + bad, error);
        CHECK_FALSE(error.ok());
    }
}

TEST_CASE("the state's DAC lies along the glider's axes; the history keeps it as true east/north") {
    ParseError error;
    // 48.1N 51.3W: UTM zone 22 (51W), grid convergence -0.22 degrees; the
    // GPS's variation 0.3 rad turns the axes far, to be seen.
    const SurfacingState state = parsed_state(std::string(kBase) + "m_gps_mag_var 0.3\n", error);
    REQUIRE(error.ok());
    CHECK(state.gps_mag_var_rad == 0.3);
    const EastNorth dac = surfacing_dac_east_north(state);
    const double turn = utm_grid_convergence_rad(48.1, -51.3) - 0.3;
    CHECK(dac.east == doctest::Approx(std::cos(turn) * 0.05 + std::sin(turn) * -0.01));
    CHECK(dac.north == doctest::Approx(-std::sin(turn) * 0.05 + std::cos(turn) * -0.01));
    const DiveRecord dive = dive_from_state(state, MissionPlanFile{});
    CHECK(dive.dac_east_m_s == dac.east);
    CHECK(dive.dac_north_m_s == dac.north);
    // Without the key, only the grid's convergence turns it.
    const SurfacingState plain = parsed_state(kBase, error);
    CHECK(plain.gps_mag_var_rad == 0.0);
    CHECK(surfacing_dac_east_north(plain).north == doctest::Approx(-0.01 * std::cos(turn + 0.3) - 0.05 * std::sin(turn + 0.3)));
    (void)parsed_state(std::string(kBase) + "m_gps_mag_var 3.1\n", error);  // degrees, not radians
    CHECK_FALSE(error.ok());
}

TEST_CASE("the DAC history round-trips, stays bounded, and a retry replaces its dive") {
    DacHistory history;
    for (int k = 0; k < 30; ++k) {
        DiveRecord d;
        d.start_utc_s = 1000.0 + 15000.0 * k;
        d.end_utc_s = d.start_utc_s + 14000.0;
        d.start_lat_deg = 48.0 + 0.01 * k, d.start_lon_deg = -51.0, d.end_lat_deg = 48.01 + 0.01 * k, d.end_lon_deg = -51.0;
        d.dac_east_m_s = 0.01 * k, d.dac_north_m_s = -0.02;
        d.climb_to_m = 0, d.dive_to_m = 100;
        d.track_known = true, d.profile_known = k % 2 == 0, d.rejected = k == 28;
        history.add(d, 24);
    }
    CHECK(history.count == 24);
    CHECK(history.dives[0].dac_east_m_s == doctest::Approx(0.06));  // the oldest six dropped
    // The same surfacing again replaces the newest dive.
    DiveRecord retry = history.newest();
    retry.dac_east_m_s = 0.5;
    history.add(retry, 24);
    CHECK(history.count == 24);
    CHECK(history.newest().dac_east_m_s == 0.5);

    char text[16 * 1024];
    const AllocationScope scope;
    const std::size_t size = format_dac_history(history, text, sizeof text);
    REQUIRE(size > 0);
    DacHistory back;
    REQUIRE(parse_dac_history(text, size, back).ok());
    CHECK(scope.allocations() == 0);
    REQUIRE(back.count == history.count);
    for (std::size_t k = 0; k < back.count; ++k) {
        CHECK(back.dives[k].end_utc_s == history.dives[k].end_utc_s);
        CHECK(back.dives[k].dac_east_m_s == doctest::Approx(history.dives[k].dac_east_m_s).epsilon(1e-3));
        CHECK(back.dives[k].profile_known == history.dives[k].profile_known);
        CHECK(back.dives[k].rejected == history.dives[k].rejected);
    }
    CHECK(format_dac_history(history, text, 100) == 0);  // does not fit: nothing claimed
}

TEST_CASE("a corrupt DAC history is refused with its line") {
    const std::string head = "format glidepath-dac-history-1\n";
    const std::string dive = "dive 1000 15000 48.0 -51.0 48.1 -51.0 0.05 -0.02 0 100 3\n";
    struct Bad {
        std::string text;
        std::size_t line;
    };
    for (const Bad& bad : {Bad{"", 0}, Bad{"format other\n", 1}, Bad{head + "dive 1 2 3\n", 2},
                           Bad{head + dive + "dive 1000 15000 48.0 -51.0 48.1 -51.0 0.05 -0.02 0 100 3\n", 3},
                           Bad{head + "dive 1000 15000 48.0 -51.0 48.1 -51.0 9.0 -0.02 0 100 3\n", 2},
                           Bad{head + "dive 1000 15000 48.0 -51.0 48.1 -51.0 0.05 -0.02 0 100 9\n", 2},
                           Bad{head + "dive 1000 15000 48.0 -51.0 48.1 -51.0 0x5 -0.02 0 100 3\n", 2}}) {
        CAPTURE(bad.text);
        DacHistory history;
        const ParseError e = parse_dac_history(bad.text.data(), bad.text.size(), history);
        CHECK_FALSE(e.ok());
        if (bad.line > 0) CHECK(e.line == bad.line);
    }
    DacHistory good;
    const std::string text = head + dive;
    CHECK(parse_dac_history(text.data(), text.size(), good).ok());
    CHECK(good.count == 1);
    CHECK(good.dives[0].track_known);
    CHECK(good.dives[0].profile_known);
    CHECK_FALSE(good.dives[0].rejected);
}
