// What the onboard replanner is given at a surfacing, parsed without heap:
//
// The mission plan file (written by `glidepath plan` as mission_plan.gpm),
// one "key value" per line, '#' comments:
//   format glidepath-mission-plan-1        (first line)
//   speed_m_s 0.3                          glider speed through the water
//   min_depth_m 0 | max_depth_m 200 | max_climb_to_m 100 | min_amplitude_m 50
//   climb_to_levels 3 | dive_to_levels 4   the dive profile set (docs/planning.md)
//   altitude_margin_m 5 | min_dive_depth_m 10
//   lattice_spacing_m 2000 | stencil_radius 3
//   onboard_max_stencil_radius 2           onboard replans use min(stencil_radius, this)
//   max_waypoints 8 | waypoint_radius_m 500
//   vertical_speed_m_s 0.15 | surface_interval_s 14400 | surface_time_s 900 | current_correction 1
//                                          the vehicle the ETA is predicted with (glider_flight.hpp)
//   target_close_m 5000                    aim past a target closer than this
//   lateness_tolerance_s 21600             skip a target that cannot be met within this
//   commanded_waypoints 0                  1: the goto list commands displaced points (GENIoS-style)
//                                          where the vehicle model flies them better (0: the route's
//                                          own points; docs/planning.md says why off)
//   held_response 0                        held for a day (progress_watch.hpp): 0 the usual replan
//                                          (logged); 1 on to the next subordinate target where that
//                                          flies; 2 that, else the DACs' residual trusted farther and
//                                          longer (0: the closed-loop study found 1 and 2 later;
//                                          docs/planning.md)
//   forecast_hold_s 0                      a fix past the forecast's end replans with its last
//                                          currents held (persistence) this long; beyond, the tile is
//                                          stale and refused (0: at once; docs/planning.md says why)
//   region_margin_m 30000                  replanning area: fix-target box + margin
//   max_compute_s 30 | max_vertices 40000 | extra_time_s 1800
//   max_replan_expansions 20000            all of a replan's searches together (0: unlimited);
//                                          the log says work_cut=yes where it ran out
//   dac_correction 1 | dac_length_scale_m 20000 | dac_time_scale_s 21600
//   dac_history_dives 24 | dac_memory_s 172800 | dac_noise_m_s 0.04 | dac_gate 5
//   dac_tide_sigma_m_s 0.02                the prior spread of the estimate's tidal terms (raise
//                                          it where tides are strong)
//                                          the forecast-error estimate (forecast_error_estimate.hpp)
//   dac_field 1 | dac_field_length_m 10000 | dac_field_time_s 21600 | dac_field_signal_m_s 0.1
//                                          every accepted dive's residual spread by objective
//                                          analysis (ocean/dive_residual_field.hpp) in place of
//                                          the newest's (0: the newest's alone, as before 2026-12-25)
//   dr_speed_error_fraction 0.05 | compass_bias_deg 2 | surface_drift_in_dac_fraction 0.2
//                                          the glider's estimate errors its flights are also flown
//                                          with (flight/glider_flight.hpp EstimateErrors)
//   target LAT LON PLANNED_UTC_S           subordinate targets in order; the last is the goal
//   coastline_clearance_m 1000             a replan keeps this far off the coastline below (0: none)
//   coastline_tolerance_m 50               how far the lines below may be from the true shore
//                                          (their simplification): cells within clearance plus
//                                          this are blocked (search/coastline_clearance.hpp)
//   coastline_source GSHHG-2.3.7-f         where the lines came from (one word, for the log)
//   coastline_line                         starts a coastline polyline; then its points,
//   coastline LAT LON [LAT LON ...]        up to 5 pairs a line, in order
//   restricted_area                        starts a restricted area (a polygon the host plan
//   restricted LAT LON [LAT LON ...]       kept out of, as [[restricted_areas]]); its vertices
//
// Numbers are decimal, optionally with an exponent (1.5e3); hexadecimal,
// inf and nan are refused.
//
// The surfacing state, as a science-bay script writes it:
//   time_utc_s 1704103200                  UTC seconds of the GPS fix
//   lat_deg 48.1 | lon_deg -51.3           the fix, decimal degrees
//   m_water_vx 0.05 | m_water_vy -0.01     depth-averaged current of the last dive, m/s, as the
//                                          glider reports it: along its own axes (base/glider_frame.hpp)
// and, optional (older state files lack them; the replan says what it
// assumed instead):
//   prev_time_utc_s 1704088800             the previous fix, where and when the dive began
//   prev_lat_deg 48.0 | prev_lon_deg -51.4 (all three or none)
//   m_dr_time 13500                        seconds underwater the DAC averaged (Slocum m_dr_time)
//   climb_to_m 0 | dive_to_m 180           the yo flown (both or none)
//   m_gps_mag_var 0.054                    the GPS's magnetic variation, radians (0 if not given)
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/mission_defaults.hpp"
#include "base/text_lines.hpp"
#include "base/glider_frame.hpp"
#include "base/transverse_mercator.hpp"
#include "flight/dive_profiles.hpp"
#include "flight/glider_flight.hpp"

namespace glidepath {

inline constexpr std::size_t kMaxTargets = 64;

struct MissionTarget {
    double lat_deg = 0.0, lon_deg = 0.0;
    double planned_utc_s = 0.0;
};

struct MissionPlanFile {
    double speed_m_s = defaults::kSpeedMS;
    DiveProfileParameters dive;
    double altitude_margin_m = defaults::kAltitudeMarginM, min_dive_depth_m = defaults::kMinDiveDepthM;
    double lattice_spacing_m = defaults::kLatticeSpacingM;
    int stencil_radius = defaults::kStencilRadius;
    int onboard_max_stencil_radius = defaults::kOnboardMaxStencilRadius;
    int max_waypoints = defaults::kMaxWaypointsPerList;
    double waypoint_radius_m = defaults::kWaypointRadiusM;
    double vertical_speed_m_s = defaults::kVerticalSpeedMS;
    double surface_interval_s = defaults::kSurfaceIntervalS;
    double surface_time_s = defaults::kSurfaceTimeS;
    bool current_correction = true;  // u_use_current_correction the goto lists are flown with
    bool commanded_waypoints = false;  // displaced goto points where they fly better (off: the route's own)
    int held_response = 0;             // held: 0 the usual replan, 1 the next target, 2 that or the DACs trusted (above)
    double target_close_m = 5000.0;
    double lateness_tolerance_s = 6 * 3600.0;
    double forecast_hold_s = 0.0;  // past the forecast's end, its last currents are held this long (0: refused)
    double region_margin_m = 30000.0;
    double max_compute_s = 30.0;
    // A replan's work, whatever the machine's load: the vertices all its
    // searches may expand together (0: unlimited); past it the search under
    // way keeps its best partial route and no other starts.
    std::uint32_t max_replan_expansions = 20000;
    std::uint32_t max_vertices = 40000;
    double extra_time_s = 1800.0;
    bool dac_correction = true;
    double dac_length_scale_m = 20000.0, dac_time_scale_s = 6 * 3600.0;  // the newest dive's residual, spread
    int dac_history_dives = 24;        // dives the forecast-error estimate remembers
    double dac_memory_s = defaults::kDacMemoryS;
    double dac_noise_m_s = defaults::kDacNoiseMS;
    double dac_gate = defaults::kDacGate;
    double dac_tide_sigma_m_s = defaults::kDacTideSigmaMS;
    // The correction field (ocean/dive_residual_field.hpp): every accepted
    // dive's residual spread by objective analysis, in place of the newest's
    // (scales chosen by the closed-loop study, docs/studies.md).
    bool dac_field = true;
    double dac_field_length_m = 10000.0, dac_field_time_s = 6 * 3600.0, dac_field_signal_m_s = 0.1;
    // The glider's own estimate errors the replan's flights are also flown
    // with (the host's [glider] keys, measured by `glidepath glider` or the defaults).
    EstimateErrors estimate_errors;
    MissionTarget targets[kMaxTargets];
    std::size_t target_count = 0;
    double coastline_clearance_m = 0.0, coastline_tolerance_m = 0.0;
    char coastline_source[kMaxWordBytes] = "";
    std::size_t coastline_points = 0, coastline_lines = 0;  // counted as read, stored or not
    std::size_t restricted_points = 0, restricted_areas = 0;

    // The stencil an onboard replan uses.
    int replan_stencil_radius() const {
        return stencil_radius < onboard_max_stencil_radius ? stencil_radius : onboard_max_stencil_radius;
    }
};

struct SurfacingState {
    double time_utc_s = 0.0;
    double lat_deg = 0.0, lon_deg = 0.0;
    double water_vx_m_s = 0.0, water_vy_m_s = 0.0;  // along the glider's axes
    double gps_mag_var_rad = 0.0;
    // Optional: the dive the DAC was measured over.
    bool has_previous_fix = false;
    double previous_time_utc_s = 0.0, previous_lat_deg = 0.0, previous_lon_deg = 0.0;
    bool has_dr_time = false;
    double dr_time_s = 0.0;
    bool has_profile = false;
    double climb_to_m = 0.0, dive_to_m = 0.0;
};

// Polylines a mission plan file carries (its coastline, its restricted
// areas' outlines), in memory the caller owns: line k is
// points[line_starts[k] .. line_starts[k + 1]).
struct GeoPolylines {
    GeoPoint* points = nullptr;
    std::size_t point_capacity = 0;
    std::uint32_t* line_starts = nullptr;  // line_capacity + 1 entries
    std::size_t line_capacity = 0;
    std::size_t point_count = 0, line_count = 0;
};

// Where parsing failed: the 1-based line, and a static description.
struct ParseError {
    std::size_t line = 0;
    const char* what = nullptr;
    bool ok() const { return what == nullptr; }
};

// Parses a mission plan file held in memory (need not be NUL-terminated);
// its coastline into `coast` and its restricted areas into `areas` when
// given (refused if they do not fit), otherwise only counted.
[[nodiscard]] ParseError parse_mission_plan(const char* text, std::size_t size, MissionPlanFile& plan,
                                            GeoPolylines* coast = nullptr, GeoPolylines* areas = nullptr);
// Writes `plan` as mission plan text, every key of the table the parser
// reads, the targets, then `coast` and `areas` if given; returns the
// length, or 0 if it does not fit.
std::size_t format_mission_plan(const MissionPlanFile& plan, char* out, std::size_t capacity,
                                const GeoPolylines* coast = nullptr, const GeoPolylines* areas = nullptr);
// Parses surfacing state lines: the first five keys required, the dive's
// optional (a group all or none), none twice.
[[nodiscard]] ParseError parse_surfacing_state(const char* text, std::size_t size, SurfacingState& state);

// The state's DAC as true east/north, m/s.
inline EastNorth surfacing_dac_east_north(const SurfacingState& state) {
    return glider_axes_to_east_north(state.lat_deg, state.lon_deg, state.gps_mag_var_rad, state.water_vx_m_s, state.water_vy_m_s);
}

}  // namespace glidepath
