// The vehicle in the plan: how a Slocum flies a sequence of goto lists, as
// the host planner and the onboard replanner predict it through a forecast.
// Saw-tooth yos between the list's climb-to and dive-to depths (clipped to
// the seabed minus the altitude margin) at a vertical speed; V through the
// water; steering by the current triangle with one current estimate per
// dive (the dive-averaged current of the previous dive, as the glider's DAC
// is), or straight at the waypoint with current correction off, from where
// its dead reckoning puts it (the last fix, plus its heading at V, plus the
// estimate when correction is on); switching to the next waypoint when that
// dead-reckoned position is within the waypoint radius; surfacing on the timer
// and at the end of each list, then drifting with the surface current for
// the time at the surface (GPS fix, Iridium call). After the last list it
// heads for the goal. A list may switch at its own, wider radius. It
// arrives when it truly passes within the goal radius (the vehicle's
// waypoint radius unless set), or when its dead reckoning reaches the goal
// and it is truly within kGoalReachedByReckoningFactor goal radii. The
// host's simulation harness (host/sim) flies the same rule with its own
// code through a "true" ocean: the oracle this prediction is checked
// against. No heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"
#include "base/mission_defaults.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

// A glider whose dead reckoning puts it at the goal at the end of its
// lists has arrived if it truly is within this many waypoint radii (the
// list ends there and it surfaces; a pilot counts it as there). Otherwise
// it takes a fix and heads for the goal again.
inline constexpr double kGoalReachedByReckoningFactor = 2.0;

struct VehicleModel {
    double speed_m_s = defaults::kSpeedMS;                 // horizontal, through the water
    double vertical_speed_m_s = defaults::kVerticalSpeedMS;  // dive and climb
    double surface_interval_s = defaults::kSurfaceIntervalS;  // the surfacing timer (surfacNN.ma)
    double surface_time_s = defaults::kSurfaceTimeS;        // at the surface each surfacing, drifting
    double waypoint_radius_m = defaults::kWaypointRadiusM;  // list_when_wpt_dist
    double goal_radius_m = 0.0;  // arrived within this of the goal (0: waypoint_radius_m)
    double altitude_margin_m = defaults::kAltitudeMarginM;
    double step_s = 10.0;                                   // integration step
    bool current_correction = true;                         // u_use_current_correction
    PlanePoint initial_estimate_m_s;                        // the DAC it carries at the start (plane x/y)
    // How its own estimates err (all 0: exact dead reckoning and dive
    // averages); a plan is also flown with plausible errors to see that it
    // does not rely on their absence: its dead reckoning takes the speed
    // through the water this fraction too high; its compass reads this far
    // off (it flies the heading turned by it, and dead-reckons the one it
    // meant); this fraction of each surfacing's drift falls before its fix,
    // inside the DAC's interval.
    double dr_speed_error_fraction = 0.0;
    double compass_bias_rad = 0.0;
    double surface_drift_in_dac_fraction = 0.0;
    // A flight ends as held when, over this long (0: never), it passed no
    // waypoint and came closer to the one it steers for by less than
    // kHeldProgressFraction of what its speed covers in that time: a
    // prediction need not fly on for weeks against a current it cannot beat.
    double held_window_s = 0.0;
};

inline constexpr double kHeldProgressFraction = 0.1;

// One goto list as flown: its waypoints (plane metres), yo depths and the
// distance at which it switches waypoints.
struct FlightList {
    const PlanePoint* waypoints = nullptr;
    std::size_t count = 0;
    double climb_to_m = 0.0, dive_to_m = 100.0;
    double waypoint_radius_m = 0.0;  // this list's list_when_wpt_dist (0: the vehicle's)
};

// Wider list_when_wpt_dist values a plan (or a replan) tries, in order,
// where its lists with the mission's radius do not fly robustly: in a
// current near or above the glider's speed, a waypoint missed by more than
// the radius lies upstream, and the glider steers back to it without end.
// A list that switches earlier goes on to the next point instead. The goal
// is still reached within the vehicle's own radius.
inline constexpr double kWideListRadiiM[] = {2000.0, 5000.0};

// held: no progress over VehicleModel::held_window_s (see there).
enum class FlightEnd : std::uint8_t { arrived, out_of_time, left_forecast, aground, held };
const char* flight_end_name(FlightEnd end);

struct FlightPrediction {
    FlightEnd end = FlightEnd::out_of_time;
    double arrival_utc_s = 0.0;   // within the goal radius (when arrived)
    double under_way_s = 0.0;     // time diving (the rest is at the surface)
    std::size_t surfacings = 0;   // on the timer and at list ends
    double track_length_m = 0.0;  // over ground, surface drift included
    PlanePoint final_position;    // where it truly was when the flight ended
    bool arrived() const { return end == FlightEnd::arrived; }
};

// The heading (a unit vector) that makes good the bearing of `to_target_m`
// with `estimate_m_s` as the current: the cross-track part cancelled, or,
// where it exceeds the speed, straight across the current on the target's
// side (as a glider crosses a jet faster than itself). A zero estimate
// heads straight at the target.
PlanePoint triangle_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint estimate_m_s);

// Where and when a flight surfaced (before its drift), into caller memory:
// the first `capacity` surfacings; `count` says how many were kept.
struct SurfacingTrace {
    PlanePoint* surfaced_at = nullptr;
    double* surfaced_utc_s = nullptr;
    std::size_t capacity = 0;
    std::size_t count = 0;
};

// Flies `lists` in order from `start` at `depart_utc_s` through `field`
// until within the waypoint radius of `goal` or `max_duration_s`. When
// `passed_utc_s` is given it receives, for each waypoint of every list in
// order, the time the glider switched past it (NaN if never); `passed_at`,
// where it truly was then (its dead reckoning said: at the waypoint);
// `surfacings`, where and when it surfaced.
FlightPrediction predict_flight(const CurrentField& field, const VehicleModel& vehicle, PlanePoint start,
                                double depart_utc_s, PlanePoint goal, const FlightList* lists, std::size_t list_count,
                                double max_duration_s, double* passed_utc_s = nullptr,
                                PlanePoint* passed_at = nullptr, SurfacingTrace* surfacings = nullptr);

// The glider's own estimate errors a flight is also predicted with, to see
// that it does not rely on their absence. These defaults are typical
// magnitudes; a glider's measured ones (`glidepath glider`, glider.toml)
// reach the plan as [glider] keys and the replanner as mission plan keys.
struct EstimateErrors {
    double dr_speed_error_fraction = 0.05;
    double compass_bias_deg = 2.0;
    double surface_drift_in_dac_fraction = 0.2;
};

// A flight predicted with exact estimates and with the errors both ways
// (speed and compass +, then -; the drift fraction both times).
struct FlightSpread {
    FlightPrediction exact;
    std::size_t error_flights_arrived = 0;                 // of 2
    double error_arrival_utc_s[2] = {0.0, 0.0};            // 0: that flight does not arrive
    double latest_arrival_utc_s = 0.0;                     // of the exact flight and the error flights that arrive
    bool arrives_robustly() const { return exact.arrived() && error_flights_arrived == 2; }
};

// predict_flight three times: exact, then with `errors` each way; the
// passing times and places are the exact flight's. An error flight that
// takes over twice the exact one's time (plus a day) counts as not
// arriving. Given an `incumbent` that arrives robustly, the error flights
// are skipped (none counted as arriving) when the exact arrival is already
// later than the incumbent's latest: such a flight cannot be better; and
// the error flights are flown no longer than to a minute past that latest
// (kCutBeyondIncumbentS): one still under way there counts as not arriving,
// which loses to the incumbent as arriving later would.
inline constexpr double kCutBeyondIncumbentS = 60.0;
FlightSpread predict_flight_spread(const CurrentField& field, const VehicleModel& vehicle, const EstimateErrors& errors,
                                   PlanePoint start, double depart_utc_s, PlanePoint goal, const FlightList* lists,
                                   std::size_t list_count, double max_duration_s, double* passed_utc_s = nullptr,
                                   PlanePoint* passed_at = nullptr, const FlightSpread* incumbent = nullptr);

// Whether `a` is the better flight: it arrives with exact estimates, then
// more of its error flights arrive, then its latest arrival is sooner by
// more than `margin_s`, then (within the margin) its exact arrival is sooner.
bool flies_better(const FlightSpread& a, const FlightSpread& b, double margin_s = 0.0);

}  // namespace glidepath
