// Replanner::respond_to_hold: what a replan tries when the watch on
// progress finds the glider held (replanner.hpp, progress_watch.hpp).
#include "replan/replanner.hpp"

namespace glidepath {

bool Replanner::respond_to_hold(const tile::TileHeader& h, const TileCurrentModel& forecast, const CurrentField& corrected,
                                double forecast_end_utc_s, const MissionPlanFile& plan, PlanePoint fix, double now,
                                const PlanePoint* targets, std::size_t k, PlanePoint measured, ReplanResult& result) {
    const std::size_t last = plan.target_count - 1;
    // A route to target `t` through `field`, taken if its flight gets there.
    const auto route_to = [&](const CurrentField& field, std::size_t t, HeldAction action) {
        ReplanResult alternative = result;
        alternative.waypoint_count = 0;
        alternative.displaced_count = 0;
        alternative.list_when_wpt_dist_m = 0.0;
        alternative.kept_eta_utc_s = 0.0;
        alternative.eta_flown = false;
        TargetSearch search;
        const bool searched = search_target(h, field, plan, fix, now, targets[t], t, t == last, measured, alternative, search);
        result.expansions = alternative.expansions;
        // (A window too small for the wider search: the caller decodes more and replans.)
        if (alternative.sampled_beyond_window) result.sampled_beyond_window = true;
        if (!searched || !search.have_route || !alternative.eta_flown) return false;
        if (plan.commanded_waypoints) {
            (void)displace_commanded(field, plan, fix, now, targets[t], measured, alternative, search.result_spread);
        }
        alternative.held_action = action;
        result = alternative;
        return true;
    };
    if (plan.held_response == 0) {
        result.held_action = HeldAction::not_asked;
        return false;
    }
    // A subordinate target the glider has not come nearer in a day: on to the next.
    if (k < last && route_to(corrected, k + 1, HeldAction::next_target)) return true;
    if (plan.held_response >= 2) {
        // The forecast has been wrong near the track for a day: the newest
        // DAC's residual trusted along the way, not only around the fix.
        const EstimatedField trusting(forecast, result.estimate, kHeldTrustScale * plan.dac_length_scale_m,
                                      kHeldTrustScale * plan.dac_time_scale_s, forecast_end_utc_s);
        if (route_to(trusting, k, HeldAction::trusted_dacs)) return true;
    }
    result.held_action = HeldAction::nothing_better;
    return false;
}

}  // namespace glidepath
