// The vehicle model (onboard/flight/glider_flight.hpp) and the onboard
// DAC estimate (onboard/ocean/forecast_error_estimate.hpp) checked against a
// real glider's dives (`glidepath glider check`). Each clean dive with the
// navigation sensors is flown again from its start fix, steering by the
// model's own rule toward the glider's commanded waypoints (never its
// recorded headings), with its correction mode, the previous dive's mean
// m_speed and the DAC it used, through a uniform current three ways:
// forward (the DAC it used: what a planner knows when it dives), hindsight
// (the DAC it reported for this dive: the steering model alone) and
// estimated (the onboard estimate's prediction from the dives before). The
// surfacing the model predicts is set against the real first fix.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "flight/glider_flight.hpp"
#include "ingest/slocum_dives.hpp"

namespace glidepath {

// Where a replayed surfacing missed the real fix: how far, and along and
// across the track from the start fix to the end fix (m; positive: beyond
// the fix, left of the track), and the dive's run through the water (m).
struct SurfacingMiss {
    double distance_m = slocum::kUnknown, along_m = slocum::kUnknown, across_m = slocum::kUnknown;
    double water_run_m = slocum::kUnknown;
};

struct DiveReplay {
    std::size_t dive = 0;  // 1-based, as in dives.csv
    SurfacingMiss forward, hindsight, estimated;
    double before_fix_fraction = slocum::kUnknown;  // of the surface time after it, before the first fix
    double forward_miss_m = slocum::kUnknown, hindsight_miss_m = slocum::kUnknown, estimated_miss_m = slocum::kUnknown;
    double dead_reckoning_miss_m = slocum::kUnknown;  // the glider's own position just before its fix
};

// Each dive's DAC predicted from the dives before it, with no forecast.
struct DacPredictions {
    std::size_t predicted = 0;  // dives with at least one before them
    double estimator_rms_m_s = slocum::kUnknown, persistence_rms_m_s = slocum::kUnknown, mean_rms_m_s = slocum::kUnknown;
};

// The glider's own estimate errors (onboard/flight/glider_flight.hpp)
// measured from 10 replayed dives or more: the dead-reckoning speed error
// and the compass bias are the rms of the hindsight replays' misses along
// and across the track over the rms run through the water (the files cannot tell the two apart from a current:
// both fold into the DAC; what the model still misses when it knows the
// current is taken for them); the drift share is the median share of the
// surface time before the first fix. The forward misses' rms shares say
// what the change of the current from dive to dive adds.
struct ErrorModelFit {
    std::size_t dives = 0;  // 0: nothing fitted (errors left at their defaults)
    EstimateErrors errors;
    double hindsight_along_bias_m = slocum::kUnknown, hindsight_across_bias_m = slocum::kUnknown;
    double forward_along_rms_fraction = slocum::kUnknown, forward_across_rms_fraction = slocum::kUnknown;
};

struct GliderCheck {
    std::string glider;
    std::vector<DiveReplay> dives;  // the dives replayed
    std::size_t dives_skipped = 0;  // clean, but lacking a sensor the replay needs (named in `skipped_for`)
    std::string skipped_for;
    DacPredictions dac;
    ErrorModelFit error_model;
};

GliderCheck check_glider(const slocum::Deployment& deployment);

// The median and 90th percentile (nearest rank) of the known values; NaN
// when there are none.
double percentile(std::vector<double> values, double fraction);

}  // namespace glidepath
