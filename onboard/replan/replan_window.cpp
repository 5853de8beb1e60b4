#include "replan/replan_window.hpp"

#include <cmath>

namespace glidepath {

namespace {

void include(ReplanReach& reach, PlanePoint p) {
    reach.min.x_m = std::fmin(reach.min.x_m, p.x_m);
    reach.min.y_m = std::fmin(reach.min.y_m, p.y_m);
    reach.max.x_m = std::fmax(reach.max.x_m, p.x_m);
    reach.max.y_m = std::fmax(reach.max.y_m, p.y_m);
}

}  // namespace

ReplanReach replan_reach(const TransverseMercator& frame, const MissionPlanFile& plan, const SurfacingState& state,
                         const DacHistory& history, const CurrentGotoList* current, double forecast_end_utc_s) {
    const PlanePoint fix = frame.forward(GeoPoint{state.lat_deg, state.lon_deg});
    const double usable_end_utc_s = usable_forecast_end_utc_s(forecast_end_utc_s, state.time_utc_s, plan);
    ReplanReach reach;
    reach.min = reach.max = fix;
    reach.start_utc_s = reach.end_utc_s = state.time_utc_s;
    PlanePoint targets[kMaxTargets];
    for (std::size_t k = 0; k < plan.target_count; ++k) {
        targets[k] = frame.forward(GeoPoint{plan.targets[k].lat_deg, plan.targets[k].lon_deg});
    }
    // The next target, and the ones after it while the replanner may skip
    // it (close, or not to be met in time or within the forecast even by
    // the slowest reckoning: the tile's largest current is not known yet).
    const std::size_t first = first_target_not_passed(fix, targets, plan.target_count);
    for (std::size_t k = first; k < plan.target_count; ++k) {
        const double to_go_m = distance(fix, targets[k]);
        include(reach, targets[k]);
        const double slowest_s = state.time_utc_s + to_go_m / plan.speed_m_s;
        const bool kept = to_go_m >= plan.target_close_m &&
                          slowest_s <= std::fmin(plan.targets[k].planned_utc_s + plan.lateness_tolerance_s, usable_end_utc_s);
        // Late arrivals are searched for up to the lateness tolerance; a
        // slower crossing than 1.5 times the still-water time, or one that
        // needs more than half a day beyond, reaches past the window, which
        // the replan notices (the window is then widened).
        const double by_s = std::fmax(plan.targets[k].planned_utc_s + plan.lateness_tolerance_s,
                                      state.time_utc_s + 1.5 * to_go_m / plan.speed_m_s) + 43200.0;
        reach.end_utc_s = std::fmax(reach.end_utc_s, by_s);
        if (kept) break;
    }
    // Past the forecast's end only its last step is read (held).
    reach.end_utc_s = std::fmin(reach.end_utc_s, forecast_end_utc_s);
    reach.start_utc_s = std::fmin(reach.start_utc_s, forecast_end_utc_s);
    // The dives the estimate compares with the forecast.
    if (state.has_previous_fix) {
        include(reach, frame.forward(GeoPoint{state.previous_lat_deg, state.previous_lon_deg}));
        reach.start_utc_s = std::fmin(reach.start_utc_s, state.previous_time_utc_s);
    }
    for (std::size_t k = 0; k < history.count; ++k) {
        const DiveRecord& dive = history.dives[k];
        include(reach, frame.forward(GeoPoint{dive.start_lat_deg, dive.start_lon_deg}));
        include(reach, frame.forward(GeoPoint{dive.end_lat_deg, dive.end_lon_deg}));
        reach.start_utc_s = std::fmin(reach.start_utc_s, dive.start_utc_s);
    }
    if (current != nullptr) {
        for (std::size_t k = 0; k < current->count; ++k) include(reach, current->waypoints[k]);
    }
    // The search area's margin around all of it.
    reach.min.x_m -= plan.region_margin_m;
    reach.min.y_m -= plan.region_margin_m;
    reach.max.x_m += plan.region_margin_m;
    reach.max.y_m += plan.region_margin_m;
    return reach;
}

}  // namespace glidepath
