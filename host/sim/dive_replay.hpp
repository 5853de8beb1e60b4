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

#include "ingest/slocum_dives.hpp"

namespace glidepath {

struct DiveReplay {
    std::size_t dive = 0;  // 1-based, as in dives.csv
    double forward_miss_m = slocum::kUnknown, hindsight_miss_m = slocum::kUnknown, estimated_miss_m = slocum::kUnknown;
    double dead_reckoning_miss_m = slocum::kUnknown;  // the glider's own position just before its fix
};

// Each dive's DAC predicted from the dives before it, with no forecast.
struct DacPredictions {
    std::size_t predicted = 0;  // dives with at least one before them
    double estimator_rms_m_s = slocum::kUnknown, persistence_rms_m_s = slocum::kUnknown, mean_rms_m_s = slocum::kUnknown;
};

struct GliderCheck {
    std::string glider;
    std::vector<DiveReplay> dives;  // the dives replayed
    std::size_t dives_skipped = 0;  // clean, but lacking a sensor the replay needs (named in `skipped_for`)
    std::string skipped_for;
    DacPredictions dac;
};

GliderCheck check_glider(const slocum::Deployment& deployment);

// The median and 90th percentile (nearest rank) of the known values; NaN
// when there are none.
double percentile(std::vector<double> values, double fraction);

}  // namespace glidepath
