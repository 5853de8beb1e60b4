#include "glider_flight.hpp"

#include <cmath>
#include <limits>

namespace glidepath {

const char* flight_end_name(FlightEnd end) {
    switch (end) {
        case FlightEnd::arrived: return "arrived";
        case FlightEnd::out_of_time: return "out_of_time";
        case FlightEnd::left_forecast: return "left_forecast";
        case FlightEnd::aground: return "aground";
    }
    return "unknown";
}

PlanePoint triangle_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint estimate_m_s) {
    const double range_m = std::hypot(to_target_m.x_m, to_target_m.y_m);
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
    PlanePoint position;
    double t_utc_s = 0.0;
    double depth_m = 0.0;
    bool descending = true;
    double dive_start_utc_s = 0.0;
    PlanePoint current_sum_m;       // integral of the current over this dive (m)
    PlanePoint estimate_m_s;        // the last dive's average: what it steers by
};

}  // namespace

FlightPrediction predict_flight(const CurrentField& field, const VehicleModel& vehicle, PlanePoint start,
                                double depart_utc_s, PlanePoint goal, const FlightList* lists, std::size_t list_count,
                                double max_duration_s, double* passed_utc_s) {
    FlightPrediction out;
    if (passed_utc_s != nullptr) {
        std::size_t total = 0;
        for (std::size_t l = 0; l < list_count; ++l) total += lists[l].count;
        for (std::size_t k = 0; k < total; ++k) passed_utc_s[k] = std::numeric_limits<double>::quiet_NaN();
    }
    Glider g;
    g.position = start;
    g.t_utc_s = depart_utc_s;
    g.dive_start_utc_s = depart_utc_s;
    g.estimate_m_s = vehicle.initial_estimate_m_s;
    const double dt = vehicle.step_s > 0.0 ? vehicle.step_s : 10.0;
    std::size_t list = 0, waypoint = 0, passed_index = 0;

    // At the surface: the dive's average becomes the estimate, then the
    // glider drifts with the surface current while it is up.
    const auto surface = [&]() {
        const double under_s = g.t_utc_s - g.dive_start_utc_s;
        if (under_s > 60.0) g.estimate_m_s = PlanePoint{g.current_sum_m.x_m / under_s, g.current_sum_m.y_m / under_s};
        ++out.surfacings;
        // As many steps as the harness takes for the same time (s = 0, dt, ... < surface_time_s).
        const long surface_steps = static_cast<long>(std::ceil(vehicle.surface_time_s / dt));
        for (long step = 0; step < surface_steps; ++step) {
            const CurrentSample c = field.sample(g.position.x_m, g.position.y_m, 0.0, g.t_utc_s);
            if (has_current(c.status)) {
                g.position.x_m += c.u_m_s * dt;
                g.position.y_m += c.v_m_s * dt;
                out.track_length_m += std::hypot(c.u_m_s, c.v_m_s) * dt;
            }
            g.t_utc_s += dt;
        }
        g.current_sum_m = PlanePoint{};
        g.dive_start_utc_s = g.t_utc_s;
        g.depth_m = 0.0;
        g.descending = true;
    };

    while (g.t_utc_s - depart_utc_s < max_duration_s) {
        if (distance(g.position, goal) <= vehicle.waypoint_radius_m) {
            out.end = FlightEnd::arrived;
            out.arrival_utc_s = g.t_utc_s;
            return out;
        }
        const bool in_lists = list < list_count;
        const PlanePoint target = in_lists ? lists[list].waypoints[waypoint] : goal;
        if (in_lists && distance(g.position, target) <= vehicle.waypoint_radius_m) {
            if (passed_utc_s != nullptr) passed_utc_s[passed_index] = g.t_utc_s;
            ++passed_index;
            if (++waypoint >= lists[list].count) {
                ++list;
                waypoint = 0;
                surface();
            }
            continue;
        }
        if (g.t_utc_s - g.dive_start_utc_s >= vehicle.surface_interval_s) {
            surface();
            continue;
        }
        const PlanePoint to_target{target.x_m - g.position.x_m, target.y_m - g.position.y_m};
        const PlanePoint heading =
            triangle_heading(to_target, vehicle.speed_m_s, vehicle.current_correction ? g.estimate_m_s : PlanePoint{});
        // The saw-tooth between the list's depths, above the seabed.
        const double climb_to_m = in_lists ? lists[list].climb_to_m : 0.0;  // toward the goal: from the surface
        const double dive_to_m = in_lists ? lists[list].dive_to_m : (list_count ? lists[list_count - 1].dive_to_m : 100.0);
        g.depth_m += (g.descending ? 1.0 : -1.0) * vehicle.vertical_speed_m_s * dt;
        const double bottom_m = std::fmin(dive_to_m, field.seabed_depth_m(g.position.x_m, g.position.y_m) - vehicle.altitude_margin_m);
        if (g.descending && g.depth_m >= bottom_m) g.descending = false;
        if (!g.descending && g.depth_m <= climb_to_m) g.descending = true;
        if (g.depth_m < 0.0) g.depth_m = 0.0;
        const CurrentSample c = field.sample(g.position.x_m, g.position.y_m, g.depth_m, g.t_utc_s);
        if (!has_current(c.status)) {
            out.end = c.status == SampleStatus::outside_region ? FlightEnd::left_forecast : FlightEnd::aground;
            return out;
        }
        const double vx = vehicle.speed_m_s * heading.x_m + c.u_m_s, vy = vehicle.speed_m_s * heading.y_m + c.v_m_s;
        g.position.x_m += vx * dt;
        g.position.y_m += vy * dt;
        g.current_sum_m.x_m += c.u_m_s * dt;
        g.current_sum_m.y_m += c.v_m_s * dt;
        out.track_length_m += std::hypot(vx, vy) * dt;
        out.under_way_s += dt;
        g.t_utc_s += dt;
    }
    out.end = FlightEnd::out_of_time;
    return out;
}

}  // namespace glidepath
