// A modelled Slocum flying goto lists through a "true" ocean it never sees:
// saw-tooth yos between climb-to and dive-to depths at a vertical speed,
// horizontal speed V through the water, the true current at each moment and
// depth (explicit steps of dt_s), steering toward the waypoint by the current
// triangle with the depth-averaged current it estimated at its last surfacing
// (steering_heading; ../shared/glider-facts.md), from where its dead
// reckoning puts it (the last fix, its intended heading at the speed it
// believes, plus the estimate when it navigates by it), switching waypoints
// when that dead-reckoned position is inside the radius (the goal counts as
// reached where it truly is). It surfaces on a timer and at the end of each list, drifts with the
// surface current, takes a GPS fix, estimates the DAC from its dead-reckoning
// error, and may be handed a new goto list (the onboard replanner).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/current_field.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

struct GliderModel {
    double speed_m_s = 0.3;            // horizontal, through the water
    double vertical_speed_m_s = 0.15;  // dive and climb
    double surface_interval_s = 4 * 3600.0;
    double surface_drift_s = 900.0;    // at the surface: GPS, Iridium
    double waypoint_radius_m = 500.0;
    double goal_radius_m = 500.0;
    // When its dead reckoning reaches the goal at the end of its last list,
    // it has arrived if truly within this many goal radii; otherwise it
    // surfaces and heads for the goal again.
    double goal_reached_by_reckoning_factor = 2.0;
    double dt_s = 10.0;                // integration step
    bool current_correction = true;    // u_use_current_correction
    // How the glider's own depth-averaged current estimate (its DAC, what it
    // steers by) errs from the true dive average; magnitudes are typical
    // figures, not measurements of one glider (unverified):
    //  - its dead reckoning assumes a speed through the water this fraction
    //    too high (flight-model speed errors of a few per cent), so the DAC
    //    absorbs -fraction * V along the heading (1.5 cm/s at 0.3 m/s);
    //  - its compass reads this many degrees off (a calibrated Slocum
    //    compass: 1-3 degrees), so it flies off its intended heading and the
    //    DAC absorbs V * sin(bias) across it (1 cm/s);
    //  - this fraction of each surfacing's drift falls inside the DAC's
    //    dead-reckoning interval (the first fix comes minutes after reaching
    //    the surface), counted as dive current.
    // Set all three to 0 for the exact dive average.
    double dr_speed_error_fraction = 0.05;
    double compass_bias_deg = 2.0;
    double surface_drift_in_dac_fraction = 0.2;
};

struct GotoPlan {
    std::vector<PlanePoint> waypoints;
    double climb_to_m = 0.0, dive_to_m = 100.0;
    double waypoint_radius_m = 0.0;  // the list's list_when_wpt_dist (0: the model's)
};

struct TrackPoint {
    double t_utc_s, x_m, y_m, depth_m, heading_deg;
    double estimated_u_m_s, estimated_v_m_s;  // the current the glider steers by (its last DAC), plane x/y
    double true_u_m_s, true_v_m_s;            // the true current where it is, plane x/y
};

struct SurfacingRecord {
    double t_utc_s, x_m, y_m, dac_u_m_s, dac_v_m_s;
    bool replanned;
    double replan_compute_s;
    std::string replan_note;  // what the replanner said (its status and forecast-error estimate), when asked
};

struct SimulationOutcome {
    bool arrived = false;
    std::string stop_reason;  // when not arrived
    double arrival_utc_s = 0.0;
    double ground_track_m = 0.0;
    std::size_t surfacings = 0, replans = 0;
    double replan_compute_s = 0.0, integration_s = 0.0;
    double max_replan_compute_s = 0.0;  // the longest single replan, wall
    double longest_held_s = 0.0;        // sim/progress_watch.hpp, toward the goal
    std::vector<TrackPoint> track;  // one point per minute
    std::vector<SurfacingRecord> surfacing_log;
};

// The heading (a unit vector) a glider with current correction steers to
// make good the bearing of `to_target_m` at `speed_m_s` through the water,
// given its current estimate: the current triangle V*h + c = g*b, the
// cross-track part of c cancelled (V sin(crab) = -c_cross), so the
// estimated ground velocity points at the target. An along-track current,
// however strong, only changes the ground speed g (with it, V + c; against
// a current stronger than V, g < 0 and the glider loses ground while still
// heading for the target). Where the cross-track current exceeds V no
// heading holds the bearing: the glider heads at right angles to the
// current, on the target's side of it, and is carried downstream (as
// gliders cross jets faster than themselves).
// A zero estimate (correction off) heads straight at the target.
PlanePoint steering_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint current_m_s);

// What the glider knows at a surfacing, as its science computer would hand
// it to the replanner: the fix, the DAC it estimated (plane x/y), the dive
// that DAC averaged (underwater time, the yo flown) and the fix before it.
struct SurfacingReport {
    double t_utc_s = 0.0;
    PlanePoint fix;
    double dac_u_m_s = 0.0, dac_v_m_s = 0.0;
    double underwater_s = 0.0;              // m_dr_time
    double climb_to_m = 0.0, dive_to_m = 0.0;
    double previous_fix_utc_s = 0.0;        // the departure for the first dive
    PlanePoint previous_fix;
    std::vector<PlanePoint> remaining_waypoints;  // what it flies next if not handed a new list
    double waypoint_radius_m = 0.0;               // the list being flown's list_when_wpt_dist (0: the model's)
};

// Called at each surfacing; may return a new goto list to fly instead of the
// rest of the current one.
// `note` receives a line for the surfacing log.
using ReplanCallback = std::function<std::optional<GotoPlan>(const SurfacingReport& report, std::string& note)>;

// Flies `lists` (in order) from `start` at `depart_utc_s` until within the
// goal radius of `goal`, or `max_duration_s`.
SimulationOutcome simulate_glider(const CurrentField& truth, const GliderModel& model, PlanePoint start,
                                  double depart_utc_s, PlanePoint goal, const std::vector<GotoPlan>& lists,
                                  const ReplanCallback& replan, double max_duration_s);

}  // namespace glidepath
