// The vehicle in the plan: how a Slocum flies a sequence of goto lists, as
// the host planner and the onboard replanner predict it through a forecast.
// Saw-tooth yos between the list's climb-to and dive-to depths (clipped to
// the seabed minus the altitude margin) at a vertical speed; V through the
// water; steering by the current triangle with one current estimate per
// dive (the dive-averaged current of the previous dive, as the glider's DAC
// is), or straight at the waypoint with current correction off; switching
// to the next waypoint within the waypoint radius; surfacing on the timer
// and at the end of each list, then drifting with the surface current for
// the time at the surface (GPS fix, Iridium call). After the last list it
// heads for the goal. The host's simulation harness (host/sim) flies the
// same rule with its own code through a "true" ocean: the oracle this
// prediction is checked against. No heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "current_field.hpp"
#include "mission_defaults.hpp"
#include "transverse_mercator.hpp"

namespace glidepath {

struct VehicleModel {
    double speed_m_s = defaults::kSpeedMS;                 // horizontal, through the water
    double vertical_speed_m_s = defaults::kVerticalSpeedMS;  // dive and climb
    double surface_interval_s = defaults::kSurfaceIntervalS;  // the surfacing timer (surfacNN.ma)
    double surface_time_s = defaults::kSurfaceTimeS;        // at the surface each surfacing, drifting
    double waypoint_radius_m = defaults::kWaypointRadiusM;  // list_when_wpt_dist
    double altitude_margin_m = defaults::kAltitudeMarginM;
    double step_s = 10.0;                                   // integration step
    bool current_correction = true;                         // u_use_current_correction
    PlanePoint initial_estimate_m_s;                        // the DAC it carries at the start (plane x/y)
};

// One goto list as flown: its waypoints (plane metres) and yo depths.
struct FlightList {
    const PlanePoint* waypoints = nullptr;
    std::size_t count = 0;
    double climb_to_m = 0.0, dive_to_m = 100.0;
};

enum class FlightEnd : std::uint8_t { arrived, out_of_time, left_forecast, aground };
const char* flight_end_name(FlightEnd end);

struct FlightPrediction {
    FlightEnd end = FlightEnd::out_of_time;
    double arrival_utc_s = 0.0;   // within the goal radius (when arrived)
    double under_way_s = 0.0;     // time diving (the rest is at the surface)
    std::size_t surfacings = 0;   // on the timer and at list ends
    double track_length_m = 0.0;  // over ground, surface drift included
    bool arrived() const { return end == FlightEnd::arrived; }
};

// The heading (a unit vector) that makes good the bearing of `to_target_m`
// with `estimate_m_s` as the current: the cross-track part cancelled, or,
// where it exceeds the speed, straight across the current on the target's
// side (as a glider crosses a jet faster than itself). A zero estimate
// heads straight at the target.
PlanePoint triangle_heading(PlanePoint to_target_m, double speed_m_s, PlanePoint estimate_m_s);

// Flies `lists` in order from `start` at `depart_utc_s` through `field`
// until within the waypoint radius of `goal` or `max_duration_s`. When
// `passed_utc_s` is given it receives, for each waypoint of every list in
// order, the time the glider switched past it (NaN if never).
FlightPrediction predict_flight(const CurrentField& field, const VehicleModel& vehicle, PlanePoint start,
                                double depart_utc_s, PlanePoint goal, const FlightList* lists, std::size_t list_count,
                                double max_duration_s, double* passed_utc_s = nullptr);

}  // namespace glidepath
