#include "flight/glider_flight.hpp"

#include <cmath>
#include <limits>

#include "glidepath/units.hpp"

namespace glidepath {

const char* flight_end_name(FlightEnd end) {
    switch (end) {
        case FlightEnd::arrived: return "arrived";
        case FlightEnd::out_of_time: return "out_of_time";
        case FlightEnd::left_forecast: return "left_forecast";
        case FlightEnd::aground: return "aground";
        case FlightEnd::held: return "held";
    }
    return "unknown";
}

PlanePoint triangle_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint estimate_m_s) {
    // (sqrt, not hypot: metres and m/s neither overflow nor underflow, and
    // this runs at every step of every flight.)
    const double range_m = std::sqrt(to_target_m.x_m * to_target_m.x_m + to_target_m.y_m * to_target_m.y_m);
    if (!(range_m > 0.0) || !(speed_m_s > 0.0)) return PlanePoint{1.0, 0.0};
    const PlanePoint along{to_target_m.x_m / range_m, to_target_m.y_m / range_m};
    const PlanePoint left{-along.y_m, along.x_m};
    // Crab so that V * sin(crab) cancels the estimated cross-track current.
    const double sine = -(estimate_m_s.x_m * left.x_m + estimate_m_s.y_m * left.y_m) / speed_m_s;
    if (sine >= 1.0 || sine <= -1.0) {
        // No heading holds the bearing: steer straight across the estimated
        // current, on the target's side, and accept being carried.
        const double speed = std::hypot(estimate_m_s.x_m, estimate_m_s.y_m);
        PlanePoint across{-estimate_m_s.y_m / speed, estimate_m_s.x_m / speed};
        if (across.x_m * along.x_m + across.y_m * along.y_m < 0.0) across = PlanePoint{-across.x_m, -across.y_m};
        return across;
    }
    const double cosine = std::sqrt(1.0 - sine * sine);
    return PlanePoint{cosine * along.x_m + sine * left.x_m, cosine * along.y_m + sine * left.y_m};
}

namespace {


// The flight's state between steps.
struct Glider {
    PlanePoint position;            // where it truly is
    PlanePoint believed;            // where it thinks it is: the last fix dead-reckoned
    double t_utc_s = 0.0;
    double depth_m = 0.0;
    bool descending = true;
    double dive_start_utc_s = 0.0;
    PlanePoint dive_start;          // the fix this dive began from
    PlanePoint water_track_m;       // its dead reckoning through the water this dive (heading at believed V)
    PlanePoint estimate_m_s;        // the last dive's average: what it steers by
};

// What a surfacing takes, fixed for the flight: its steps, and the step
// at which the fix is taken (the drift before it counted in the DAC).
struct SurfacingSteps {
    double dt_s = 10.0;
    long steps = 0, before_fix = 0;
};

// At the surface: the dive's average becomes the estimate, then the glider
// drifts with the surface current while it is up. The DAC: (fix -
// dead-reckoned position) over the time under water, with the part of the
// drift before the fix in it. The surfacing is recorded in `trace` if given.
void surface_glider(const CurrentField& field, const SurfacingSteps& surfacing, Glider& g, FlightPrediction& out,
                    SurfacingTrace* trace) {
    const double dt = surfacing.dt_s;
    const double under_s = g.t_utc_s - g.dive_start_utc_s;
    const auto take_fix = [&]() {
        if (!(under_s > 60.0)) return;
        g.estimate_m_s = PlanePoint{(g.position.x_m - g.dive_start.x_m - g.water_track_m.x_m) / under_s,
                                    (g.position.y_m - g.dive_start.y_m - g.water_track_m.y_m) / under_s};
    };
    ++out.surfacings;
    if (trace != nullptr && trace->count < trace->capacity) {
        trace->surfaced_at[trace->count] = g.position;
        trace->surfaced_utc_s[trace->count] = g.t_utc_s;
        ++trace->count;
    }
    // As many steps as the harness takes for the same time (s = 0, dt, ... < surface_time_s).
    for (long step = 0; step < surfacing.steps; ++step) {
        if (step == surfacing.before_fix) take_fix();
        const CurrentSample c = field.sample(g.position.x_m, g.position.y_m, 0.0, g.t_utc_s);
        if (has_current(c.status)) {
            g.position.x_m += c.u_m_s * dt;
            g.position.y_m += c.v_m_s * dt;
            out.track_length_m += std::hypot(c.u_m_s, c.v_m_s) * dt;
        }
        g.t_utc_s += dt;
    }
    if (surfacing.before_fix >= surfacing.steps) take_fix();
    g.water_track_m = PlanePoint{};
    g.dive_start = g.position;
    g.believed = g.position;  // the GPS fix
    g.dive_start_utc_s = g.t_utc_s;
    g.depth_m = 0.0;
    g.descending = true;
}

// The watch on progress (VehicleModel::held_window_s): the target and its
// distance when the window began; held when a whole window made good less
// than kHeldProgressFraction of what the glider's speed covers in it.
struct ProgressWatch {
    double start_utc_s = 0.0, start_distance_m = -1.0;
    std::size_t list = 0, waypoint = 0;

    // True when held; a new target or a window that made progress starts the next window.
    bool held(double t_utc_s, double to_target_m, std::size_t at_list, std::size_t at_waypoint, const VehicleModel& vehicle) {
        if (start_distance_m < 0.0 || at_list != list || at_waypoint != waypoint) {
            start_utc_s = t_utc_s;
            start_distance_m = to_target_m;
            list = at_list;
            waypoint = at_waypoint;
        } else if (t_utc_s - start_utc_s >= vehicle.held_window_s) {
            const double covered_m = vehicle.speed_m_s * (t_utc_s - start_utc_s);
            if (start_distance_m - to_target_m < kHeldProgressFraction * covered_m) return true;
            start_utc_s = t_utc_s;
            start_distance_m = to_target_m;
        }
        return false;
    }
};

// One step under water toward `target` between `climb_to_m` and `dive_to_m`
// (the saw-tooth, above the seabed): steered by the current triangle with
// the estimate, flown on the compass heading (turned by its bias), dead-
// reckoned at the believed speed. False, with out.end set, where the glider
// meets no current (land, or outside the forecast).
bool fly_step(const CurrentField& field, const VehicleModel& vehicle, double dt, double bias_cos, double bias_sin,
              double believed_speed_m_s, PlanePoint target, double climb_to_m, double dive_to_m, Glider& g,
              FlightPrediction& out) {
    const PlanePoint to_target{target.x_m - g.believed.x_m, target.y_m - g.believed.y_m};
    const PlanePoint steer_by = vehicle.current_correction ? g.estimate_m_s : PlanePoint{};
    const PlanePoint heading = triangle_heading(to_target, vehicle.speed_m_s, steer_by);
    g.depth_m += (g.descending ? 1.0 : -1.0) * vehicle.vertical_speed_m_s * dt;
    const double bottom_m = std::fmin(dive_to_m, field.seabed_depth_m(g.position.x_m, g.position.y_m) - vehicle.altitude_margin_m);
    if (g.descending && g.depth_m >= bottom_m) g.descending = false;
    if (!g.descending && g.depth_m <= climb_to_m) g.descending = true;
    if (g.depth_m < 0.0) g.depth_m = 0.0;
    CurrentSample c = field.sample(g.position.x_m, g.position.y_m, g.depth_m, g.t_utc_s);
    if (c.status == SampleStatus::below_seabed) {
        // The seabed rose under it: its altimeter turns it up above the bottom.
        g.depth_m = std::fmax(0.0, field.seabed_depth_m(g.position.x_m, g.position.y_m) - vehicle.altitude_margin_m);
        g.descending = false;
        c = field.sample(g.position.x_m, g.position.y_m, g.depth_m, g.t_utc_s);
    }
    if (!has_current(c.status)) {
        out.end = c.status == SampleStatus::outside_region ? FlightEnd::left_forecast : FlightEnd::aground;
        out.final_position = g.position;
        return false;
    }
    // It flies the heading its compass gives (turned by the bias) and
    // dead-reckons the one it meant at the speed it believes, plus the
    // estimate where it navigates by it.
    const PlanePoint flown{bias_cos * heading.x_m - bias_sin * heading.y_m, bias_sin * heading.x_m + bias_cos * heading.y_m};
    const double vx = vehicle.speed_m_s * flown.x_m + c.u_m_s, vy = vehicle.speed_m_s * flown.y_m + c.v_m_s;
    g.position.x_m += vx * dt;
    g.position.y_m += vy * dt;
    g.water_track_m.x_m += believed_speed_m_s * heading.x_m * dt;
    g.water_track_m.y_m += believed_speed_m_s * heading.y_m * dt;
    g.believed.x_m += (believed_speed_m_s * heading.x_m + steer_by.x_m) * dt;
    g.believed.y_m += (believed_speed_m_s * heading.y_m + steer_by.y_m) * dt;
    out.track_length_m += std::sqrt(vx * vx + vy * vy) * dt;
    out.under_way_s += dt;
    g.t_utc_s += dt;
    return true;
}

}  // namespace

FlightPrediction predict_flight(const CurrentField& field, const VehicleModel& vehicle, PlanePoint start,
                                double depart_utc_s, PlanePoint goal, const FlightList* lists, std::size_t list_count,
                                double max_duration_s, double* passed_utc_s, PlanePoint* passed_at,
                                SurfacingTrace* surfacings) {
    FlightPrediction out;
    if (surfacings != nullptr) surfacings->count = 0;
    std::size_t total = 0;
    for (std::size_t l = 0; l < list_count; ++l) total += lists[l].count;
    const double never = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < total; ++k) {
        if (passed_utc_s != nullptr) passed_utc_s[k] = never;
        if (passed_at != nullptr) passed_at[k] = PlanePoint{never, never};
    }
    Glider g;
    g.position = start;
    g.believed = start;
    g.dive_start = start;
    g.t_utc_s = depart_utc_s;
    g.dive_start_utc_s = depart_utc_s;
    g.estimate_m_s = vehicle.initial_estimate_m_s;
    const double dt = vehicle.step_s > 0.0 ? vehicle.step_s : 10.0;
    std::size_t list = 0, waypoint = 0, passed_index = 0;
    SurfacingSteps surfacing;
    surfacing.dt_s = dt;
    surfacing.steps = static_cast<long>(std::ceil(vehicle.surface_time_s / dt));
    surfacing.before_fix = static_cast<long>(std::ceil(vehicle.surface_drift_in_dac_fraction * vehicle.surface_time_s / dt));
    // Its compass error and the speed its dead reckoning assumes, fixed for the flight.
    const double bias_cos = std::cos(vehicle.compass_bias_rad), bias_sin = std::sin(vehicle.compass_bias_rad);
    const double believed_speed_m_s = vehicle.speed_m_s * (1.0 + vehicle.dr_speed_error_fraction);
    const auto passed = [&](std::size_t index) {
        if (passed_utc_s != nullptr) passed_utc_s[index] = g.t_utc_s;
        if (passed_at != nullptr) passed_at[index] = g.position;
    };
    const auto end = [&](FlightEnd how) {
        out.end = how;
        if (how == FlightEnd::arrived) out.arrival_utc_s = g.t_utc_s;
        out.final_position = g.position;
        return out;
    };

    const double goal_radius_m = vehicle.goal_radius_m > 0.0 ? vehicle.goal_radius_m : vehicle.waypoint_radius_m;
    ProgressWatch watch;
    watch.start_utc_s = depart_utc_s;
    while (g.t_utc_s - depart_utc_s < max_duration_s) {
        if (distance(g.position, goal) <= goal_radius_m) return end(FlightEnd::arrived);
        const bool in_lists = list < list_count;
        const PlanePoint target = in_lists ? lists[list].waypoints[waypoint] : goal;
        // Underwater it knows only its dead-reckoned position: it switches
        // waypoints, and ends a list, when that is within the list's radius.
        const double switch_radius_m =
            in_lists && lists[list].waypoint_radius_m > 0.0 ? lists[list].waypoint_radius_m : vehicle.waypoint_radius_m;
        if (distance(g.believed, target) <= switch_radius_m) {
            // Its dead reckoning says it is at the goal: the list is done,
            // and it counts as arrived if it truly is within twice the radius.
            const bool at_goal = distance(target, goal) <= 1.0 && (!in_lists || (list + 1 == list_count && waypoint + 1 == lists[list].count));
            if (at_goal && distance(g.position, goal) <= kGoalReachedByReckoningFactor * goal_radius_m) {
                if (in_lists) passed(passed_index);
                return end(FlightEnd::arrived);
            }
            if (!in_lists) {
                surface_glider(field, surfacing, g, out, surfacings);  // thinks it is at the goal and is not: a fix, then on toward it
                continue;
            }
            passed(passed_index);
            ++passed_index;
            if (++waypoint >= lists[list].count) {
                ++list;
                waypoint = 0;
                surface_glider(field, surfacing, g, out, surfacings);
            }
            continue;
        }
        if (g.t_utc_s - g.dive_start_utc_s >= vehicle.surface_interval_s) {
            surface_glider(field, surfacing, g, out, surfacings);
            continue;
        }
        if (vehicle.held_window_s > 0.0 && watch.held(g.t_utc_s, distance(g.position, target), list, waypoint, vehicle)) {
            return end(FlightEnd::held);
        }
        // The saw-tooth between the list's depths, above the seabed.
        const double climb_to_m = in_lists ? lists[list].climb_to_m : 0.0;  // toward the goal: from the surface
        const double dive_to_m = in_lists ? lists[list].dive_to_m : (list_count ? lists[list_count - 1].dive_to_m : 100.0);
        if (!fly_step(field, vehicle, dt, bias_cos, bias_sin, believed_speed_m_s, target, climb_to_m, dive_to_m, g, out)) return out;
    }
    return end(FlightEnd::out_of_time);
}

FlightSpread predict_flight_spread(const CurrentField& field, const VehicleModel& vehicle, const EstimateErrors& errors,
                                   PlanePoint start, double depart_utc_s, PlanePoint goal, const FlightList* lists,
                                   std::size_t list_count, double max_duration_s, double* passed_utc_s, PlanePoint* passed_at,
                                   const FlightSpread* incumbent) {
    FlightSpread spread;
    spread.exact = predict_flight(field, vehicle, start, depart_utc_s, goal, lists, list_count, max_duration_s, passed_utc_s,
                                  passed_at);
    spread.latest_arrival_utc_s = spread.exact.arrival_utc_s;
    if (!spread.exact.arrived()) return spread;  // never preferred to an arriving flight
    if (incumbent != nullptr && incumbent->arrives_robustly() && spread.exact.arrival_utc_s > incumbent->latest_arrival_utc_s) {
        return spread;
    }
    double error_max_s = std::fmin(max_duration_s, 2.0 * (spread.exact.arrival_utc_s - depart_utc_s) + 86400.0);
    // An error flight later than a robust incumbent's latest arrival makes
    // this spread lose to it (flies_better) whether it arrives or not:
    // flown no further than that (and a minute).
    if (incumbent != nullptr && incumbent->arrives_robustly()) {
        error_max_s = std::fmin(error_max_s, incumbent->latest_arrival_utc_s - depart_utc_s + kCutBeyondIncumbentS);
    }
    for (std::size_t e = 0; e < 2; ++e) {
        const double sign = e == 0 ? 1.0 : -1.0;
        VehicleModel erring = vehicle;
        erring.dr_speed_error_fraction = sign * errors.dr_speed_error_fraction;
        erring.compass_bias_rad = sign * errors.compass_bias_deg * kDegToRad;
        erring.surface_drift_in_dac_fraction = errors.surface_drift_in_dac_fraction;
        const FlightPrediction f = predict_flight(field, erring, start, depart_utc_s, goal, lists, list_count, error_max_s);
        if (!f.arrived()) continue;
        ++spread.error_flights_arrived;
        spread.error_arrival_utc_s[e] = f.arrival_utc_s;
        spread.latest_arrival_utc_s = std::fmax(spread.latest_arrival_utc_s, f.arrival_utc_s);
    }
    return spread;
}

bool flies_better(const FlightSpread& a, const FlightSpread& b, double margin_s) {
    if (a.exact.arrived() != b.exact.arrived()) return a.exact.arrived();
    if (!a.exact.arrived()) return false;
    if (a.error_flights_arrived != b.error_flights_arrived) return a.error_flights_arrived > b.error_flights_arrived;
    if (a.latest_arrival_utc_s < b.latest_arrival_utc_s - margin_s) return true;
    if (a.latest_arrival_utc_s > b.latest_arrival_utc_s + margin_s) return false;
    return margin_s <= 0.0 && a.exact.arrival_utc_s < b.exact.arrival_utc_s;
}

}  // namespace glidepath
