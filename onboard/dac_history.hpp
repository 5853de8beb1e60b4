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

#include "replan_inputs.hpp"

namespace glidepath {

inline constexpr std::size_t kMaxHistoryDives = 64;

struct DiveRecord {
    double start_utc_s = 0.0, end_utc_s = 0.0;        // the interval the DAC averaged
    double start_lat_deg = 0.0, start_lon_deg = 0.0;  // dive start (the previous fix)
    double end_lat_deg = 0.0, end_lon_deg = 0.0;      // the fix after it
    double dac_east_m_s = 0.0, dac_north_m_s = 0.0;
    double climb_to_m = 0.0, dive_to_m = 0.0;
    bool track_known = false, profile_known = false, rejected = false;
};

struct DacHistory {
    DiveRecord dives[kMaxHistoryDives];  // oldest first
    std::size_t count = 0;

    // Adds `dive` as the newest, keeping at most `capacity` (<= kMaxHistoryDives)
    // dives; a dive ending no later than the newest one (the same surfacing
    // replanned again) replaces the dives from there on.
    void add(const DiveRecord& dive, std::size_t capacity);
    DiveRecord& newest() { return dives[count - 1]; }
    std::size_t dives_rejected_count() const {
        std::size_t n = 0;
        for (std::size_t k = 0; k < count; ++k) n += dives[k].rejected ? 1u : 0u;
        return n;
    }
    const DiveRecord& newest() const { return dives[count - 1]; }
};

// The dive a surfacing state describes: from the previous fix (the glider
// dives right after it) for m_dr_time, or until the time at the surface
// before this fix began; without a previous fix the fix stands for the
// whole dive, over m_dr_time (else one surfacing interval) before it. With
// the yo flown when given, else the mission's depth range.
DiveRecord dive_from_state(const SurfacingState& state, const MissionPlanFile& plan);

[[nodiscard]] ParseError parse_dac_history(const char* text, std::size_t size, DacHistory& history);
// The history as text; returns the length, or 0 if it does not fit.
std::size_t format_dac_history(const DacHistory& history, char* out, std::size_t capacity);

}  // namespace glidepath
