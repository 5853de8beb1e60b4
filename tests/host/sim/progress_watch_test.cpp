// The harness's watch on progress (host/sim/progress_watch): the longest
// stretch every day of which made good under a tenth of the glider's speed.
#include <doctest/doctest.h>

#include <vector>

#include "sim/progress_watch.hpp"

using namespace glidepath;

namespace {

// A track east along y = 0 toward a goal at x = 1000 km, one point a minute,
// moving at speed_m_s except while stopped in [stop_from_s, stop_to_s).
std::vector<TrackPoint> track_with_stop(double speed_m_s, double stop_from_s, double stop_to_s, double total_s) {
    std::vector<TrackPoint> track;
    double x = 0.0;
    for (double t = 0.0; t <= total_s; t += 60.0) {
        track.push_back(TrackPoint{t, x, 0.0, 0.0, 90.0, 0.0, 0.0, 0.0, 0.0});
        if (!(t >= stop_from_s && t < stop_to_s)) x += speed_m_s * 60.0;
    }
    return track;
}

}  // namespace

TEST_CASE("the longest time held: a stop of three days is held three days and the edges of the day around it") {
    const PlanePoint goal{1.0e6, 0.0};
    const double day = 86400.0;
    // Closed form: held at t when the last day made good under a tenth of
    // 0.3 m/s x 1 day, i.e. when it moved under 2.4 h of that day: from the
    // stop's start + 21.6 h to its end + 2.4 h; the stretch begins a day
    // before the first held instant: the stop, 2.4 h before it and 2.4 h after.
    const std::vector<TrackPoint> stopped = track_with_stop(0.3, 2 * day, 5 * day, 8 * day);
    CHECK(longest_held_s(stopped, goal, 0.3) == doctest::Approx(3 * day + 2 * 0.1 * day).epsilon(240.0 / (3.2 * day)));
    // Moving the whole time at the glider's speed: never held.
    CHECK(longest_held_s(track_with_stop(0.3, 0, 0, 8 * day), goal, 0.3) == 0.0);
    // Making good 4 cm/s (over a tenth of 0.3 m/s): not held; 2 cm/s: held
    // the whole track from its first full day.
    CHECK(longest_held_s(track_with_stop(0.04, 0, 0, 4 * day), goal, 0.3) == 0.0);
    CHECK(longest_held_s(track_with_stop(0.02, 0, 0, 4 * day), goal, 0.3) == doctest::Approx(4 * day).epsilon(1e-3));
    // Shorter than a window: nothing to judge.
    CHECK(longest_held_s(track_with_stop(0.0, 0, 1e9, 0.5 * day), goal, 0.3) == 0.0);
    // Going away from the goal is no progress either.
    CHECK(longest_held_s(track_with_stop(-0.3, 0, 0, 2 * day), goal, 0.3) == doctest::Approx(2 * day).epsilon(1e-3));
}
