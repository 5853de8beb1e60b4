// The mission's recent dives as the replanner remembers them: for each, the
// interval its depth-averaged current (DAC) averaged, where the dive began
// and ended, the DAC, the yo flown, and whether the innovation gate rejected
// it. Bounded (the newest kMaxHistoryDives), no heap. Kept on board as
// DIR/replan.dac_history, written atomically after each replan:
//   format glidepath-dac-history-1
//   dive START_UTC_S END_UTC_S LAT0 LON0 LAT1 LON1 DAC_E DAC_N CLIMB_TO DIVE_TO FLAGS
// FLAGS is the sum of 1 (track known: LAT0/LON0 is the dive start, else the
// fix stands for the whole dive), 2 (profile known: CLIMB_TO/DIVE_TO flown,
// else the mission's depth range) and 4 (rejected by the gate).
#pragma once

#include <cstddef>

#include "ocean/dive_history.hpp"
#include "ocean/forecast_error_estimate.hpp"
#include "replan/replan_inputs.hpp"

namespace glidepath {

// The dive a surfacing state describes: from the previous fix (the glider
// dives right after it) for m_dr_time, or until the time at the surface
// before this fix began; without a previous fix the fix stands for the
// whole dive, over m_dr_time (else one surfacing interval) before it. With
// the yo flown when given, else the mission's depth range.
DiveRecord dive_from_state(const SurfacingState& state, const MissionPlanFile& plan);

// The estimate's settings as the mission plan gives them.
inline EstimateSettings estimate_settings(const MissionPlanFile& plan) {
    return EstimateSettings{plan.dac_correction, plan.altitude_margin_m, plan.dac_memory_s, plan.dac_noise_m_s, plan.dac_gate,
                            plan.dac_tide_sigma_m_s, plan.dac_field};
}

// The correction field's scales as the mission plan gives them.
inline ResidualFieldScales residual_field_scales(const MissionPlanFile& plan) {
    return ResidualFieldScales{plan.dac_field_length_m, plan.dac_field_time_s, plan.dac_field_signal_m_s, plan.dac_noise_m_s};
}

[[nodiscard]] ParseError parse_dac_history(const char* text, std::size_t size, DacHistory& history);
// The history as text; returns the length, or 0 if it does not fit.
std::size_t format_dac_history(const DacHistory& history, char* out, std::size_t capacity);

}  // namespace glidepath
