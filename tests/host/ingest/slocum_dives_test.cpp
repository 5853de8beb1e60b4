// A deployment's dives from real gliders' files (../shared/data/gliders):
// full logs bounded by the glider's own x_dr_state (modena, osu684), Iridium
// subsets bounded by their fixes (usf-sam, maria), and what glidepath glider
// writes for the onboard replanner read back by the onboard parsers.
#include <doctest/doctest.h>

#include "glidepath/units.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "fixture_paths.hpp"
#include "host/glider_data.hpp"
#include "ingest/slocum_data_file.hpp"
#include "ingest/slocum_dives.hpp"
#include "outputs/glider_outputs.hpp"
#include "replan/dac_history.hpp"
#include "replan/replan_inputs.hpp"

using namespace glidepath;
using namespace glidepath::slocum;
namespace fs = std::filesystem;

namespace {

bool known(double v) { return v == v; }

}  // namespace

TEST_SUITE_BEGIN("shared_data");

TEST_CASE("modena's full logs: dives bounded by x_dr_state, m_dr_time the time underwater, the DAC its own formula") {
    const Deployment d = test::glider_deployment("modena-2015-gulf-of-mexico/binary", "modena-2015-gulf-of-mexico/cache");
    CHECK(d.glider == "modena");
    CHECK(d.has_dr_state);
    CHECK(d.missing_sensors.empty());
    const GliderMeasures m = measure_glider(d);
    MESSAGE(m.dives << " dives, " << m.clean_dives << " clean; speed " << m.speed_m_s << " m/s; formula rms "
                    << m.dac_formula_rms_m_s << ", rotated " << m.dac_rotation_deg << " deg: " << m.dac_formula_rotated_rms_m_s);
    CHECK(m.dives == 51);
    CHECK(m.clean_dives == 40);
    std::size_t flagged = 0;
    for (const Dive& dive : d.dives) {
        if (dive.mid_dive_fix) {
            ++flagged;
            CHECK_FALSE(dive.clean());
        }
        if (!dive.clean()) continue;
        // m_dr_time counts the time underwater, x_dr_state 1 to 2.
        CHECK(std::fabs(dive.dr_time_s - dive.underwater_s()) < 10.0);
        // Correction off: the dead reckoning's miss is the DAC times m_dr_time.
        CHECK(dive.current_correction == 0.0);
        const double dac = std::hypot(dive.dac_first_east_m_s, dive.dac_first_north_m_s);
        CHECK(dive.dr_error_m == doctest::Approx(dac * dive.dr_time_s).epsilon(0.05).scale(1.0));
        CHECK(dive.start.utc_s <= dive.dive_utc_s);
        CHECK(dive.end.utc_s >= dive.surface_utc_s);
        CHECK(dive.depth_max_m > dive.depth_min_m);
    }
    CHECK(flagged >= 5);
    CHECK(m.speed_m_s == doctest::Approx(0.23).epsilon(0.05));
    CHECK(m.switch_distance_m == doctest::Approx(1000.0).epsilon(0.01));
    // The formula on the glider's axes (the UTM grid turned back by
    // m_gps_mag_var) gives the glider's own DAC to float rounding; taken as
    // true east/north it misses by 2.7 mm/s (docs/glider-data.md).
    CHECK(m.dac_formula_rms_m_s < 1e-6);
    CHECK(m.dac_formula_tangent_rms_m_s > 0.002);
    CHECK(std::fabs(m.dac_rotation_deg) < 0.001);
    for (const Dive& dive : d.dives) {
        if (dive.clean()) CHECK(dive.gps_mag_var_rad == doctest::Approx(-0.1 * kDegToRad).epsilon(1e-3));
    }
}

TEST_CASE("osu684 flies with current correction on: the new DAC is the one used plus the dead reckoning's miss") {
    const Deployment d = test::glider_deployment("osu684-2025-philippine-sea/dbd_files", "osu684-2025-philippine-sea/dbd_files/cache");
    const GliderMeasures m = measure_glider(d);
    CHECK(m.clean_dives == 8);
    CHECK(m.current_correction == 1.0);
    for (const Dive& dive : d.dives) {
        if (dive.clean()) CHECK(known(dive.dac_used_east_m_s));
    }
    // Correcting, the new DAC is the one used plus the miss on its axes
    // (here turned by 0.31 - 3.10 degrees: its GPS's variation is 3.1).
    CHECK(m.dac_formula_rms_m_s < 1e-6);
    CHECK(m.dac_formula_tangent_rms_m_s > 0.002);
}

TEST_CASE("Iridium subsets: dives bounded by fixes and depth, the sensors they lack named and left empty") {
    const Deployment sam = test::glider_deployment("usf-sam-2019", "usf-sam-2019/config");
    CHECK_FALSE(sam.has_dr_state);
    for (const char* sensor : {"m_dr_time", "x_dr_state", "m_speed"}) {
        CHECK(std::find(sam.missing_sensors.begin(), sam.missing_sensors.end(), sensor) != sam.missing_sensors.end());
    }
    CHECK(sam.dives.size() == 18);  // the README's 18 DACs in 43 h
    for (const Dive& dive : sam.dives) {
        CHECK_FALSE(known(dive.dr_time_s));
        CHECK_FALSE(known(dive.mean_speed_m_s));
        if (dive.clean()) CHECK(dive.depth_max_m > 10.0);
    }
    const Deployment maria = test::glider_deployment("maria-2022-saanich/realtime_raw", "maria-2022-saanich/cac");
    CHECK(maria.dives.size() >= 25);
    CHECK_FALSE(maria.has_dr_state);
}

TEST_CASE("what glidepath glider writes for the onboard replanner reads back with the onboard parsers") {
    const Deployment d = test::glider_deployment("modena-2015-gulf-of-mexico/binary", "modena-2015-gulf-of-mexico/cache");
    const std::string state_text = surfacing_state_text(d);
    SurfacingState state;
    REQUIRE(parse_surfacing_state(state_text.data(), state_text.size(), state).ok());
    const Dive& last = d.dives.back();
    CHECK(state.time_utc_s == doctest::Approx(last.end.utc_s));
    CHECK(state.lat_deg == doctest::Approx(last.end.lat_deg));
    CHECK(state.water_vx_m_s == doctest::Approx(last.dac_refined_east_m_s).epsilon(1e-4));
    CHECK(state.has_previous_fix);
    CHECK(state.has_dr_time);
    CHECK(state.has_profile);
    const std::string history_text = dac_history_text(d);
    DacHistory history;
    REQUIRE(parse_dac_history(history_text.data(), history_text.size(), history).ok());
    CHECK(history.count == static_cast<std::size_t>(MissionPlanFile{}.dac_history_dives));
    CHECK(history.newest().track_known);
    CHECK(history.newest().end_lat_deg == doctest::Approx(last.end.lat_deg).epsilon(1e-6));
}

TEST_SUITE_END();

TEST_CASE("no flight file, or none with GPS fixes, is refused") {
    CHECK_THROWS_AS(extract_dives({}), InputError);
}
