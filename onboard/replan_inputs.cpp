#include "replan_inputs.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "text_buffer.hpp"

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

// Decimal only (digits, sign, point, exponent), as GliderDOS and science-bay
// scripts write numbers: strtod alone would also take hex, inf and nan.
bool number(const char* word, double& out) {
    for (const char* c = word; *c != '\0'; ++c) {
        const bool decimal = (*c >= '0' && *c <= '9') || *c == '-' || *c == '+' || *c == '.' || *c == 'e' || *c == 'E';
        if (!decimal) return false;
    }
    char* end = nullptr;
    const double value = std::strtod(word, &end);
    if (end == word || *end != '\0' || !std::isfinite(value)) return false;
    out = value;
    return true;
}

// One mission plan key: its name, how it reads and writes the struct, and
// the values it accepts. The parser and the writer both go through this
// table, so the file always carries every key the replanner understands.
struct PlanKey {
    const char* name;
    double (*get)(const MissionPlanFile&);
    void (*set)(MissionPlanFile&, double);
    double min, max;
    bool integer;
};

constexpr double kAny = 1e300;

const PlanKey kPlanKeys[] = {
    {"speed_m_s", [](const MissionPlanFile& p) { return p.speed_m_s; }, [](MissionPlanFile& p, double v) { p.speed_m_s = v; }, -kAny, kAny, false},
    {"min_depth_m", [](const MissionPlanFile& p) { return p.dive.min_depth_m; }, [](MissionPlanFile& p, double v) { p.dive.min_depth_m = v; }, -kAny, kAny, false},
    {"max_depth_m", [](const MissionPlanFile& p) { return p.dive.max_depth_m; }, [](MissionPlanFile& p, double v) { p.dive.max_depth_m = v; }, -kAny, kAny, false},
    {"max_climb_to_m", [](const MissionPlanFile& p) { return p.dive.max_climb_to_m; }, [](MissionPlanFile& p, double v) { p.dive.max_climb_to_m = v; }, -kAny, kAny, false},
    {"min_amplitude_m", [](const MissionPlanFile& p) { return p.dive.min_amplitude_m; }, [](MissionPlanFile& p, double v) { p.dive.min_amplitude_m = v; }, -kAny, kAny, false},
    {"climb_to_levels", [](const MissionPlanFile& p) { return static_cast<double>(p.dive.climb_to_levels); }, [](MissionPlanFile& p, double v) { p.dive.climb_to_levels = static_cast<std::uint8_t>(v); }, 1, 16, true},
    {"dive_to_levels", [](const MissionPlanFile& p) { return static_cast<double>(p.dive.dive_to_levels); }, [](MissionPlanFile& p, double v) { p.dive.dive_to_levels = static_cast<std::uint8_t>(v); }, 1, 16, true},
    {"altitude_margin_m", [](const MissionPlanFile& p) { return p.altitude_margin_m; }, [](MissionPlanFile& p, double v) { p.altitude_margin_m = v; }, -kAny, kAny, false},
    {"min_dive_depth_m", [](const MissionPlanFile& p) { return p.min_dive_depth_m; }, [](MissionPlanFile& p, double v) { p.min_dive_depth_m = v; }, -kAny, kAny, false},
    {"lattice_spacing_m", [](const MissionPlanFile& p) { return p.lattice_spacing_m; }, [](MissionPlanFile& p, double v) { p.lattice_spacing_m = v; }, -kAny, kAny, false},
    {"stencil_radius", [](const MissionPlanFile& p) { return static_cast<double>(p.stencil_radius); }, [](MissionPlanFile& p, double v) { p.stencil_radius = static_cast<int>(v); }, 1, 5, true},
    {"onboard_max_stencil_radius", [](const MissionPlanFile& p) { return static_cast<double>(p.onboard_max_stencil_radius); }, [](MissionPlanFile& p, double v) { p.onboard_max_stencil_radius = static_cast<int>(v); }, 1, 5, true},
    {"max_waypoints", [](const MissionPlanFile& p) { return static_cast<double>(p.max_waypoints); }, [](MissionPlanFile& p, double v) { p.max_waypoints = static_cast<int>(v); }, 1, 64, true},
    {"waypoint_radius_m", [](const MissionPlanFile& p) { return p.waypoint_radius_m; }, [](MissionPlanFile& p, double v) { p.waypoint_radius_m = v; }, -kAny, kAny, false},
    {"vertical_speed_m_s", [](const MissionPlanFile& p) { return p.vertical_speed_m_s; }, [](MissionPlanFile& p, double v) { p.vertical_speed_m_s = v; }, 0.01, 1.0, false},
    {"surface_interval_s", [](const MissionPlanFile& p) { return p.surface_interval_s; }, [](MissionPlanFile& p, double v) { p.surface_interval_s = v; }, 60.0, 48 * 3600.0, false},
    {"surface_time_s", [](const MissionPlanFile& p) { return p.surface_time_s; }, [](MissionPlanFile& p, double v) { p.surface_time_s = v; }, 0.0, 4 * 3600.0, false},
    {"current_correction", [](const MissionPlanFile& p) { return p.current_correction ? 1.0 : 0.0; }, [](MissionPlanFile& p, double v) { p.current_correction = v != 0.0; }, 0, 1, true},
    {"target_close_m", [](const MissionPlanFile& p) { return p.target_close_m; }, [](MissionPlanFile& p, double v) { p.target_close_m = v; }, -kAny, kAny, false},
    {"lateness_tolerance_s", [](const MissionPlanFile& p) { return p.lateness_tolerance_s; }, [](MissionPlanFile& p, double v) { p.lateness_tolerance_s = v; }, -kAny, kAny, false},
    {"region_margin_m", [](const MissionPlanFile& p) { return p.region_margin_m; }, [](MissionPlanFile& p, double v) { p.region_margin_m = v; }, -kAny, kAny, false},
    {"max_compute_s", [](const MissionPlanFile& p) { return p.max_compute_s; }, [](MissionPlanFile& p, double v) { p.max_compute_s = v; }, -kAny, kAny, false},
    {"max_vertices", [](const MissionPlanFile& p) { return static_cast<double>(p.max_vertices); }, [](MissionPlanFile& p, double v) { p.max_vertices = static_cast<std::uint32_t>(v); }, 16, 4.0e6, true},
    {"extra_time_s", [](const MissionPlanFile& p) { return p.extra_time_s; }, [](MissionPlanFile& p, double v) { p.extra_time_s = v; }, -kAny, kAny, false},
    {"dac_correction", [](const MissionPlanFile& p) { return p.dac_correction ? 1.0 : 0.0; }, [](MissionPlanFile& p, double v) { p.dac_correction = v != 0.0; }, -kAny, kAny, false},
    {"dac_length_scale_m", [](const MissionPlanFile& p) { return p.dac_length_scale_m; }, [](MissionPlanFile& p, double v) { p.dac_length_scale_m = v; }, -kAny, kAny, false},
    {"dac_time_scale_s", [](const MissionPlanFile& p) { return p.dac_time_scale_s; }, [](MissionPlanFile& p, double v) { p.dac_time_scale_s = v; }, -kAny, kAny, false},
};

}  // namespace

std::size_t format_mission_plan(const MissionPlanFile& plan, char* out, std::size_t capacity) {
    TextBuffer text(out, capacity);
    text.append("format glidepath-mission-plan-1\n# written by glidepath plan; keys documented in onboard/replan_inputs.hpp\n");
    for (const PlanKey& key : kPlanKeys) text.append("%s %.10g\n", key.name, key.get(plan));
    for (std::size_t k = 0; k < plan.target_count; ++k) {
        const MissionTarget& target = plan.targets[k];
        text.append("target %.6f %.6f %.0f\n", target.lat_deg, target.lon_deg, target.planned_utc_s);
    }
    return text.overflowed() ? 0 : text.size();
}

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
        const PlanKey* found = nullptr;
        for (const PlanKey& k : kPlanKeys) {
            if (std::strcmp(key, k.name) == 0) found = &k;
        }
        if (found == nullptr) return ParseError{line_number, "unknown key"};
        if (!(value >= found->min && value <= found->max) || (found->integer && value != std::floor(value))) {
            return ParseError{line_number, "value out of range"};
        }
        found->set(plan, value);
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
