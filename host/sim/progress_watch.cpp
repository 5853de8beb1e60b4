#include "sim/progress_watch.hpp"

#include <cmath>

#include "flight/glider_flight.hpp"

namespace glidepath {

double longest_held_s(const std::vector<TrackPoint>& track, PlanePoint goal, double speed_m_s) {
    const auto to_goal_m = [&](const TrackPoint& p) { return std::hypot(goal.x_m - p.x_m, goal.y_m - p.y_m); };
    const double least_progress_m = kHeldProgressFraction * speed_m_s * kHeldWindowS;
    double longest_s = 0.0;
    bool in_run = false;
    double run_start_s = 0.0;  // the first held point's time, less the window
    std::size_t back = 0;      // the last point at least a window before point i
    for (std::size_t i = 0; i < track.size(); ++i) {
        const double t = track[i].t_utc_s;
        if (t - track.front().t_utc_s < kHeldWindowS) continue;
        while (back + 1 < i && track[back + 1].t_utc_s <= t - kHeldWindowS) ++back;
        const bool held = to_goal_m(track[back]) - to_goal_m(track[i]) < least_progress_m;
        if (held && !in_run) {
            in_run = true;
            run_start_s = track[back].t_utc_s;
        }
        if (held) longest_s = std::fmax(longest_s, t - run_start_s);
        if (!held) in_run = false;
    }
    return longest_s;
}

}  // namespace glidepath
