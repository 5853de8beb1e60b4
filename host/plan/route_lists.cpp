#include "plan/route_lists.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace glidepath {

// The smoothed path as the route (geographic, with profiles, the times of
// ideal steering) and the lattice path as `unsmoothed`.
void set_route(PlannedMission& plan, const TransverseMercator& frame, const std::vector<PlanWaypoint>& path,
               const std::vector<PlanWaypoint>& lattice_path) {
    const Mission& m = plan.mission;
    plan.route.clear();
    plan.unsmoothed.clear();
    plan.route_length_m = 0.0;
    const auto to_route = [&](const PlanWaypoint& w) {
        RouteWaypoint out;
        out.plan = w;
        const GeoPoint g = frame.inverse(w.position);
        out.geo = GeoPosition{g.lat_deg, g.lon_deg};
        if (w.profile_index >= 0) {
            out.climb_to_m = plan.profiles[static_cast<std::size_t>(w.profile_index)].climb_to_m;
            out.dive_to_m = plan.profiles[static_cast<std::size_t>(w.profile_index)].dive_to_m;
        }
        return out;
    };
    for (const PlanWaypoint& w : lattice_path) plan.unsmoothed.push_back(to_route(w));
    for (const PlanWaypoint& w : path) plan.route.push_back(to_route(w));
    // Waypoints report the geographic start and goal exactly as given.
    plan.route.front().geo = *m.start;
    plan.route.back().geo = *m.goal;
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        plan.route_length_m += std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                                          plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
    }
    for (RouteWaypoint& w : plan.route) w.ideal_arrival_utc_s = w.plan.arrival_utc_s;
    for (RouteWaypoint& w : plan.unsmoothed) w.ideal_arrival_utc_s = w.plan.arrival_utc_s;
}

// The route's subordinate targets and goto lists (copies of route
// waypoints, with their times).
void split_route(PlannedMission& plan) {
    const Mission& m = plan.mission;
    plan.subordinate_targets.clear();
    plan.goto_lists.clear();
    // Subordinate targets: a route waypoint at least every spacing along the
    // route (the first waypoint past each multiple), and the goal.
    const double spacing_m = std::max(1.0, m.subordinate_target_spacing_km * 1000.0);
    double along = 0.0, next_target = spacing_m;
    std::vector<std::size_t> target_indices;
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        along += std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                            plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
        if (along >= next_target || k + 1 == plan.route.size()) {
            target_indices.push_back(k);
            while (next_target <= along) next_target += spacing_m;
        }
    }
    for (std::size_t index : target_indices) plan.subordinate_targets.push_back(plan.route[index]);

    // Goto lists: the waypoints up to each subordinate target, split so that
    // none holds more than max_waypoints_per_list; never truncated.
    std::size_t first = 1;
    for (std::size_t target : target_indices) {
        for (std::size_t begin = first; begin <= target;) {
            const std::size_t end = std::min(target + 1, begin + static_cast<std::size_t>(m.max_waypoints_per_list));
            GotoList list;
            std::map<std::pair<double, double>, double> distance_by_profile;
            for (std::size_t k = begin; k < end; ++k) {
                list.waypoints.push_back(plan.route[k]);
                const double leg_m = std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                                                plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
                distance_by_profile[{plan.route[k].climb_to_m, plan.route[k].dive_to_m}] += leg_m;
            }
            double longest = -1.0;
            for (const auto& [profile, metres] : distance_by_profile) {
                if (metres > longest) {
                    longest = metres;
                    list.climb_to_m = profile.first;
                    list.dive_to_m = profile.second;
                }
            }
            plan.goto_lists.push_back(std::move(list));
            begin = end;
        }
        first = target + 1;
    }
}

}  // namespace glidepath
