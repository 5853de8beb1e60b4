// The mission's recent dives as the forecast-error estimate sees them: for
// each, the interval its depth-averaged current (DAC) averaged, where the
// dive began and ended, the DAC, the yo flown, and whether the innovation
// gate rejected it. Bounded (the newest kMaxHistoryDives), no heap. How a
// surfacing becomes a record and the file the replanner keeps them in:
// replan/dac_history.hpp.
#pragma once

#include <cstddef>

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

}  // namespace glidepath
