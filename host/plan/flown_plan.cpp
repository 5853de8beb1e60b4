#include "plan/flown_plan.hpp"

#include <algorithm>
#include <cmath>

#include "common/utc_time.hpp"
#include "gliderdos_files.hpp"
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
            points.back().push_back(frame.forward(
                GeoPoint{gliderdos_written_degrees(w.geo.lat_deg), gliderdos_written_degrees(w.geo.lon_deg)}));
        }
    }
    std::vector<FlightList> lists;
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        lists.push_back(FlightList{points[k].data(), points[k].size(), plan.goto_lists[k].climb_to_m,
                                   plan.goto_lists[k].dive_to_m});
    }
    return lists;
}

// The route's lists flown by the vehicle model; `passed` gets each route
// waypoint's passing time after the start.
FlightPrediction fly(const PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame, bool current_correction,
                     std::vector<double>& passed) {
    std::vector<std::vector<PlanePoint>> points;
    const std::vector<FlightList> lists = flight_lists(plan, frame, points);
    passed.assign(plan.route.size() > 0 ? plan.route.size() - 1 : 0, 0.0);
    const double ideal_s = plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s;
    const double max_s = std::max(30.0 * 86400.0, 4.0 * ideal_s);
    return predict_flight(field, vehicle_model(plan.mission, current_correction), plan.request.start,
                          plan.request.depart_utc_s, plan.request.goal, lists.data(), lists.size(), max_s, passed.data());
}

// The plan as the glider will fly it: its goto lists flown by the vehicle
// model through the forecast (surfacings, drift at the surface, steering by
// the last dive's current), with current correction on and off unless the
// mission fixes it; the faster is the plan's. When the straight line flown
// the same way arrives sooner (and crosses no land, shallows or restricted
// area), it becomes the route. Every route time, the
// targets' and the lists', is then the predicted passing time.
// Where the route's times pass the forecast's last time, the current was
// held from it: say from which waypoint on.
void note_held_forecast(PlannedMission& plan, const CurrentField& field) {
    const double end_utc_s = field.last_time_utc_s();
    plan.forecast_held_from_waypoint.reset();
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        if (plan.route[k].plan.arrival_utc_s > end_utc_s) {
            plan.forecast_held_from_waypoint = k;
            break;
        }
    }
    if (plan.forecast_held_from_waypoint) {
        plan.notes.push_back("the plan outlasts the forecast, which ends at " +
                             format_iso8601_utc(static_cast<std::int64_t>(end_utc_s)) +
                             ": its last currents are held from waypoint " +
                             std::to_string(*plan.forecast_held_from_waypoint) + " on");
    }
}

}  // namespace

void fly_plan(PlannedMission& plan, const PlanningSpace& space, const TransverseMercator& frame) {
    const CurrentField& field = space.field();
    const Mission& m = plan.mission;
    std::vector<bool> modes;
    if (m.current_correction != CurrentCorrection::off) modes.push_back(true);
    if (m.current_correction != CurrentCorrection::on) modes.push_back(false);
    std::vector<double> passed, best_passed;
    const auto better = [](const FlightPrediction& a, const FlightPrediction& b) {
        return a.arrived() && (!b.arrived() || a.arrival_utc_s < b.arrival_utc_s);
    };
    for (bool mode : modes) {
        const FlightPrediction flight = fly(plan, field, frame, mode, passed);
        if (best_passed.empty() || better(flight, plan.flight)) {
            plan.flight = flight;
            plan.current_correction = mode;
            best_passed = passed;
        }
    }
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
    std::vector<double> straight_passed;
    const FlightPrediction straight_flight = fly(straight, field, frame, true, straight_passed);
    if (straight_flight.arrived() && space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none) plan.straight_line_flown_s = straight_flight.arrival_utc_s - plan.request.depart_utc_s;
    // Only a straight line clear of land, shallows and restricted areas.
    const bool straight_clear = space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none;
    if (straight_clear && better(straight_flight, plan.flight)) {
        plan.notes.push_back("the straight line, flown with current correction, arrives sooner than the planned track "
                             "flown by the glider's own steering: the plan is the straight line");
        plan.route = straight.route;
        plan.route_length_m = plan.straight_line_length_m;
        plan.flight = straight_flight;
        plan.current_correction = true;
        best_passed = straight_passed;
    }
    if (!plan.flight.arrived()) {
        plan.notes.push_back(std::string("the glider's own steering does not reach the goal through the forecast (") +
                             flight_end_name(plan.flight.end) + "): the times are those of ideal steering");
        split_route(plan);
        note_held_forecast(plan, field);
        return;
    }
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        if (std::isfinite(best_passed[k - 1])) plan.route[k].plan.arrival_utc_s = best_passed[k - 1];
    }
    plan.route.back().plan.arrival_utc_s = plan.flight.arrival_utc_s;
    split_route(plan);
    note_held_forecast(plan, field);
}

}  // namespace glidepath
