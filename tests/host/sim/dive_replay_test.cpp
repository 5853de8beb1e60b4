// The vehicle model and the onboard DAC estimate against a real glider's
// dives (host/sim/dive_replay.hpp, `glidepath glider check`).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "fixture_paths.hpp"
#include "host/glider_data.hpp"
#include "ingest/slocum_data_file.hpp"
#include "ingest/slocum_dives.hpp"
#include "sim/dive_replay.hpp"

using namespace glidepath;
using namespace glidepath::slocum;
namespace fs = std::filesystem;


TEST_CASE("the vehicle model flies modena's clean dives to their real surfacings (issue 36's targets)" *
          doctest::test_suite("shared_data")) {
    const Deployment d = test::glider_deployment("modena-2015-gulf-of-mexico/binary", "modena-2015-gulf-of-mexico/cache");
    const GliderCheck check = check_glider(d);
    REQUIRE(check.dives.size() == 40);
    std::vector<double> forward, hindsight, reckoning;
    for (const DiveReplay& r : check.dives) {
        forward.push_back(r.forward_miss_m);
        hindsight.push_back(r.hindsight_miss_m);
        reckoning.push_back(r.dead_reckoning_miss_m);
    }
    MESSAGE("hindsight " << percentile(hindsight, 0.5) << " / " << percentile(hindsight, 0.9) << " m, forward "
                         << percentile(forward, 0.5) << " / " << percentile(forward, 0.9) << " m, dead reckoning "
                         << percentile(reckoning, 0.5) << " m");
    CHECK(percentile(hindsight, 0.5) <= 100.0);
    CHECK(percentile(hindsight, 0.9) <= 250.0);
    CHECK(percentile(forward, 0.5) <= 450.0);
    CHECK(percentile(forward, 0.9) <= 1200.0);
    // The model knows the current; the glider's own reckoning (correction off) does not.
    CHECK(percentile(forward, 0.5) < percentile(reckoning, 0.5));
    // Through the onboard estimate's DAC (from the dives before): no worse than forward.
    std::vector<double> estimated;
    for (const DiveReplay& r : check.dives) estimated.push_back(r.estimated_miss_m);
    MESSAGE("estimated " << percentile(estimated, 0.5) << " / " << percentile(estimated, 0.9) << " m");
    CHECK(percentile(estimated, 0.5) <= percentile(forward, 0.5));
    CHECK(percentile(estimated, 0.9) <= percentile(forward, 0.9));
    // Each DAC from the dives before it: the onboard estimate no worse than persistence here.
    CHECK(check.dac.predicted == 39);
    CHECK(check.dac.estimator_rms_m_s <= 1.05 * check.dac.persistence_rms_m_s);
}

TEST_CASE("with no forecast the onboard estimate predicts real DAC series: a mean and the tides (issue 36's DAC targets)" *
          doctest::test_suite("shared_data")) {
    struct Set {
        const char* folder;
        const char* cache;
        double at_most_of_persistence;  // estimator rms / persistence rms
    };
    // usf-sam: 18 DACs in 43 h of a mean flow and a few cm/s of tide (a mean +
    // M2 + K1 fit is 13% better than persistence there); maria: 36 dives.
    for (const Set& set : {Set{"usf-sam-2019/rt", "usf-sam-2019/config", 0.90}, Set{"maria-2022-saanich/realtime_raw", "maria-2022-saanich/cac", 1.05}}) {
        const std::string folder = set.folder;
        CAPTURE(folder);
        const GliderCheck check = check_glider(test::glider_deployment(set.folder, set.cache));
        MESSAGE(folder << ": " << check.dac.predicted << " DACs predicted, rms estimator " << check.dac.estimator_rms_m_s
                           << " persistence " << check.dac.persistence_rms_m_s << " mean " << check.dac.mean_rms_m_s);
        CHECK(check.dac.predicted >= 15);
        CHECK(check.dac.estimator_rms_m_s <= set.at_most_of_persistence * check.dac.persistence_rms_m_s);
        CHECK(check.dac.estimator_rms_m_s < check.dac.mean_rms_m_s);
    }
}

TEST_CASE("percentiles: the median of an even count averages, the 90th is by nearest rank, NaN is left out") {
    CHECK(percentile({3.0, 1.0, 2.0, 4.0}, 0.5) == 2.5);
    CHECK(percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.9) == 9.0);
    CHECK(percentile({std::nan(""), 5.0}, 0.5) == 5.0);
    CHECK(std::isnan(percentile({}, 0.5)));
}

TEST_CASE("the estimate errors fitted to modena's hindsight misses: small, and no fit from fewer than 10 dives" *
          doctest::test_suite("shared_data")) {
    const GliderCheck modena = check_glider(test::glider_deployment("modena-2015-gulf-of-mexico/binary", "modena-2015-gulf-of-mexico/cache"));
    const ErrorModelFit& fit = modena.error_model;
    MESSAGE("speed " << fit.errors.dr_speed_error_fraction << ", compass " << fit.errors.compass_bias_deg << " deg, drift "
                     << fit.errors.surface_drift_in_dac_fraction);
    REQUIRE(fit.dives == 40);
    CHECK(fit.errors.dr_speed_error_fraction > 0.01);
    CHECK(fit.errors.dr_speed_error_fraction < 0.1);
    CHECK(fit.errors.compass_bias_deg > 0.2);
    CHECK(fit.errors.compass_bias_deg < 5.0);
    CHECK(fit.errors.surface_drift_in_dac_fraction < 0.2);
    // The forward flights miss more: the current changes from dive to dive.
    CHECK(fit.forward_along_rms_fraction > fit.errors.dr_speed_error_fraction);
    const GliderCheck osu = check_glider(test::glider_deployment("osu684-2025-philippine-sea/dbd_files", "osu684-2025-philippine-sea/dbd_files/cache"));
    CHECK(osu.dives.size() == 8);
    CHECK(osu.error_model.dives == 0);
    // osu684 switches waypoints within 9 m (m_dist_to_wpt): its first dive
    // flies 1 km to its first waypoint and turns back. The replay switches
    // at the deployment's own distance, so it does too (at 1 km it turned at
    // once and missed by 2.9 km).
    REQUIRE(osu.dives.front().dive == 1);
    MESSAGE("osu684 dive 1: hindsight " << osu.dives.front().hindsight_miss_m << " m, forward " << osu.dives.front().forward_miss_m);
    CHECK(osu.dives.front().hindsight_miss_m < 1000.0);
    CHECK(osu.dives.front().forward_miss_m < 1500.0);
}
