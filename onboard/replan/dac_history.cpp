#include "replan/dac_history.hpp"

#include <cmath>
#include <cstring>

#include "base/text_buffer.hpp"
#include "base/text_lines.hpp"

namespace glidepath {

DiveRecord dive_from_state(const SurfacingState& state, const MissionPlanFile& plan) {
    DiveRecord dive;
    dive.end_utc_s = state.time_utc_s;
    dive.end_lat_deg = state.lat_deg;
    dive.end_lon_deg = state.lon_deg;
    const EastNorth dac = surfacing_dac_east_north(state);  // (the history keeps true east/north)
    dive.dac_east_m_s = dac.east;
    dive.dac_north_m_s = dac.north;
    dive.track_known = state.has_previous_fix;
    dive.start_lat_deg = state.has_previous_fix ? state.previous_lat_deg : state.lat_deg;
    dive.start_lon_deg = state.has_previous_fix ? state.previous_lon_deg : state.lon_deg;
    // The glider dives right after the previous fix; the DAC covers its
    // time underwater from then.
    if (state.has_previous_fix) {
        dive.start_utc_s = state.previous_time_utc_s;
        dive.end_utc_s = state.has_dr_time ? state.previous_time_utc_s + state.dr_time_s : state.time_utc_s - plan.surface_time_s;
    } else {
        dive.start_utc_s = state.time_utc_s - (state.has_dr_time ? state.dr_time_s : plan.surface_interval_s);
    }
    if (dive.end_utc_s > state.time_utc_s) dive.end_utc_s = state.time_utc_s;
    if (!(dive.end_utc_s - dive.start_utc_s > 60.0)) dive.start_utc_s = dive.end_utc_s - 60.0;
    dive.profile_known = state.has_profile;
    dive.climb_to_m = state.has_profile ? state.climb_to_m : plan.dive.min_depth_m;
    dive.dive_to_m = state.has_profile ? state.dive_to_m : plan.dive.max_depth_m;
    return dive;
}

ParseError parse_dac_history(const char* text, std::size_t size, DacHistory& history) {
    history.count = 0;
    std::size_t pos = 0, line_number = 0;
    bool have_format = false;
    while (pos < size) {
        const TextLine line = next_text_line(text, size, pos);
        ++line_number;
        if (line.count == 0) continue;
        if (line.too_long) return ParseError{line_number, "line has too many or too long words"};
        if (!have_format) {
            if (!is_format_line(line, "glidepath-dac-history-1")) {
                return ParseError{line_number, "first line must be 'format glidepath-dac-history-1'"};
            }
            have_format = true;
            continue;
        }
        if (line.count != 12 || std::strcmp(line.words[0], "dive") != 0) {
            return ParseError{line_number, "expected 'dive' and 11 numbers"};
        }
        double v[11];
        for (int k = 0; k < 11; ++k) {
            if (!decimal_number(line.words[k + 1], v[k])) return ParseError{line_number, "expected 'dive' and 11 numbers"};
        }
        DiveRecord d;
        d.start_utc_s = v[0], d.end_utc_s = v[1];
        d.start_lat_deg = v[2], d.start_lon_deg = v[3], d.end_lat_deg = v[4], d.end_lon_deg = v[5];
        d.dac_east_m_s = v[6], d.dac_north_m_s = v[7], d.climb_to_m = v[8], d.dive_to_m = v[9];
        const double flags = v[10];
        if (!(flags >= 0 && flags <= 7 && flags == std::floor(flags))) return ParseError{line_number, "FLAGS must be 0-7"};
        const int f = static_cast<int>(flags);
        d.track_known = (f & 1) != 0, d.profile_known = (f & 2) != 0, d.rejected = (f & 4) != 0;
        if (!(d.start_utc_s < d.end_utc_s) || std::fabs(d.start_lat_deg) > 90 || std::fabs(d.end_lat_deg) > 90 ||
            std::fabs(d.dac_east_m_s) > 5 || std::fabs(d.dac_north_m_s) > 5 || !(d.dive_to_m >= d.climb_to_m)) {
            return ParseError{line_number, "dive values out of range (start after end, latitude, DAC over 5 m/s, depths)"};
        }
        if (history.count > 0 && !(d.end_utc_s > history.newest().end_utc_s)) {
            return ParseError{line_number, "dives not in time order"};
        }
        if (history.count == kMaxHistoryDives) return ParseError{line_number, "more than 64 dives"};
        history.dives[history.count++] = d;
    }
    if (!have_format) return ParseError{line_number, "empty file (no format line)"};
    return ParseError{};
}

std::size_t format_dac_history(const DacHistory& history, char* out, std::size_t capacity) {
    TextBuffer text(out, capacity);
    text.append("format glidepath-dac-history-1\n# written by glidepath-onboard; format in onboard/replan/dac_history.hpp\n");
    for (std::size_t k = 0; k < history.count; ++k) {
        const DiveRecord& d = history.dives[k];
        const int flags = (d.track_known ? 1 : 0) + (d.profile_known ? 2 : 0) + (d.rejected ? 4 : 0);
        text.append("dive %.0f %.0f %.6f %.6f %.6f %.6f %.4f %.4f %.1f %.1f %d\n", d.start_utc_s, d.end_utc_s,
                    d.start_lat_deg, d.start_lon_deg, d.end_lat_deg, d.end_lon_deg, d.dac_east_m_s, d.dac_north_m_s,
                    d.climb_to_m, d.dive_to_m, flags);
    }
    return text.overflowed() ? 0 : text.size();
}

}  // namespace glidepath
