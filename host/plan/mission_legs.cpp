// A mission through targets (mission.via, then the goal): one leg planned to
// each in turn, departing when the last arrives, joined into one plan. The
// legs share the mission's settings; the first leg's choice of current
// correction (u_use_current_correction is one setting for the mission) is
// kept for the rest. The joined plan is flown once more whole, from the
// start through every goto list, for its flight and error flights.
#include <algorithm>
#include <string>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "plan/flown_plan.hpp"
#include "plan/mission_planner.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

std::string leg_name(std::size_t k, std::size_t count) {
    return "leg " + std::to_string(k + 1) + " of " + std::to_string(count);
}

// `leg` appended to `whole` (whose last waypoint is the leg's start).
void append_leg(PlannedMission& whole, const PlannedMission& leg) {
    const std::size_t offset = whole.route.size() - 1;
    whole.route.insert(whole.route.end(), leg.route.begin() + 1, leg.route.end());
    whole.unsmoothed.insert(whole.unsmoothed.end(), leg.unsmoothed.begin() + 1, leg.unsmoothed.end());
    whole.subordinate_targets.insert(whole.subordinate_targets.end(), leg.subordinate_targets.begin(), leg.subordinate_targets.end());
    whole.goto_lists.insert(whole.goto_lists.end(), leg.goto_lists.begin(), leg.goto_lists.end());
    whole.route_length_m += leg.route_length_m;
    whole.compute_s += leg.compute_s;
    whole.route_compute_s += leg.route_compute_s;
    whole.route_at_speed_s += leg.route_at_speed_s;
    whole.straight_line_length_m += leg.straight_line_length_m;
    whole.straight_line_no_current_s += leg.straight_line_no_current_s;
    whole.straight_line_time_s = whole.straight_line_time_s && leg.straight_line_time_s
                                     ? std::optional<double>(*whole.straight_line_time_s + *leg.straight_line_time_s)
                                     : std::nullopt;
    whole.straight_line_flown_s = whole.straight_line_flown_s && leg.straight_line_flown_s
                                      ? std::optional<double>(*whole.straight_line_flown_s + *leg.straight_line_flown_s)
                                      : std::nullopt;
    PlanResult& s = whole.search;
    s.arrival_utc_s = leg.search.arrival_utc_s;
    s.path_length_m += leg.search.path_length_m;
    s.expansions += leg.search.expansions;
    s.edges_evaluated += leg.search.edges_evaluated;
    s.fan_vertices += leg.search.fan_vertices;
    s.bound_expansions += leg.search.bound_expansions;
    s.edges_bounded_out += leg.search.edges_bounded_out;
    s.deferred_expansions += leg.search.deferred_expansions;
    if (!whole.forecast_held_from_waypoint && leg.forecast_held_from_waypoint) {
        whole.forecast_held_from_waypoint = offset + *leg.forecast_held_from_waypoint;
    }
    whole.list_when_wpt_dist_m = std::max(whole.list_when_wpt_dist_m, leg.list_when_wpt_dist_m);
    PlanRequest& r = whole.request;
    r.goal = leg.request.goal;
    r.region_min = PlanePoint{std::min(r.region_min.x_m, leg.request.region_min.x_m), std::min(r.region_min.y_m, leg.request.region_min.y_m)};
    r.region_max = PlanePoint{std::max(r.region_max.x_m, leg.request.region_max.x_m), std::max(r.region_max.y_m, leg.request.region_max.y_m)};
    for (const std::string& note : leg.notes) {
        if (std::find(whole.notes.begin(), whole.notes.end(), note) == whole.notes.end()) whole.notes.push_back(note);
    }
}

}  // namespace

PlannedMission plan_mission(const LoadedTile& tile, const MissionField& field, const Mission& mission) {
    if (mission.via.empty()) {
        PlannedMission plan = plan_single_leg(tile, field, mission);
        for (const std::string& note : mission.targets_notes) plan.notes.insert(plan.notes.begin(), note);
        return plan;
    }
    if (!mission.start) throw InputError("no start: give --start LAT,LON or [mission] start (the goto list gives the targets, not where the glider is)");
    if (!mission.goal) throw InputError("no goal: give --goal LAT,LON or [mission] goal");
    std::vector<GeoPosition> targets = mission.via;
    targets.push_back(*mission.goal);
    PlannedMission whole;
    Mission leg_mission = mission;
    leg_mission.via.clear();
    leg_mission.targets_notes.clear();
    for (std::size_t k = 0; k < targets.size(); ++k) {
        leg_mission.goal = targets[k];
        PlannedMission leg;
        try {
            leg = plan_single_leg(tile, field, leg_mission);
        } catch (const NoRouteError& error) {
            throw NoRouteError(leg_name(k, targets.size()) + " (to target " + std::to_string(k + 1) + "): " + error.what());
        } catch (const InputError& error) {
            throw InputError(leg_name(k, targets.size()) + " (to target " + std::to_string(k + 1) + "): " + error.what());
        }
        relink(leg);
        if (k == 0) {
            whole = leg;
            relink(whole);
            // One u_use_current_correction for the whole mission: the first leg's.
            leg_mission.current_correction = leg.current_correction ? CurrentCorrection::on : CurrentCorrection::off;
        } else {
            append_leg(whole, leg);
        }
        leg_mission.start = targets[k];
        leg_mission.depart_utc_s = static_cast<std::int64_t>(leg.route.back().plan.arrival_utc_s);
    }
    // The first leg's mission has every default resolved (plan_single_leg);
    // the whole mission's start, goal and targets are the input's.
    const std::optional<std::int64_t> depart = mission.depart_utc_s;
    whole.mission.start = mission.start;
    whole.mission.goal = mission.goal;
    whole.mission.depart_utc_s = depart;
    whole.mission.via = mission.via;
    whole.mission.targets_notes = mission.targets_notes;
    whole.mission.current_correction = mission.current_correction;
    relink(whole);
    // The joined lists flown whole from the start: the mission's own flight.
    const double legs_arrival_utc_s = whole.route.back().plan.arrival_utc_s;
    refly_whole_plan(whole, field.field(), tile_frame(tile.tile.header));
    for (auto note = mission.targets_notes.rbegin(); note != mission.targets_notes.rend(); ++note) whole.notes.insert(whole.notes.begin(), *note);
    whole.notes.push_back("planned leg by leg to each of the " + std::to_string(targets.size()) +
                          " targets in turn (each departing when the last arrives); the straight line is the targets' "
                          "legs, each straight; the legs' lists flown whole from the start " +
                          (whole.flight.arrived() ? "arrive " + format_iso8601_utc(static_cast<std::int64_t>(whole.flight.arrival_utc_s)) +
                                                        " (the legs: " + format_iso8601_utc(static_cast<std::int64_t>(legs_arrival_utc_s)) + ")"
                                                  : std::string("do not arrive")));
    return whole;
}

}  // namespace glidepath
