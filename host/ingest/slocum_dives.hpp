// A deployment's dives from a Slocum's own flight files (.dbd, .sbd, .mbd
// and their compressed twins; science files are not needed): one dive per
// time underwater between two GPS surfacings, with what the glider knew and
// reported about it. docs/glider-data.md, "Dives", says how each field is
// found and what a subset of sensors leaves empty.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "base/glider_frame.hpp"
#include "ingest/slocum_data_file.hpp"
#include "ocean/dive_history.hpp"

namespace glidepath::slocum {

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct Fix {
    double utc_s = kUnknown, lat_deg = kUnknown, lon_deg = kUnknown;
    bool known() const { return utc_s == utc_s; }
};

// A commanded waypoint (c_wpt_lat/lon) a dive steered for, and where the
// glider switched to it (its dead-reckoned position and time).
struct CommandedWaypoint {
    double lat_deg = kUnknown, lon_deg = kUnknown;
    Fix switched_at;                       // unknown for the waypoint the dive began with
    double distance_at_switch_m = kUnknown;  // m_dist_to_wpt to the waypoint before, as it switched
};

struct Dive {
    Fix start, end;                        // the last fix before it, the first after it
    double dive_utc_s = kUnknown;          // left the surface (x_dr_state 1, else the last fix)
    double surface_utc_s = kUnknown;       // back at it (x_dr_state 2, else the first fix)
    double dr_time_s = kUnknown;           // m_dr_time at the surfacing
    double dac_used_east_m_s = kUnknown, dac_used_north_m_s = kUnknown;          // m_water_vx/vy when it dived
    double dac_first_east_m_s = kUnknown, dac_first_north_m_s = kUnknown;        // reported at the first fix
    double dac_refined_east_m_s = kUnknown, dac_refined_north_m_s = kUnknown;    // refined after it (else the first)
    double depth_min_m = kUnknown, depth_max_m = kUnknown;  // m_depth underwater
    double current_correction = kUnknown;  // u_use_current_correction
    std::vector<CommandedWaypoint> waypoints;
    double mean_speed_m_s = kUnknown;      // m_speed underwater
    double surface_time_s = kUnknown;      // from this surfacing to the next dive
    double surface_drift_m_s = kUnknown;   // first fix to last fix of that surface time
    Fix dead_reckoned;                     // m_lat/m_lon just before the end fix
    double dr_error_m = kUnknown;          // the glider's dead-reckoning error at the end fix
    bool mid_dive_fix = false;             // a fix while x_dr_state stayed underwater (DR reset)
    double yo_min_depth_m = kUnknown;      // shallowest inflection underwater (the climb-to depth)
    double gps_mag_var_rad = kUnknown;     // m_gps_mag_var at the end fix (the glider's axes turn by it)

    // A dive the vehicle model may be checked on: both fixes, the DACs, no fix in its middle.
    bool clean() const;
    double underwater_s() const { return surface_utc_s - dive_utc_s; }
    double gps_mag_var_or_zero() const { return gps_mag_var_rad == gps_mag_var_rad ? gps_mag_var_rad : 0.0; }
    // The DAC it used and the one it reported, as true east/north: the
    // glider's m_water_vx/vy lie along its own axes (onboard/base/glider_frame.hpp).
    EastNorth used_dac_east_north() const;
    EastNorth refined_dac_east_north() const;
};

struct Deployment {
    std::string glider;                         // from the files' names
    std::vector<std::string> files;             // the flight files used, in time order
    std::vector<std::string> missing_sensors;   // navigation sensors none of the files carries
    bool has_dr_state = false;                  // x_dr_state present: dives bounded by the glider's own states
    std::vector<Dive> dives;
};

// The dives of the flight files among `files` (other kinds are ignored; a
// .dbd and .sbd of the same segment: the .dbd). Throws InputError when no
// flight file is given or none carries m_present_time and GPS fixes.
Deployment extract_dives(const std::vector<DataFile>& files);

// The dive as the onboard forecast-error estimate remembers it
// (ocean/dive_history.hpp): from leaving the surface for m_dr_time (else
// until the surfacing), start and end fix, the refined DAC, the yo's
// climb-to (else the shallowest depth) and dive-to depths when known.
DiveRecord dive_record(const Dive& dive);

// Great-circle distance (m) on the mean Earth sphere; enough for the
// metres-to-kilometres distances between a glider's fixes.
double surface_distance_m(double lat0_deg, double lon0_deg, double lat1_deg, double lon1_deg);

}  // namespace glidepath::slocum
