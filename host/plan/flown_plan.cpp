#include "plan/flown_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "replan/commanded_displacement.hpp"
#include "common/utc_time.hpp"
#include "base/gliderdos_files.hpp"
#include "plan/route_lists.hpp"

namespace glidepath {

// The vehicle the mission describes, with or without current correction.
VehicleModel vehicle_model(const Mission& m, bool current_correction) {
    VehicleModel v;
    v.speed_m_s = m.speed_m_s;
    v.vertical_speed_m_s = m.vertical_speed_m_s;
    v.surface_interval_s = m.surface_interval_h * 3600.0;
    v.surface_time_s = m.surface_time_min * 60.0;
    v.waypoint_radius_m = m.waypoint_radius_m;
    v.altitude_margin_m = m.altitude_margin_m;
    v.current_correction = current_correction;
    return v;
}

// The plan's own flights (defaults::kPrediction...): 20 s steps, and a
// flight held two days (no waypoint passed, and less than a tenth of the way
// the glider's speed covers made good toward the one it steers for) ends,
// counted as not arriving: it would have flown on, up to flight_limit_s,
// weeks; almost every flight of a plan in a strong current that failed
// was such a one, and they cost most of its compute.
VehicleModel plan_flight_vehicle(const Mission& m, bool current_correction) {
    VehicleModel v = vehicle_model(m, current_correction);
    v.held_window_s = defaults::kPredictionHeldWindowS;
    v.step_s = defaults::kPredictionStepS;
    return v;
}


namespace {

// The goto lists as the vehicle model flies them (views into `points`).
// Each waypoint as its goto file carries it (rounded to 0.0001 minute):
// where the route flies close to the edge of what the glider can do, that
// rounding can decide whether it arrives.
std::vector<FlightList> flight_lists(const PlannedMission& plan, const TransverseMercator& frame,
                                     std::vector<std::vector<PlanePoint>>& points) {
    points.clear();
    for (const GotoList& list : plan.goto_lists) {
        points.emplace_back();
        for (const RouteWaypoint& w : list.waypoints) {
            const GeoPosition& g = w.commanded ? *w.commanded : w.geo;
            points.back().push_back(frame.forward(
                GeoPoint{gliderdos_written_degrees(g.lat_deg), gliderdos_written_degrees(g.lon_deg)}));
        }
    }
    std::vector<FlightList> lists;
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        lists.push_back(FlightList{points[k].data(), points[k].size(), plan.goto_lists[k].climb_to_m,
                                   plan.goto_lists[k].dive_to_m, plan.list_when_wpt_dist_m});
    }
    return lists;
}

// How long a flight of the plan may take before it counts as not arriving.
double flight_limit_s(const PlannedMission& plan) {
    const double ideal_s = plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s;
    return std::max(30.0 * 86400.0, 4.0 * ideal_s);
}

// The route's lists flown by the vehicle model; `passed` gets each route
// waypoint's passing time after the start (when the glider switched past
// its commanded point), `passed_at` where the glider truly was then.
FlightPrediction fly(const PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame, const VehicleModel& vehicle,
                     std::vector<double>& passed, std::vector<PlanePoint>* passed_at = nullptr) {
    std::vector<std::vector<PlanePoint>> points;
    const std::vector<FlightList> lists = flight_lists(plan, frame, points);
    const std::size_t count = plan.route.size() > 0 ? plan.route.size() - 1 : 0;
    passed.assign(count, 0.0);
    if (passed_at != nullptr) passed_at->assign(count, PlanePoint{});
    return predict_flight(field, vehicle, plan.request.start,
                          plan.request.depart_utc_s, plan.request.goal, lists.data(), lists.size(), flight_limit_s(plan), passed.data(),
                          passed_at != nullptr ? passed_at->data() : nullptr);
}

}  // namespace

std::vector<FlownTrackPoint> flown_track(const PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame) {
    std::vector<std::vector<PlanePoint>> points;
    const std::vector<FlightList> lists = flight_lists(plan, frame, points);
    std::size_t waypoints = 0;
    for (const FlightList& l : lists) waypoints += l.count;
    std::vector<double> passed_utc_s(waypoints);
    std::vector<PlanePoint> passed_at(waypoints);
    const std::size_t capacity = 4096;
    std::vector<PlanePoint> surfaced_at(capacity);
    std::vector<double> surfaced_utc_s(capacity);
    SurfacingTrace trace{surfaced_at.data(), surfaced_utc_s.data(), capacity};
    const FlightPrediction flight =
        predict_flight(field, plan_flight_vehicle(plan.mission, plan.current_correction), plan.request.start, plan.request.depart_utc_s,
                       plan.request.goal, lists.data(), lists.size(), flight_limit_s(plan), passed_utc_s.data(), passed_at.data(), &trace);
    std::vector<FlownTrackPoint> track{{plan.request.depart_utc_s, plan.request.start, FlownTrackPoint::Kind::start}};
    for (std::size_t k = 0; k < waypoints; ++k) {
        if (std::isfinite(passed_utc_s[k])) track.push_back({passed_utc_s[k], passed_at[k], FlownTrackPoint::Kind::waypoint});
    }
    for (std::size_t k = 0; k < trace.count; ++k) track.push_back({surfaced_utc_s[k], surfaced_at[k], FlownTrackPoint::Kind::surfacing});
    if (flight.arrived()) track.push_back({flight.arrival_utc_s, flight.final_position, FlownTrackPoint::Kind::arrival});
    std::stable_sort(track.begin(), track.end(), [](const FlownTrackPoint& a, const FlownTrackPoint& b) { return a.t_utc_s < b.t_utc_s; });
    return track;
}

namespace {

bool sooner(const FlightPrediction& a, const FlightPrediction& b) {
    return a.arrived() && (!b.arrived() || a.arrival_utc_s < b.arrival_utc_s);
}

// Commands route waypoint k + 1 at its planned point plus offsets[k] (none
// where the offset is zero) and rebuilds the goto lists.
void command_offsets(PlannedMission& plan, const TransverseMercator& frame, const std::vector<PlanePoint>& offsets) {
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        RouteWaypoint& w = plan.route[k + 1];
        if (offsets[k].x_m == 0.0 && offsets[k].y_m == 0.0) {
            w.commanded.reset();
            continue;
        }
        w.commanded_position = PlanePoint{w.plan.position.x_m + offsets[k].x_m, w.plan.position.y_m + offsets[k].y_m};
        const GeoPoint g = frame.inverse(w.commanded_position);
        w.commanded = GeoPosition{g.lat_deg, g.lon_deg};
    }
    split_route(plan);
}


// Displaced waypoints (GENIoS-style, Chang et al. 2015): the glider switches
// past a waypoint when its dead reckoning says it is there, while the
// current its estimate leaves out has carried it elsewhere. Each commanded
// point is moved by half the miss, the planned point less where the vehicle
// model's glider truly was when it switched, and the lists are flown again
// (a damped fixed-point iteration; it does not always converge, because a
// moved point moves the surfacings). The soonest of those flights is kept if it
// arrives sooner than `flight` (the lists as they stand); a commanded point
// whose way from the planned point crosses land, shallows or a restricted
// area is not moved (each iteration: displace_step, shared with the onboard
// replanner). `passed` then holds the kept flight's passing times.
bool displace_waypoints(PlannedMission& plan, const PlanningSpace& space, const TransverseMercator& frame,
                        bool current_correction, FlightPrediction& flight, std::vector<double>& passed) {
    const std::size_t count = plan.route.size() - 1;
    std::vector<PlanePoint> planned(count), commanded(count), offsets(count), best_offsets(count), passed_at;
    for (std::size_t k = 0; k < count; ++k) planned[k] = commanded[k] = plan.route[k + 1].plan.position;
    std::vector<double> trial_passed;
    bool improved = false;
    const VehicleModel vehicle = plan_flight_vehicle(plan.mission, current_correction);
    FlightPrediction trial = fly(plan, space.field(), frame, vehicle, trial_passed, &passed_at);
    for (int iteration = 0; iteration < kDisplacementIterations; ++iteration) {
        if (displace_step(space, planned.data(), passed_at.data(), count, trial.arrived(), commanded.data()).done()) break;
        for (std::size_t k = 0; k < count; ++k) {
            offsets[k] = PlanePoint{commanded[k].x_m - planned[k].x_m, commanded[k].y_m - planned[k].y_m};
        }
        command_offsets(plan, frame, offsets);
        trial = fly(plan, space.field(), frame, vehicle, trial_passed, &passed_at);
        if (sooner(trial, flight)) {
            flight = trial;
            passed = trial_passed;
            best_offsets = offsets;
            improved = true;
        }
    }
    command_offsets(plan, frame, improved ? best_offsets : std::vector<PlanePoint>(count));
    return improved;
}

// The plan as the glider will fly it: its goto lists flown by the vehicle
// model through the forecast (surfacings, drift at the surface, steering by
// the last dive's current), with current correction on and off unless the
// mission fixes it; the faster is the plan's. When the straight line flown
// the same way arrives sooner (and crosses no land, shallows or restricted
// area), it becomes the route. Every route time, the
// targets' and the lists', is then the predicted passing time.
// Records in `plan` the forecast's last time and the first waypoint the
// route passes after it (from which the current was held), and notes that.
void record_held_forecast(PlannedMission& plan, const CurrentField& field) {
    const double end_utc_s = field.last_time_utc_s();
    plan.forecast_end_utc_s = end_utc_s;
    plan.forecast_one_step = field.first_time_utc_s() == end_utc_s;
    plan.forecast_held_from_waypoint.reset();
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        if (plan.route[k].plan.arrival_utc_s > end_utc_s) {
            plan.forecast_held_from_waypoint = k;
            break;
        }
    }
    if (plan.forecast_one_step) {
        // One time step: the forecast is steady, held for the whole mission
        // here and (forecast_hold_s at its largest) on board.
        plan.notes.push_back("the forecast has one time step (" + format_iso8601_utc(static_cast<std::int64_t>(end_utc_s)) +
                             ", a daily or monthly mean): its currents are held for the whole mission, by the plan and by "
                             "the onboard replanner (forecast_hold_s 31536000 in mission_plan.gpm, its largest)");
        return;
    }
    if (plan.forecast_held_from_waypoint) {
        plan.notes.push_back("the plan outlasts the forecast, which ends at " +
                             format_iso8601_utc(static_cast<std::int64_t>(end_utc_s)) +
                             ": its last currents are held from waypoint " +
                             std::to_string(*plan.forecast_held_from_waypoint) +
                             " on, and the onboard replanner may hold them as long again, plus a day "
                             "(forecast_hold_s in mission_plan.gpm)");
    }
}

// A way of flying the route: the steering mode, the commanded points and
// the vehicle model's flights, exact and with estimate errors.
struct FlightCandidate {
    bool current_correction = true;
    double list_when_wpt_dist_m = 0.0;  // PlannedMission's
    std::vector<std::optional<GeoPosition>> commanded;  // per route waypoint
    FlightSpread spread;
    std::vector<double> passed;                        // the exact flight's
};

// `plan`'s lists as they stand, flown exactly and with estimate errors.
// `incumbent` (if any): the best so far, against which the error flights
// may be skipped or cut (predict_flight_spread); with `cut_exact`, the
// exact flight too is flown no longer than a minute past a robust
// incumbent's latest arrival (beyond it this candidate cannot be chosen;
// not for a flight whose own time is reported, the straight line's).
FlightCandidate fly_candidate(const PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame,
                              bool current_correction, const FlightCandidate* incumbent, bool cut_exact = true) {
    FlightCandidate c;
    c.current_correction = current_correction;
    c.list_when_wpt_dist_m = plan.list_when_wpt_dist_m;
    for (const RouteWaypoint& w : plan.route) c.commanded.push_back(w.commanded);
    std::vector<std::vector<PlanePoint>> points;
    const std::vector<FlightList> lists = flight_lists(plan, frame, points);
    c.passed.assign(plan.route.size() > 0 ? plan.route.size() - 1 : 0, 0.0);
    double limit_s = flight_limit_s(plan);
    if (cut_exact && incumbent != nullptr && incumbent->spread.arrives_robustly()) {
        limit_s = std::min(limit_s, incumbent->spread.latest_arrival_utc_s - plan.request.depart_utc_s + kCutBeyondIncumbentS);
    }
    c.spread = predict_flight_spread(field, plan_flight_vehicle(plan.mission, current_correction), plan.mission.estimate_errors,
                                     plan.request.start, plan.request.depart_utc_s, plan.request.goal, lists.data(),
                                     lists.size(), limit_s, c.passed.data(), nullptr,
                                     incumbent != nullptr ? &incumbent->spread : nullptr);
    return c;
}

}  // namespace

void refly_whole_plan(PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame) {
    const FlightCandidate c = fly_candidate(plan, field, frame, plan.current_correction, nullptr, false);
    plan.flight = c.spread.exact;
    plan.flight_spread = c.spread;
}

void fly_plan(PlannedMission& plan, const PlanningSpace& space, const TransverseMercator& frame) {
    const CurrentField& field = space.field();
    const Mission& m = plan.mission;
    std::vector<bool> modes;
    if (m.current_correction != CurrentCorrection::off) modes.push_back(true);
    if (m.current_correction != CurrentCorrection::on) modes.push_back(false);
    // Each steering mode with the planned points commanded, then the
    // better mode with displaced ones; the candidate preferred (robust to
    // estimate errors, then soonest) is the plan's.
    std::optional<FlightCandidate> chosen;
    const auto consider = [&](FlightCandidate c) {
        if (!chosen || flies_better(c.spread, chosen->spread)) chosen = std::move(c);
    };
    for (RouteWaypoint& w : plan.route) w.commanded.reset();
    plan.list_when_wpt_dist_m = 0.0;
    split_route(plan);
    for (bool mode : modes) consider(fly_candidate(plan, field, frame, mode, chosen ? &*chosen : nullptr));
    FlightPrediction flight = chosen->spread.exact;
    std::vector<double> passed = chosen->passed;
    const bool mode = chosen->current_correction;
    if (displace_waypoints(plan, space, frame, mode, flight, passed)) consider(fly_candidate(plan, field, frame, mode, &*chosen));
    // Not robust with the mission's radius: the planned points with the
    // lists switching wider, so that a point missed in a strong current is
    // passed on rather than steered back to.
    // (The chosen candidate's commanded points are set back below.)
    if (!chosen->spread.arrives_robustly()) {
        for (RouteWaypoint& w : plan.route) w.commanded.reset();
        split_route(plan);
        for (const double radius_m : kWideListRadiiM) {
            if (radius_m <= m.waypoint_radius_m) continue;
            plan.list_when_wpt_dist_m = radius_m;
            for (bool wide_mode : modes) consider(fly_candidate(plan, field, frame, wide_mode, &*chosen));
            if (chosen->spread.arrives_robustly()) break;
        }
    }
    plan.list_when_wpt_dist_m = chosen->list_when_wpt_dist_m;
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        plan.route[k].commanded = chosen->commanded[k];
        if (chosen->commanded[k]) plan.route[k].commanded_position = frame.forward(GeoPoint{chosen->commanded[k]->lat_deg, chosen->commanded[k]->lon_deg});
    }
    split_route(plan);
    plan.flight = chosen->spread.exact;
    plan.current_correction = chosen->current_correction;
    // The straight line, flown with correction on: what a pilot would do;
    // waypoints on it at the subordinate target spacing, so that a replan
    // on board still has targets.
    PlannedMission straight = plan;
    relink(straight);
    straight.route = {plan.route.front()};
    const PlanePoint a = plan.request.start, b = plan.request.goal;
    const double spacing_m = std::max(1.0, m.subordinate_target_spacing_km * 1000.0);
    const int pieces = std::max(1, static_cast<int>(std::ceil(plan.straight_line_length_m / spacing_m)));
    const double ideal_s = plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s;
    for (int k = 1; k <= pieces; ++k) {
        const double f = static_cast<double>(k) / pieces;
        RouteWaypoint w = plan.route.back();
        w.commanded.reset();
        w.climb_to_m = plan.goto_lists.front().climb_to_m;
        w.dive_to_m = plan.goto_lists.front().dive_to_m;
        if (k < pieces) {
            w.plan.position = PlanePoint{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
            const GeoPoint g = frame.inverse(w.plan.position);
            w.geo = GeoPosition{g.lat_deg, g.lon_deg};
            w.ideal_arrival_utc_s = plan.request.depart_utc_s + f * ideal_s;
            w.plan.arrival_utc_s = w.ideal_arrival_utc_s;
        }
        straight.route.push_back(w);
    }
    split_route(straight);
    FlightCandidate straight_candidate = fly_candidate(straight, field, frame, true, &*chosen, /*cut_exact=*/false);
    const FlightPrediction& straight_flight = straight_candidate.spread.exact;
    if (straight_flight.arrived() && space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none) plan.straight_line_flown_s = straight_flight.arrival_utc_s - plan.request.depart_utc_s;
    // Only a straight line clear of land, shallows and restricted areas.
    const bool straight_clear = space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none;
    if (straight_clear && flies_better(straight_candidate.spread, chosen->spread)) {
        plan.notes.push_back("the straight line, flown with current correction, arrives sooner (or more surely with the glider's estimate errors) than the planned track "
                             "flown by the glider's own steering: the plan is the straight line");
        plan.route = straight.route;
        plan.route_length_m = plan.straight_line_length_m;
        plan.flight = straight_flight;
        plan.current_correction = true;
        chosen = std::move(straight_candidate);
    }
    plan.flight_spread = chosen->spread;
    const std::vector<double>& best_passed = chosen->passed;
    if (!plan.flight.arrived()) {
        plan.notes.push_back(std::string("the glider's own steering does not reach the goal through the forecast (") +
                             flight_end_name(plan.flight.end) + "): the times are those of ideal steering");
        split_route(plan);
        record_held_forecast(plan, field);
        return;
    }
    if (plan.list_when_wpt_dist_m > 0.0) {
        char text[400];
        std::snprintf(text, sizeof text,
                      "the goto lists switch waypoints within %.0f m (list_when_wpt_dist), not the mission's %.0f m: with "
                      "%.0f m the glider's own steering misses waypoints in the current and steers back upstream to them "
                      "(the goal is still reached within %.0f m)",
                      plan.list_when_wpt_dist_m, m.waypoint_radius_m, m.waypoint_radius_m, m.waypoint_radius_m);
        plan.notes.push_back(text);
    }
    std::size_t displaced = 0;
    for (const RouteWaypoint& w : plan.route) displaced += w.commanded ? 1 : 0;
    if (displaced > 0) {
        plan.notes.push_back(std::to_string(displaced) + " of " + std::to_string(plan.route.size() - 1) +
                             " waypoints are commanded displaced from the planned track, so that the glider's own "
                             "steering and dead reckoning carry it through the planned points (plan.json "
                             "waypoints[].commanded)");
    }
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        if (std::isfinite(best_passed[k - 1])) plan.route[k].plan.arrival_utc_s = best_passed[k - 1];
    }
    plan.route.back().plan.arrival_utc_s = plan.flight.arrival_utc_s;
    split_route(plan);
    record_held_forecast(plan, field);
}

bool flies_better(const PlannedMission& a, const PlannedMission& b) { return flies_better(a.flight_spread, b.flight_spread); }

bool flies_robustly(const PlannedMission& plan) { return plan.flight_spread.arrives_robustly(); }

}  // namespace glidepath
