#include "replan_inputs.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace glidepath {

namespace {

// One line split into at most four whitespace-separated words, in place.
struct Line {
    char words[4][64] = {};
    int count = 0;
    bool too_long = false;
};

// Reads the line starting at text[pos]; advances pos past its newline.
Line next_line(const char* text, std::size_t size, std::size_t& pos) {
    Line line;
    int word = -1;
    std::size_t length = 0;
    bool in_word = false, comment = false;
    for (; pos < size && text[pos] != '\n'; ++pos) {
        const char c = text[pos];
        if (comment) continue;
        if (c == '#') {
            comment = true;
            continue;
        }
        const bool space = c == ' ' || c == '\t' || c == '\r';
        if (space) {
            in_word = false;
            continue;
        }
        if (!in_word) {
            in_word = true;
            if (++word >= 4) {
                line.too_long = true;
                continue;
            }
            length = 0;
        }
        if (word < 4) {
            if (length + 1 >= sizeof line.words[0]) {
                line.too_long = true;
                continue;
            }
            line.words[word][length++] = c;
            line.words[word][length] = '\0';
        }
    }
    if (pos < size) ++pos;  // the newline
    line.count = word + 1 > 4 ? 4 : word + 1;
    return line;
}

bool number(const char* word, double& out) {
    char* end = nullptr;
    const double value = std::strtod(word, &end);
    if (end == word || *end != '\0' || !std::isfinite(value)) return false;
    out = value;
    return true;
}

}  // namespace

ParseError parse_mission_plan(const char* text, std::size_t size, MissionPlanFile& plan) {
    plan = MissionPlanFile{};
    std::size_t pos = 0, line_number = 0;
    bool have_format = false;
    while (pos < size) {
        const Line line = next_line(text, size, pos);
        ++line_number;
        if (line.count == 0) continue;
        if (line.too_long) return ParseError{line_number, "line has too many or too long words"};
        const char* key = line.words[0];
        if (!have_format) {
            if (std::strcmp(key, "format") != 0 || line.count != 2 ||
                std::strcmp(line.words[1], "glidepath-mission-plan-1") != 0) {
                return ParseError{line_number, "first line must be 'format glidepath-mission-plan-1'"};
            }
            have_format = true;
            continue;
        }
        if (std::strcmp(key, "target") == 0) {
            MissionTarget target;
            if (line.count != 4 || !number(line.words[1], target.lat_deg) || !number(line.words[2], target.lon_deg) ||
                !number(line.words[3], target.planned_utc_s) || std::fabs(target.lat_deg) > 90.0) {
                return ParseError{line_number, "target needs LAT LON PLANNED_UTC_S (numbers, |LAT| <= 90)"};
            }
            if (plan.target_count == kMaxTargets) return ParseError{line_number, "more than 64 targets"};
            plan.targets[plan.target_count++] = target;
            continue;
        }
        double value = 0.0;
        if (line.count != 2 || !number(line.words[1], value)) return ParseError{line_number, "expected 'key number'"};
        struct Field {
            const char* key;
            double* target;
        };
        double climb_levels = plan.dive.climb_to_levels, dive_levels = plan.dive.dive_to_levels;
        double stencil = plan.stencil_radius, max_waypoints = plan.max_waypoints, max_vertices = plan.max_vertices;
        double dac = plan.dac_correction ? 1.0 : 0.0;
        const Field fields[] = {{"speed_m_s", &plan.speed_m_s},
                                {"min_depth_m", &plan.dive.min_depth_m},
                                {"max_depth_m", &plan.dive.max_depth_m},
                                {"max_climb_to_m", &plan.dive.max_climb_to_m},
                                {"min_amplitude_m", &plan.dive.min_amplitude_m},
                                {"climb_to_levels", &climb_levels},
                                {"dive_to_levels", &dive_levels},
                                {"altitude_margin_m", &plan.altitude_margin_m},
                                {"min_dive_depth_m", &plan.min_dive_depth_m},
                                {"lattice_spacing_m", &plan.lattice_spacing_m},
                                {"stencil_radius", &stencil},
                                {"max_waypoints", &max_waypoints},
                                {"waypoint_radius_m", &plan.waypoint_radius_m},
                                {"target_close_m", &plan.target_close_m},
                                {"lateness_tolerance_s", &plan.lateness_tolerance_s},
                                {"region_margin_m", &plan.region_margin_m},
                                {"max_compute_s", &plan.max_compute_s},
                                {"max_vertices", &max_vertices},
                                {"extra_time_s", &plan.extra_time_s},
                                {"dac_correction", &dac},
                                {"dac_length_scale_m", &plan.dac_length_scale_m},
                                {"dac_time_scale_s", &plan.dac_time_scale_s}};
        bool known = false;
        for (const Field& field : fields) {
            if (std::strcmp(key, field.key) == 0) {
                *field.target = value;
                known = true;
            }
        }
        if (!known) return ParseError{line_number, "unknown key"};
        if (climb_levels < 1 || climb_levels > 16 || dive_levels < 1 || dive_levels > 16 || stencil < 1 || stencil > 5 ||
            max_waypoints < 1 || max_waypoints > 64 || max_vertices < 16 || max_vertices > 4.0e6) {
            return ParseError{line_number, "value out of range"};
        }
        plan.dive.climb_to_levels = static_cast<std::uint8_t>(climb_levels);
        plan.dive.dive_to_levels = static_cast<std::uint8_t>(dive_levels);
        plan.stencil_radius = static_cast<int>(stencil);
        plan.max_waypoints = static_cast<int>(max_waypoints);
        plan.max_vertices = static_cast<std::uint32_t>(max_vertices);
        plan.dac_correction = dac != 0.0;
    }
    if (!have_format) return ParseError{line_number, "empty file (no format line)"};
    if (plan.target_count == 0) return ParseError{line_number, "no target lines"};
    if (!(plan.speed_m_s > 0.0) || !(plan.lattice_spacing_m > 0.0)) return ParseError{line_number, "speed and spacing must be positive"};
    return ParseError{};
}

ParseError parse_surfacing_state(const char* text, std::size_t size, SurfacingState& state) {
    state = SurfacingState{};
    bool seen[5] = {false, false, false, false, false};
    const char* keys[5] = {"time_utc_s", "lat_deg", "lon_deg", "m_water_vx", "m_water_vy"};
    double* values[5] = {&state.time_utc_s, &state.lat_deg, &state.lon_deg, &state.water_vx_m_s, &state.water_vy_m_s};
    std::size_t pos = 0, line_number = 0;
    while (pos < size) {
        const Line line = next_line(text, size, pos);
        ++line_number;
        if (line.count == 0) continue;
        double value = 0.0;
        if (line.too_long || line.count != 2 || !number(line.words[1], value)) {
            return ParseError{line_number, "expected 'key number'"};
        }
        bool known = false;
        for (int k = 0; k < 5; ++k) {
            if (std::strcmp(line.words[0], keys[k]) == 0) {
                if (seen[k]) return ParseError{line_number, "key given twice"};
                *values[k] = value;
                seen[k] = known = true;
            }
        }
        if (!known) return ParseError{line_number, "unknown key"};
    }
    for (int k = 0; k < 5; ++k) {
        if (!seen[k]) return ParseError{line_number, "missing one of time_utc_s, lat_deg, lon_deg, m_water_vx, m_water_vy"};
    }
    if (std::fabs(state.lat_deg) > 90.0 || std::fabs(state.water_vx_m_s) > 5.0 || std::fabs(state.water_vy_m_s) > 5.0) {
        return ParseError{line_number, "latitude or depth-averaged current out of range"};
    }
    return ParseError{};
}

}  // namespace glidepath
