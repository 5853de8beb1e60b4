// The watch on progress against hand-made tracks: a glider that came a
// day's run nearer is not held, one that stayed or drifted back is, the
// window reaches back to the newest fix at least a day old, and a history
// shorter than a day says nothing.
#include <doctest/doctest.h>

#include <string>

#include "replan/progress_watch.hpp"

using namespace glidepath;

namespace {

const TransverseMercator kFrame(48.0, -51.0, 6378137.0, 298.257223563, 1.0);
constexpr double kT0 = 1704067200.0, kDiveS = 5.0 * 3600.0, kSpeed = 0.3;

// Dives of kDiveS each from kT0, the glider's fixes `step_m` apart due
// east each dive (plane metres), starting at the origin.
DacHistory eastward(int dives, double step_m) {
    DacHistory history;
    for (int k = 0; k < dives; ++k) {
        DiveRecord d;
        d.start_utc_s = kT0 + k * kDiveS;
        d.end_utc_s = d.start_utc_s + kDiveS;
        const GeoPoint a = kFrame.inverse(PlanePoint{k * step_m, 0.0}), b = kFrame.inverse(PlanePoint{(k + 1) * step_m, 0.0});
        d.start_lat_deg = a.lat_deg, d.start_lon_deg = a.lon_deg, d.end_lat_deg = b.lat_deg, d.end_lon_deg = b.lon_deg;
        d.track_known = true;
        history.add(d, 24);
    }
    return history;
}

}  // namespace

TEST_CASE("the watch on progress: a day's net progress toward the target against a tenth of the speed's") {
    const PlanePoint target{200000.0, 0.0};
    // Seven dives (35 h), 4 km each toward the target: not held.
    {
        const DacHistory h = eastward(7, 4000.0);
        const double now = kT0 + 7 * kDiveS;
        const ProgressCheck c = check_progress(h, kFrame, PlanePoint{28000.0, 0.0}, now, target, kSpeed);
        REQUIRE(c.known);
        CHECK_FALSE(c.held);
        // The newest fix a day old or more: the end of dive 2 (t0 + 10 h), 25 h back.
        CHECK(c.window_s == doctest::Approx(25.0 * 3600.0));
        CHECK(c.progress_m == doctest::Approx(28000.0 - 8000.0).epsilon(1e-6));
        CHECK(c.expected_m == doctest::Approx(kSpeed * 25.0 * 3600.0));
    }
    // 500 m a dive: 2.5 km in 25 h, under a tenth of 27 km: held.
    {
        const DacHistory h = eastward(7, 500.0);
        const ProgressCheck c = check_progress(h, kFrame, PlanePoint{3500.0, 0.0}, kT0 + 7 * kDiveS, target, kSpeed);
        REQUIRE(c.known);
        CHECK(c.held);
        CHECK(c.progress_m == doctest::Approx(2500.0).epsilon(1e-6));
    }
    // Carried away from the target: negative progress, held.
    {
        const DacHistory h = eastward(7, -1000.0);
        const ProgressCheck c = check_progress(h, kFrame, PlanePoint{-7000.0, 0.0}, kT0 + 7 * kDiveS, target, kSpeed);
        CHECK(c.held);
        CHECK(c.progress_m < 0.0);
    }
    // A target behind the glider: coming nearer is what counts, not going east.
    {
        const DacHistory h = eastward(7, 4000.0);
        const ProgressCheck c = check_progress(h, kFrame, PlanePoint{28000.0, 0.0}, kT0 + 7 * kDiveS, PlanePoint{-50000.0, 0.0}, kSpeed);
        CHECK(c.held);
    }
    // Under a day of history: not known, not held.
    {
        const DacHistory h = eastward(4, 0.0);
        const ProgressCheck c = check_progress(h, kFrame, PlanePoint{0.0, 0.0}, kT0 + 4 * kDiveS, target, kSpeed);
        CHECK_FALSE(c.known);
        CHECK_FALSE(c.held);
    }
    CHECK(std::string(held_action_name(HeldAction::trusted_dacs)) == "trusted_dacs");
}
