#include "replan/progress_watch.hpp"

#include "flight/glider_flight.hpp"

namespace glidepath {

const char* held_action_name(HeldAction action) {
    switch (action) {
        case HeldAction::none: return "none";
        case HeldAction::not_asked: return "not_asked";
        case HeldAction::next_target: return "next_target";
        case HeldAction::trusted_dacs: return "trusted_dacs";
        case HeldAction::nothing_better: return "nothing_better";
    }
    return "unknown";
}

ProgressCheck check_progress(const DacHistory& history, const TransverseMercator& frame, PlanePoint fix, double now_utc_s,
                             PlanePoint target, double speed_m_s) {
    ProgressCheck check;
    const double latest_allowed_utc_s = now_utc_s - kHeldWindowS;
    double then_utc_s = 0.0;
    GeoPoint then{};
    const auto consider = [&](double t_utc_s, double lat_deg, double lon_deg) {
        if (t_utc_s > latest_allowed_utc_s || (check.known && t_utc_s <= then_utc_s)) return;
        check.known = true;
        then_utc_s = t_utc_s;
        then = GeoPoint{lat_deg, lon_deg};
    };
    for (std::size_t k = 0; k < history.count; ++k) {
        const DiveRecord& d = history.dives[k];
        if (d.track_known) consider(d.start_utc_s, d.start_lat_deg, d.start_lon_deg);
        consider(d.end_utc_s, d.end_lat_deg, d.end_lon_deg);
    }
    if (!check.known) return check;
    check.window_s = now_utc_s - then_utc_s;
    check.progress_m = distance(frame.forward(then), target) - distance(fix, target);
    check.expected_m = speed_m_s * check.window_s;
    check.held = check.progress_m < kHeldProgressFraction * check.expected_m;
    return check;
}

}  // namespace glidepath
