#include "sim/glider_simulator.hpp"

#include <chrono>
#include <cmath>
#include "glidepath/units.hpp"
#include "sim/progress_watch.hpp"

namespace glidepath {

PlanePoint steering_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint current_m_s) {
    const double distance_m = std::hypot(to_target_m.x_m, to_target_m.y_m);
    if (!(distance_m > 0.0) || !(speed_m_s > 0.0)) return PlanePoint{1.0, 0.0};
    // Unit bearing b to the target and its left normal n.
    const double bx = to_target_m.x_m / distance_m, by = to_target_m.y_m / distance_m;
    const double nx = -by, ny = bx;
    const double cross = current_m_s.x_m * nx + current_m_s.y_m * ny;  // cross-track current, + to the left
    const double s = -cross / speed_m_s;  // sine of the crab angle that cancels it
    if (s >= 1.0 || s <= -1.0) {
        // Cannot hold the bearing: head at right angles to the current, to
        // the target's side of it, and be carried.
        const double c_speed = std::hypot(current_m_s.x_m, current_m_s.y_m);
        const double ax = -current_m_s.y_m / c_speed, ay = current_m_s.x_m / c_speed;
        return ax * bx + ay * by >= 0.0 ? PlanePoint{ax, ay} : PlanePoint{-ax, -ay};
    }
    const double c = std::sqrt(1.0 - s * s);
    return PlanePoint{c * bx + s * nx, c * by + s * ny};
}

SimulationOutcome simulate_glider(const CurrentField& truth, const GliderModel& model, PlanePoint start,
                                  double depart_utc_s, PlanePoint goal, const std::vector<GotoPlan>& lists,
                                  const ReplanCallback& replan, double max_duration_s) {
    SimulationOutcome out;
    const auto started = std::chrono::steady_clock::now();
    double t = depart_utc_s, x = start.x_m, y = start.y_m;
    std::vector<GotoPlan> queue = lists;
    const double compass_bias_rad = model.compass_bias_deg * kDegToRad;
    const double believed_speed_m_s = model.speed_m_s * (1.0 + model.dr_speed_error_fraction);
    std::size_t list = 0, waypoint = 0;
    double dac_u = 0.0, dac_v = 0.0;           // estimate applied during the dive
    double dr_x = x, dr_y = y, dive_start = t; // dead reckoning through the water since the dive began
    double nav_x = x, nav_y = y;               // where it thinks it is: that, plus its estimate when it navigates by it
    double depth = 0.0;
    bool descending = true;
    double last_track_t = -1e300;
    PlanePoint dive_start_fix{x, y};  // the last fix before this dive (the start for the first)

    const auto surface = [&](bool end_of_list) {
        const double under_s = t - dive_start;
        const auto drift = [&](double from_s, double to_s) {
            for (double s = from_s; s < to_s; s += model.dt_s) {
                const CurrentSample c = truth.sample(x, y, 0.0, t);
                if (has_current(c.status)) {
                    x += c.u_m_s * model.dt_s;
                    y += c.v_m_s * model.dt_s;
                    out.ground_track_m += std::hypot(c.u_m_s, c.v_m_s) * model.dt_s;
                }
                t += model.dt_s;
            }
        };
        // Drift before the first fix, then the depth-averaged current from
        // the dead-reckoning error (that drift counted in it), then the rest
        // of the time at the surface.
        const double before_fix_s = model.surface_drift_in_dac_fraction * model.surface_drift_s;
        drift(0.0, before_fix_s);
        if (under_s > 60.0) {
            dac_u = (x - dr_x) / under_s;
            dac_v = (y - dr_y) / under_s;
        }
        ++out.surfacings;
        SurfacingRecord record{t, x, y, dac_u, dac_v, false, 0.0, std::string()};
        SurfacingReport report;
        report.t_utc_s = t;
        report.fix = PlanePoint{x, y};
        report.dac_u_m_s = dac_u, report.dac_v_m_s = dac_v;
        report.underwater_s = under_s;
        if (list < queue.size()) report.climb_to_m = queue[list].climb_to_m, report.dive_to_m = queue[list].dive_to_m;
        report.previous_fix_utc_s = dive_start;
        report.previous_fix = dive_start_fix;
        drift(before_fix_s, model.surface_drift_s);
        if (end_of_list && list < queue.size()) {
            ++list;
            waypoint = 0;
        }
        if (replan) {
            const auto replan_started = std::chrono::steady_clock::now();
            report.t_utc_s = t;  // the replan runs at the end of the time at the surface
            report.fix = PlanePoint{x, y};
            for (std::size_t l = list; l < queue.size(); ++l) {
                for (std::size_t w = l == list ? waypoint : 0; w < queue[l].waypoints.size(); ++w) {
                    report.remaining_waypoints.push_back(queue[l].waypoints[w]);
                }
            }
            if (report.remaining_waypoints.empty()) report.remaining_waypoints.push_back(goal);
            report.waypoint_radius_m = list < queue.size() ? queue[list].waypoint_radius_m : 0.0;
            const std::optional<GotoPlan> fresh = replan(report, record.replan_note);
            record.replan_compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - replan_started).count();
            out.replan_compute_s += record.replan_compute_s;
            out.max_replan_compute_s = std::fmax(out.max_replan_compute_s, record.replan_compute_s);
            if (fresh && !fresh->waypoints.empty()) {
                queue.resize(list);
                queue.push_back(*fresh);
                waypoint = 0;
                record.replanned = true;
                ++out.replans;
            }
        }
        out.surfacing_log.push_back(record);
        dr_x = x;
        dr_y = y;
        nav_x = x;
        nav_y = y;
        dive_start = t;
        dive_start_fix = PlanePoint{x, y};
        depth = 0.0;
        descending = true;
    };

    while (t - depart_utc_s < max_duration_s) {
        if (std::hypot(goal.x_m - x, goal.y_m - y) <= model.goal_radius_m) {
            out.arrived = true;
            out.arrival_utc_s = t;
            break;
        }
        if (list >= queue.size()) queue.push_back(GotoPlan{{goal}, 0.0, queue.empty() ? 100.0 : queue.back().dive_to_m});
        const GotoPlan& plan = queue[list];
        const PlanePoint target = plan.waypoints[waypoint];
        // Underwater it switches waypoints by its dead-reckoned position,
        // within the list's own list_when_wpt_dist.
        const double switch_radius_m = plan.waypoint_radius_m > 0.0 ? plan.waypoint_radius_m : model.waypoint_radius_m;
        if (std::hypot(target.x_m - nav_x, target.y_m - nav_y) <= switch_radius_m) {
            // At the goal by its reckoning, at the end of its last list: there
            // if truly within twice the goal radius (the vehicle model's rule).
            const bool last = list + 1 >= queue.size() && waypoint + 1 >= plan.waypoints.size();
            if (last && std::hypot(target.x_m - goal.x_m, target.y_m - goal.y_m) <= 1.0 &&
                std::hypot(goal.x_m - x, goal.y_m - y) <= model.goal_reached_by_reckoning_factor * model.goal_radius_m) {
                out.arrived = true;
                out.arrival_utc_s = t;
                break;
            }
            if (++waypoint >= plan.waypoints.size()) surface(true);
            continue;
        }
        if (t - dive_start >= model.surface_interval_s) {
            surface(false);
            continue;
        }
        // Steering: toward the waypoint, by the current triangle with the
        // estimated current (or straight at it with correction off).
        const PlanePoint to_target{target.x_m - nav_x, target.y_m - nav_y};
        const PlanePoint steer_by = model.current_correction ? PlanePoint{dac_u, dac_v} : PlanePoint{};
        const PlanePoint h = steering_heading(to_target, model.speed_m_s, steer_by);
        const double hx = h.x_m, hy = h.y_m;
        const double heading = std::atan2(hy, hx);
        // The saw-tooth.
        depth += (descending ? 1.0 : -1.0) * model.vertical_speed_m_s * model.dt_s;
        const double seabed = truth.seabed_depth_m(x, y);
        const double bottom = std::fmin(plan.dive_to_m, seabed - 5.0);
        if (descending && depth >= bottom) descending = false;
        if (!descending && depth <= plan.climb_to_m) descending = true;
        if (depth < 0.0) depth = 0.0;
        CurrentSample c = truth.sample(x, y, depth, t);
        if (c.status == SampleStatus::below_seabed) {
            // The seabed rose under it: its altimeter turns it up above the bottom.
            depth = std::fmax(0.0, seabed - 5.0);
            descending = false;
            c = truth.sample(x, y, depth, t);
        }
        if (!has_current(c.status)) {
            out.stop_reason = c.status == SampleStatus::outside_region ? "left the forecast region" : "ran aground";
            break;
        }
        // It flies its compass heading (off by the bias) at V; it dead-reckons
        // the heading it intended at the speed it believes.
        const double fx = std::cos(heading + compass_bias_rad), fy = std::sin(heading + compass_bias_rad);
        const double vx = model.speed_m_s * fx + c.u_m_s, vy = model.speed_m_s * fy + c.v_m_s;
        x += vx * model.dt_s;
        y += vy * model.dt_s;
        dr_x += believed_speed_m_s * hx * model.dt_s;
        dr_y += believed_speed_m_s * hy * model.dt_s;
        nav_x += (believed_speed_m_s * hx + steer_by.x_m) * model.dt_s;
        nav_y += (believed_speed_m_s * hy + steer_by.y_m) * model.dt_s;
        out.ground_track_m += std::hypot(vx, vy) * model.dt_s;
        t += model.dt_s;
        if (t - last_track_t >= 60.0) {
            out.track.push_back(TrackPoint{t, x, y, depth, std::fmod(450.0 - heading * 180.0 / kPi, 360.0), dac_u, dac_v,
                                           c.u_m_s, c.v_m_s});
            last_track_t = t;
        }
    }
    if (!out.arrived && out.stop_reason.empty()) out.stop_reason = "out of time";
    out.longest_held_s = longest_held_s(out.track, goal, model.speed_m_s);
    out.integration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() - out.replan_compute_s;
    return out;
}

}  // namespace glidepath
