// What `glidepath glider` writes of a deployment's dives: dives.csv and
// dives.json (one row per dive), the onboard replanner's inputs for the last
// surfacing (state.txt, replan.dac_history), and glider.toml, the glider's
// keys measured from its clean dives. docs/glider-data.md, "Dives".
#pragma once

#include <cstddef>
#include <string>

#include "ingest/slocum_dives.hpp"
#include "sim/dive_replay.hpp"

namespace glidepath {

// Medians over the clean dives (NaN where no dive has the sensor).
struct GliderMeasures {
    std::size_t dives = 0, clean_dives = 0;
    double speed_m_s = slocum::kUnknown;           // m_speed underwater
    double underwater_h = slocum::kUnknown;        // time underwater per dive: the surfacing interval
    double surface_time_min = slocum::kUnknown;    // at the surface between dives
    double surface_drift_m_s = slocum::kUnknown;
    double switch_distance_m = slocum::kUnknown;   // m_dist_to_wpt when it switched waypoints
    double dr_error_m = slocum::kUnknown;          // its own dead reckoning at the fix
    double current_correction = slocum::kUnknown;  // the value most dives flew with
    // (fix - dead reckoning) / m_dr_time along the glider's axes
    // (base/glider_frame.hpp) against its first DAC; the same taken as true
    // east/north on the fix's tangent plane.
    double dac_formula_rms_m_s = slocum::kUnknown;
    double dac_formula_tangent_rms_m_s = slocum::kUnknown;
    // The rotation that best turns the formula's DAC into the glider's own
    // (least squares; near zero once the axes are the glider's), the rms
    // left after it, and the UTM grid convergence at the dives (the angle
    // between UTM grid north and true north).
    double dac_rotation_deg = slocum::kUnknown;
    double dac_formula_rotated_rms_m_s = slocum::kUnknown;
    double utm_convergence_deg = slocum::kUnknown;
};

GliderMeasures measure_glider(const slocum::Deployment& deployment);

// The DAC the glider's own formula gives for `dive`: its fix less its
// dead-reckoned position on the UTM grid, turned by m_gps_mag_var onto the
// glider's axes (base/glider_frame.hpp), over m_dr_time, plus the DAC it
// used when it flew with current correction on; NaN where a term is unknown.
void dac_from_formula(const slocum::Dive& dive, double& east_m_s, double& north_m_s);

std::string dives_csv(const slocum::Deployment& deployment);
std::string dives_json(const slocum::Deployment& deployment, const GliderMeasures& measures);
// The newest dive with an end fix and a DAC as the onboard replanner's
// surfacing state (onboard/replan/replan_inputs.hpp); throws InputError
// when no dive has both.
std::string surfacing_state_text(const slocum::Deployment& deployment);
// The clean dives as replan.dac_history (onboard/replan/dac_history.hpp),
// the newest the replanner remembers.
std::string dac_history_text(const slocum::Deployment& deployment);
// `glidepath glider check --json`: one object with `dives` (replayed), for
// each of forward, hindsight, estimated and glider_dead_reckoning the
// median_m and p90_m of the miss, dac_formula_rms_m_s, and dac_rms_m_s
// (estimator, persistence, mean).
std::string check_json(const GliderCheck& check, const GliderMeasures& measures);
// The same as text for a person.
std::string check_text(const GliderCheck& check, const GliderMeasures& measures);

// With the estimate errors `check` fitted from the replays, when it did.
std::string glider_toml(const slocum::Deployment& deployment, const GliderMeasures& measures, const GliderCheck& check);
// The medians over the clean dives, a line each, for a person.
std::string measures_text(const GliderMeasures& measures);

}  // namespace glidepath
