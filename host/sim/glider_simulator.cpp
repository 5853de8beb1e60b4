#include "sim/glider_simulator.hpp"

#include <chrono>
#include <cmath>
#include <utility>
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

namespace {

// One simulated glider's flight: its true and believed state, and the steps
// simulate_glider takes (surface, one integration step) in the order it takes them.
class GliderRun {
public:
    GliderRun(const CurrentField& truth, const GliderModel& model, PlanePoint start, double depart_utc_s, PlanePoint goal,
              const std::vector<GotoPlan>& lists, const ReplanCallback& replan)
        : truth_(truth),
          model_(model),
          goal_(goal),
          replan_(replan),
          queue_(lists),
          compass_bias_rad_(model.compass_bias_deg * kDegToRad),
          believed_speed_m_s_(model.speed_m_s * (1.0 + model.dr_speed_error_fraction)),
          t_(depart_utc_s),
          x_(start.x_m),
          y_(start.y_m),
          dr_x_(start.x_m),
          dr_y_(start.y_m),
          nav_x_(start.x_m),
          nav_y_(start.y_m),
          dive_start_(depart_utc_s),
          dive_start_fix_(start) {}

    // Flies until arrived, stopped, or `max_duration_s` after departure.
    void fly(double depart_utc_s, double max_duration_s) {
        while (t_ - depart_utc_s < max_duration_s) {
            if (!step()) break;
        }
    }
    SimulationOutcome& outcome() { return out_; }

private:
    // At the surface for the model's time: the DAC from the dead-reckoning
    // error (the drift before the first fix counted in it), a replan if there
    // is one, then the next dive begins.
    void surface(bool end_of_list);
    // Drifts with the surface current from `from_s` to `to_s` of the time at the surface.
    void drift(double from_s, double to_s);
    // One step of the flight (or a waypoint switch, or a surfacing); false once arrived or stopped.
    bool step();

    const CurrentField& truth_;
    const GliderModel& model_;
    const PlanePoint goal_;
    const ReplanCallback& replan_;
    std::vector<GotoPlan> queue_;
    const double compass_bias_rad_, believed_speed_m_s_;
    SimulationOutcome out_;
    double t_, x_, y_;
    std::size_t list_ = 0, waypoint_ = 0;
    double dac_u_ = 0.0, dac_v_ = 0.0;  // estimate applied during the dive
    double dr_x_, dr_y_;                // dead reckoning through the water since the dive began
    double nav_x_, nav_y_;              // where it thinks it is: that, plus its estimate when it navigates by it
    double dive_start_;
    PlanePoint dive_start_fix_;  // the last fix before this dive (the start for the first)
    double depth_ = 0.0;
    bool descending_ = true;
    double last_track_t_ = -1e300;
};

void GliderRun::drift(double from_s, double to_s) {
    for (double s = from_s; s < to_s; s += model_.dt_s) {
        const CurrentSample c = truth_.sample(x_, y_, 0.0, t_);
        if (has_current(c.status)) {
            x_ += c.u_m_s * model_.dt_s;
            y_ += c.v_m_s * model_.dt_s;
            out_.ground_track_m += std::hypot(c.u_m_s, c.v_m_s) * model_.dt_s;
        }
        t_ += model_.dt_s;
    }
}

void GliderRun::surface(bool end_of_list) {
    const double under_s = t_ - dive_start_;
    // Drift before the first fix, then the depth-averaged current from
    // the dead-reckoning error (that drift counted in it), then the rest
    // of the time at the surface.
    const double before_fix_s = model_.surface_drift_in_dac_fraction * model_.surface_drift_s;
    drift(0.0, before_fix_s);
    if (under_s > 60.0) {
        dac_u_ = (x_ - dr_x_) / under_s;
        dac_v_ = (y_ - dr_y_) / under_s;
    }
    ++out_.surfacings;
    SurfacingRecord record{t_, x_, y_, dac_u_, dac_v_, false, 0.0, std::string()};
    SurfacingReport report;
    report.t_utc_s = t_;
    report.fix = PlanePoint{x_, y_};
    report.dac_u_m_s = dac_u_, report.dac_v_m_s = dac_v_;
    report.underwater_s = under_s;
    if (list_ < queue_.size()) report.climb_to_m = queue_[list_].climb_to_m, report.dive_to_m = queue_[list_].dive_to_m;
    report.previous_fix_utc_s = dive_start_;
    report.previous_fix = dive_start_fix_;
    drift(before_fix_s, model_.surface_drift_s);
    if (end_of_list && list_ < queue_.size()) {
        ++list_;
        waypoint_ = 0;
    }
    if (replan_) {
        const auto replan_started = std::chrono::steady_clock::now();
        report.t_utc_s = t_;  // the replan runs at the end of the time at the surface
        report.fix = PlanePoint{x_, y_};
        for (std::size_t l = list_; l < queue_.size(); ++l) {
            for (std::size_t w = l == list_ ? waypoint_ : 0; w < queue_[l].waypoints.size(); ++w) {
                report.remaining_waypoints.push_back(queue_[l].waypoints[w]);
            }
        }
        if (report.remaining_waypoints.empty()) report.remaining_waypoints.push_back(goal_);
        report.waypoint_radius_m = list_ < queue_.size() ? queue_[list_].waypoint_radius_m : 0.0;
        const std::optional<GotoPlan> fresh = replan_(report, record.replan_note);
        record.replan_compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - replan_started).count();
        out_.replan_compute_s += record.replan_compute_s;
        out_.max_replan_compute_s = std::fmax(out_.max_replan_compute_s, record.replan_compute_s);
        if (fresh && !fresh->waypoints.empty()) {
            queue_.resize(list_);
            queue_.push_back(*fresh);
            waypoint_ = 0;
            record.replanned = true;
            ++out_.replans;
        }
    }
    out_.surfacing_log.push_back(record);
    dr_x_ = x_;
    dr_y_ = y_;
    nav_x_ = x_;
    nav_y_ = y_;
    dive_start_ = t_;
    dive_start_fix_ = PlanePoint{x_, y_};
    depth_ = 0.0;
    descending_ = true;
}

bool GliderRun::step() {
    if (std::hypot(goal_.x_m - x_, goal_.y_m - y_) <= model_.goal_radius_m) {
        out_.arrived = true;
        out_.arrival_utc_s = t_;
        return false;
    }
    if (list_ >= queue_.size()) queue_.push_back(GotoPlan{{goal_}, 0.0, queue_.empty() ? 100.0 : queue_.back().dive_to_m});
    const GotoPlan& plan = queue_[list_];
    const PlanePoint target = plan.waypoints[waypoint_];
    // Underwater it switches waypoints by its dead-reckoned position,
    // within the list's own list_when_wpt_dist.
    const double switch_radius_m = plan.waypoint_radius_m > 0.0 ? plan.waypoint_radius_m : model_.waypoint_radius_m;
    if (std::hypot(target.x_m - nav_x_, target.y_m - nav_y_) <= switch_radius_m) {
        // At the goal by its reckoning, at the end of its last list: there
        // if truly within twice the goal radius (the vehicle model's rule).
        const bool last = list_ + 1 >= queue_.size() && waypoint_ + 1 >= plan.waypoints.size();
        if (last && std::hypot(target.x_m - goal_.x_m, target.y_m - goal_.y_m) <= 1.0 &&
            std::hypot(goal_.x_m - x_, goal_.y_m - y_) <= model_.goal_reached_by_reckoning_factor * model_.goal_radius_m) {
            out_.arrived = true;
            out_.arrival_utc_s = t_;
            return false;
        }
        if (++waypoint_ >= plan.waypoints.size()) surface(true);
        return true;
    }
    if (t_ - dive_start_ >= model_.surface_interval_s) {
        surface(false);
        return true;
    }
    // Steering: toward the waypoint, by the current triangle with the
    // estimated current (or straight at it with correction off).
    const PlanePoint to_target{target.x_m - nav_x_, target.y_m - nav_y_};
    const PlanePoint steer_by = model_.current_correction ? PlanePoint{dac_u_, dac_v_} : PlanePoint{};
    const PlanePoint h = steering_heading(to_target, model_.speed_m_s, steer_by);
    const double hx = h.x_m, hy = h.y_m;
    const double heading = std::atan2(hy, hx);
    // The saw-tooth.
    depth_ += (descending_ ? 1.0 : -1.0) * model_.vertical_speed_m_s * model_.dt_s;
    const double seabed = truth_.seabed_depth_m(x_, y_);
    const double bottom = std::fmin(plan.dive_to_m, seabed - 5.0);
    if (descending_ && depth_ >= bottom) descending_ = false;
    if (!descending_ && depth_ <= plan.climb_to_m) descending_ = true;
    if (depth_ < 0.0) depth_ = 0.0;
    CurrentSample c = truth_.sample(x_, y_, depth_, t_);
    if (c.status == SampleStatus::below_seabed) {
        // The seabed rose under it: its altimeter turns it up above the bottom.
        depth_ = std::fmax(0.0, seabed - 5.0);
        descending_ = false;
        c = truth_.sample(x_, y_, depth_, t_);
    }
    if (!has_current(c.status)) {
        out_.stop_reason = c.status == SampleStatus::outside_region ? "left the forecast region" : "ran aground";
        return false;
    }
    // It flies its compass heading (off by the bias) at V; it dead-reckons
    // the heading it intended at the speed it believes.
    const double fx = std::cos(heading + compass_bias_rad_), fy = std::sin(heading + compass_bias_rad_);
    const double vx = model_.speed_m_s * fx + c.u_m_s, vy = model_.speed_m_s * fy + c.v_m_s;
    x_ += vx * model_.dt_s;
    y_ += vy * model_.dt_s;
    dr_x_ += believed_speed_m_s_ * hx * model_.dt_s;
    dr_y_ += believed_speed_m_s_ * hy * model_.dt_s;
    nav_x_ += (believed_speed_m_s_ * hx + steer_by.x_m) * model_.dt_s;
    nav_y_ += (believed_speed_m_s_ * hy + steer_by.y_m) * model_.dt_s;
    out_.ground_track_m += std::hypot(vx, vy) * model_.dt_s;
    t_ += model_.dt_s;
    if (t_ - last_track_t_ >= 60.0) {
        out_.track.push_back(TrackPoint{t_, x_, y_, depth_, std::fmod(450.0 - heading * 180.0 / kPi, 360.0), dac_u_, dac_v_,
                                        c.u_m_s, c.v_m_s});
        last_track_t_ = t_;
    }
    return true;
}

}  // namespace

SimulationOutcome simulate_glider(const CurrentField& truth, const GliderModel& model, PlanePoint start,
                                  double depart_utc_s, PlanePoint goal, const std::vector<GotoPlan>& lists,
                                  const ReplanCallback& replan, double max_duration_s) {
    const auto started = std::chrono::steady_clock::now();
    GliderRun run(truth, model, start, depart_utc_s, goal, lists, replan);
    run.fly(depart_utc_s, max_duration_s);
    SimulationOutcome out = std::move(run.outcome());
    if (!out.arrived && out.stop_reason.empty()) out.stop_reason = "out of time";
    out.longest_held_s = longest_held_s(out.track, goal, model.speed_m_s);
    out.integration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() - out.replan_compute_s;
    return out;
}

}  // namespace glidepath
