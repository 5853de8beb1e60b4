#include "plan/route_candidates.hpp"

#include <algorithm>
#include <utility>

#include "common/text_helpers.hpp"
#include "plan/flown_plan.hpp"
#include "plan/route_lists.hpp"

namespace glidepath {

// The ideal time a route with fewer waypoints may give up (Table II marker
// V), as a fraction of the ideal travel time, when the mission sets none.
constexpr double kFewerWaypointsExtraFraction = 0.01;

namespace {

// The lattice the slower-glider fallbacks also try in strong currents: the
// uniform 1 km lattice, whose routes keep farther from what the glider can
// just hold (docs/benchmarks.md).
constexpr double kStrongCurrentUniformSpacingM = 1000.0;

// `plan` with `route_path` as its route, split and flown.
PlannedMission route_candidate(const PlannedMission& plan, const RouteCandidateSearch& search,
                               const std::vector<PlanWaypoint>& route_path) {
    PlannedMission candidate = plan;
    relink(candidate);
    candidate.notes = search.planning_notes;
    set_route(candidate, search.frame, route_path, route_path);
    split_route(candidate);
    fly_plan(candidate, search.space, search.frame);
    candidate.unsmoothed = plan.unsmoothed;
    return candidate;
}

// `candidate` becomes the plan if it flies better.
void keep_if_better(PlannedMission& plan, PlannedMission&& candidate) {
    if (!flies_better(candidate, plan)) return;
    plan = std::move(candidate);
    relink(plan);
}

// `route` with fewer waypoints: at most the ideal time's kFewerWaypointsExtraFraction given up.
std::vector<PlanWaypoint> with_fewer_waypoints(const RouteCandidateSearch& search, std::vector<PlanWaypoint> route,
                                               double depart_utc_s) {
    const double ideal_s = route.back().arrival_utc_s - depart_utc_s;
    route.resize(search.planner.reduce(search.space, route.data(), route.size(), 2, kFewerWaypointsExtraFraction * ideal_s));
    return route;
}

// Planned again as for a glider `factor` x as fast (1: its own, after a
// weighted track; `uniform`: on the uniform lattice), flown, and kept if it
// flies sooner.
void plan_again(PlannedMission& plan, RouteCandidateSearch& search, double factor, bool uniform) {
    const Mission& m = plan.mission;
    const PlanRequest& r = plan.request;
    PlanRequest slower = r;
    slower.travel.speed_m_s = m.speed_m_s * factor;
    // The search's best (unless the mission gave a weight): which route
    // the glider's own steering can fly turns on small differences, and
    // the exact one was flown more often on the Gulf Stream crossings.
    slower.search_weight = m.search_weight.value_or(1.0);
    if (uniform) {
        // (Never finer than the refined lattice: it fits the same memory.)
        slower.lattice_spacing_m = std::max(kStrongCurrentUniformSpacingM, r.lattice_spacing_m);
        slower.coarse_factor = 1;
    }
    if (search.space.build(search.field, slower) != SpaceStatus::ready) return;
    std::vector<PlanWaypoint>& path = search.path;
    const PlanResult found = search.planner.plan(search.space, path.data(), path.size());
    if (found.status != PlanStatus::reached) return;
    const std::size_t found_count = search.planner.smooth(search.space, path.data(), found.waypoint_count);
    const std::vector<PlanWaypoint> smoothed(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(found_count));
    search.planner.refine(search.space, path.data(), found_count);
    const std::vector<PlanWaypoint> refined(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(found_count));
    PlannedMission candidate = route_candidate(plan, search, refined);
    if (!flies_robustly(candidate)) {
        PlannedMission as_smoothed = route_candidate(plan, search, smoothed);
        if (flies_better(as_smoothed, candidate)) candidate = std::move(as_smoothed);
    }
    if (factor == 1.0 && m.extra_time_for_fewer_waypoints_s <= 0.0) {
        // At the glider's own speed, also with fewer waypoints, as the
        // first track was.
        const std::vector<PlanWaypoint> fewer = with_fewer_waypoints(search, refined, r.depart_utc_s);
        if (fewer.size() < refined.size()) {
            PlannedMission reduced = route_candidate(plan, search, fewer);
            if (flies_better(reduced, candidate)) candidate = std::move(reduced);
        }
    }
    if (!flies_better(candidate, plan)) return;
    if (factor == 1.0) {
        candidate.notes.push_back("the track the weighted search found (search_weight " + fixed_text(r.search_weight, 2) +
                                  ") cannot be flown robustly by the glider's own steering; the search's best track "
                                  "(unweighted) is planned instead");
    } else {
        candidate.notes.push_back("the track planned for " + fixed_text(m.speed_m_s, 2) +
                                  " m/s cannot be flown by the glider's own steering (or fails with its estimate "
                                  "errors); planned as for " +
                                  fixed_text(slower.travel.speed_m_s, 2) + " m/s (ideal times are for that speed" +
                                  (uniform ? ", on a uniform " + fixed_text(slower.lattice_spacing_m / 1000.0, 1) + " km lattice)" : ")"));
    }
    plan = std::move(candidate);
    relink(plan);
}

}  // namespace

void fly_route_candidates(PlannedMission& plan, RouteCandidateSearch& search, const std::vector<PlanWaypoint>& unrefined,
                          std::size_t count) {
    // The route as Table II smoothing left it, before refinement moved its
    // waypoints off the lattice: refined tracks can run closer to what the
    // glider can just hold, which its lagging estimate may not. The one
    // the glider's own steering brings in sooner is the plan.
    if (plan.mission.extra_time_for_fewer_waypoints_s <= 0.0) {
        // Fewer, longer legs: the glider switches waypoints by dead
        // reckoning, so each one it passes is where its estimate's error
        // can set it off the track; giving up a little of the ideal time
        // for fewer waypoints often flies sooner (docs/planning.md).
        const std::vector<PlanWaypoint> reduced = with_fewer_waypoints(
            search, std::vector<PlanWaypoint>(search.path.begin(), search.path.begin() + static_cast<std::ptrdiff_t>(count)),
            plan.request.depart_utc_s);
        keep_if_better(plan, route_candidate(plan, search, unrefined));
        if (reduced.size() != count) keep_if_better(plan, route_candidate(plan, search, reduced));  // else nothing removed
    }
    // A track the glider cannot fly by its own steering (a strong current
    // and an estimate that lags it): plan again as for a slower glider,
    // which keeps clear of currents close to its speed, and fly that,
    // refined or, failing that, as smoothed.
    // In strong currents each slower glider is planned on the refined
    // lattice and, if that does not fly robustly, on the uniform 1 km one.
    // A weighted search's track that does not fly robustly is set against
    // the search's best one at the glider's own speed and the first slower
    // glider, whichever flies sooner (on the Labrador shelf the best track
    // flies as planned; at 60W north the slower glider's is sooner).
    const bool weighted_failed = !flies_robustly(plan) && plan.request.search_weight > 1.0 && !plan.mission.search_weight;
    if (weighted_failed) plan_again(plan, search, 1.0, false);
    for (const double factor : {0.8, 0.65, 0.5}) {
        if (flies_robustly(plan) && !(weighted_failed && factor == 0.8)) break;
        plan_again(plan, search, factor, false);
        if (!flies_robustly(plan) && plan.request.coarse_factor > 1) plan_again(plan, search, factor, true);
    }
}

}  // namespace glidepath
