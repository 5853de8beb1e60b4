#include "replan/replan_inputs.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "base/text_buffer.hpp"
#include "base/text_lines.hpp"

namespace glidepath {

namespace {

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
    {"commanded_waypoints", [](const MissionPlanFile& p) { return p.commanded_waypoints ? 1.0 : 0.0; }, [](MissionPlanFile& p, double v) { p.commanded_waypoints = v != 0.0; }, 0, 1, true},
    {"held_response", [](const MissionPlanFile& p) { return static_cast<double>(p.held_response); }, [](MissionPlanFile& p, double v) { p.held_response = static_cast<int>(v); }, 0, 2, true},
    {"forecast_hold_s", [](const MissionPlanFile& p) { return p.forecast_hold_s; }, [](MissionPlanFile& p, double v) { p.forecast_hold_s = v; }, 0.0, 365 * 86400.0, false},
    {"region_margin_m", [](const MissionPlanFile& p) { return p.region_margin_m; }, [](MissionPlanFile& p, double v) { p.region_margin_m = v; }, -kAny, kAny, false},
    {"max_compute_s", [](const MissionPlanFile& p) { return p.max_compute_s; }, [](MissionPlanFile& p, double v) { p.max_compute_s = v; }, -kAny, kAny, false},
    {"max_replan_expansions", [](const MissionPlanFile& p) { return static_cast<double>(p.max_replan_expansions); }, [](MissionPlanFile& p, double v) { p.max_replan_expansions = static_cast<std::uint32_t>(v); }, 0, 4.0e9, true},
    {"max_vertices", [](const MissionPlanFile& p) { return static_cast<double>(p.max_vertices); }, [](MissionPlanFile& p, double v) { p.max_vertices = static_cast<std::uint32_t>(v); }, 16, 4.0e6, true},
    {"extra_time_s", [](const MissionPlanFile& p) { return p.extra_time_s; }, [](MissionPlanFile& p, double v) { p.extra_time_s = v; }, -kAny, kAny, false},
    {"dac_correction", [](const MissionPlanFile& p) { return p.dac_correction ? 1.0 : 0.0; }, [](MissionPlanFile& p, double v) { p.dac_correction = v != 0.0; }, -kAny, kAny, false},
    {"dac_length_scale_m", [](const MissionPlanFile& p) { return p.dac_length_scale_m; }, [](MissionPlanFile& p, double v) { p.dac_length_scale_m = v; }, -kAny, kAny, false},
    {"dac_time_scale_s", [](const MissionPlanFile& p) { return p.dac_time_scale_s; }, [](MissionPlanFile& p, double v) { p.dac_time_scale_s = v; }, -kAny, kAny, false},
    {"dac_history_dives", [](const MissionPlanFile& p) { return static_cast<double>(p.dac_history_dives); }, [](MissionPlanFile& p, double v) { p.dac_history_dives = static_cast<int>(v); }, 1, 64, true},
    {"dac_memory_s", [](const MissionPlanFile& p) { return p.dac_memory_s; }, [](MissionPlanFile& p, double v) { p.dac_memory_s = v; }, 600.0, 365 * 86400.0, false},
    {"dac_noise_m_s", [](const MissionPlanFile& p) { return p.dac_noise_m_s; }, [](MissionPlanFile& p, double v) { p.dac_noise_m_s = v; }, 0.001, 1.0, false},
    {"dac_field", [](const MissionPlanFile& p) { return p.dac_field ? 1.0 : 0.0; }, [](MissionPlanFile& p, double v) { p.dac_field = v != 0.0; }, 0, 1, true},
    {"dac_field_length_m", [](const MissionPlanFile& p) { return p.dac_field_length_m; }, [](MissionPlanFile& p, double v) { p.dac_field_length_m = v; }, 100.0, 1.0e6, false},
    {"dac_field_time_s", [](const MissionPlanFile& p) { return p.dac_field_time_s; }, [](MissionPlanFile& p, double v) { p.dac_field_time_s = v; }, 600.0, 365 * 86400.0, false},
    {"dac_field_signal_m_s", [](const MissionPlanFile& p) { return p.dac_field_signal_m_s; }, [](MissionPlanFile& p, double v) { p.dac_field_signal_m_s = v; }, 0.001, 2.0, false},
    {"dac_gate", [](const MissionPlanFile& p) { return p.dac_gate; }, [](MissionPlanFile& p, double v) { p.dac_gate = v; }, 1.0, 1000.0, false},
    {"dac_tide_sigma_m_s", [](const MissionPlanFile& p) { return p.dac_tide_sigma_m_s; }, [](MissionPlanFile& p, double v) { p.dac_tide_sigma_m_s = v; }, 0.001, 2.0, false},
    {"dr_speed_error_fraction", [](const MissionPlanFile& p) { return p.estimate_errors.dr_speed_error_fraction; }, [](MissionPlanFile& p, double v) { p.estimate_errors.dr_speed_error_fraction = v; }, 0.0, 0.5, false},
    {"compass_bias_deg", [](const MissionPlanFile& p) { return p.estimate_errors.compass_bias_deg; }, [](MissionPlanFile& p, double v) { p.estimate_errors.compass_bias_deg = v; }, 0.0, 45.0, false},
    {"surface_drift_in_dac_fraction", [](const MissionPlanFile& p) { return p.estimate_errors.surface_drift_in_dac_fraction; }, [](MissionPlanFile& p, double v) { p.estimate_errors.surface_drift_in_dac_fraction = v; }, 0.0, 1.0, false},
    {"coastline_clearance_m", [](const MissionPlanFile& p) { return p.coastline_clearance_m; }, [](MissionPlanFile& p, double v) { p.coastline_clearance_m = v; }, 0.0, 100000.0, false},
    {"coastline_tolerance_m", [](const MissionPlanFile& p) { return p.coastline_tolerance_m; }, [](MissionPlanFile& p, double v) { p.coastline_tolerance_m = v; }, 0.0, 10000.0, false},
};

constexpr std::uint32_t kCoastlinePairsPerLine = 5;

// Each line of `lines` as a `start_key` line, then its points as
// `point_key` lines of up to kCoastlinePairsPerLine LAT LON pairs.
void append_polylines(const GeoPolylines& lines, const char* start_key, const char* point_key, const char* pair_format,
                      TextBuffer& text) {
    for (std::size_t line = 0; line < lines.line_count; ++line) {
        text.append("%s\n", start_key);
        const std::uint32_t end = lines.line_starts[line + 1];
        for (std::uint32_t k = lines.line_starts[line]; k < end; k += kCoastlinePairsPerLine) {
            text.append("%s", point_key);
            for (std::uint32_t i = k; i < end && i < k + kCoastlinePairsPerLine; ++i) {
                text.append(pair_format, lines.points[i].lat_deg, lines.points[i].lon_deg);
            }
            text.append("\n");
        }
    }
}

// Starts a new line in `store` (when given); false if it holds no more.
bool start_polyline(GeoPolylines* store) {
    if (store == nullptr) return true;
    if (store->line_count == store->line_capacity) return false;
    store->line_starts[store->line_count + 1] = static_cast<std::uint32_t>(store->point_count);
    ++store->line_count;
    return true;
}

// The LAT LON pairs of `line` (after its key) onto the last line of `store`;
// `count` counts them whether stored or not.
ParseError add_pairs(const TextLine& line, std::size_t line_number, GeoPolylines* store, std::size_t& count, const char* name,
                     const char* full) {
    if (line.count < 3 || line.count % 2 == 0) return ParseError{line_number, name};
    for (int w = 1; w + 1 < line.count; w += 2) {
        GeoPoint p;
        if (!decimal_number(line.words[w], p.lat_deg) || !decimal_number(line.words[w + 1], p.lon_deg) ||
            std::fabs(p.lat_deg) > 90.0 || std::fabs(p.lon_deg) > 360.0) {
            return ParseError{line_number, name};
        }
        if (store != nullptr) {
            if (store->point_count == store->point_capacity) return ParseError{line_number, full};
            store->points[store->point_count++] = p;
            store->line_starts[store->line_count] = static_cast<std::uint32_t>(store->point_count);
        }
        ++count;
    }
    return ParseError{};
}

// A restricted_area or restricted line into `plan` (and `areas`).
ParseError parse_restricted_line(const TextLine& line, std::size_t line_number, MissionPlanFile& plan, GeoPolylines* areas) {
    if (std::strcmp(line.words[0], "restricted_area") == 0) {
        if (line.count != 1) return ParseError{line_number, "restricted_area takes no values"};
        if (!start_polyline(areas)) return ParseError{line_number, "more restricted areas than the replanner holds"};
        ++plan.restricted_areas;
        return ParseError{};
    }
    if (plan.restricted_areas == 0) return ParseError{line_number, "restricted points before any restricted_area"};
    return add_pairs(line, line_number, areas, plan.restricted_points, "restricted needs LAT LON pairs (numbers, |LAT| <= 90)",
                     "more restricted-area points than the replanner holds");
}

// One coastline_source, coastline_line or coastline line into `plan` (and `coast`).
ParseError parse_coastline_line(const TextLine& line, std::size_t line_number, MissionPlanFile& plan, GeoPolylines* coast) {
    const char* key = line.words[0];
    if (std::strcmp(key, "coastline_source") == 0) {
        if (line.count != 2) return ParseError{line_number, "coastline_source needs one word"};
        std::memcpy(plan.coastline_source, line.words[1], sizeof plan.coastline_source);
        return ParseError{};
    }
    if (std::strcmp(key, "coastline_line") == 0) {
        if (line.count != 1) return ParseError{line_number, "coastline_line takes no values"};
        if (!start_polyline(coast)) return ParseError{line_number, "more coastline lines than the replanner holds"};
        ++plan.coastline_lines;
        return ParseError{};
    }
    if (plan.coastline_lines == 0) return ParseError{line_number, "coastline points before any coastline_line"};
    return add_pairs(line, line_number, coast, plan.coastline_points, "coastline needs LAT LON pairs (numbers, |LAT| <= 90)",
                     "more coastline points than the replanner holds");
}

}  // namespace

std::size_t format_mission_plan(const MissionPlanFile& plan, char* out, std::size_t capacity, const GeoPolylines* coast,
                                const GeoPolylines* areas) {
    TextBuffer text(out, capacity);
    text.append("format glidepath-mission-plan-1\n# written by glidepath plan; keys documented in onboard/replan/replan_inputs.hpp\n");
    for (const PlanKey& key : kPlanKeys) text.append("%s %.10g\n", key.name, key.get(plan));
    for (std::size_t k = 0; k < plan.target_count; ++k) {
        const MissionTarget& target = plan.targets[k];
        text.append("target %.6f %.6f %.0f\n", target.lat_deg, target.lon_deg, target.planned_utc_s);
    }
    if (areas != nullptr) append_polylines(*areas, "restricted_area", "restricted", " %.6f %.6f", text);
    if (coast != nullptr && coast->line_count > 0) {
        text.append("coastline_source %s\n", plan.coastline_source[0] != '\0' ? plan.coastline_source : "unnamed");
        append_polylines(*coast, "coastline_line", "coastline", " %.5f %.5f", text);
    }
    return text.overflowed() ? 0 : text.size();
}

ParseError parse_mission_plan(const char* text, std::size_t size, MissionPlanFile& plan, GeoPolylines* coast,
                              GeoPolylines* areas) {
    plan = MissionPlanFile{};
    for (GeoPolylines* store : {coast, areas}) {
        if (store == nullptr) continue;
        store->point_count = store->line_count = 0;
        if (store->line_starts != nullptr) store->line_starts[0] = 0;
    }
    std::size_t pos = 0, line_number = 0;
    bool have_format = false;
    while (pos < size) {
        const TextLine line = next_text_line(text, size, pos);
        ++line_number;
        if (line.count == 0) continue;
        if (line.too_long) return ParseError{line_number, "line has too many or too long words"};
        const char* key = line.words[0];
        if (!have_format) {
            if (!is_format_line(line, "glidepath-mission-plan-1")) {
                return ParseError{line_number, "first line must be 'format glidepath-mission-plan-1'"};
            }
            have_format = true;
            continue;
        }
        if (std::strcmp(key, "target") == 0) {
            MissionTarget target;
            if (line.count != 4 || !decimal_number(line.words[1], target.lat_deg) || !decimal_number(line.words[2], target.lon_deg) ||
                !decimal_number(line.words[3], target.planned_utc_s) || std::fabs(target.lat_deg) > 90.0) {
                return ParseError{line_number, "target needs LAT LON PLANNED_UTC_S (numbers, |LAT| <= 90)"};
            }
            if (plan.target_count == kMaxTargets) return ParseError{line_number, "more than 64 targets"};
            plan.targets[plan.target_count++] = target;
            continue;
        }
        if (std::strncmp(key, "coastline", 9) == 0 && (key[9] == '\0' || std::strcmp(key + 9, "_line") == 0 ||
                                                       std::strcmp(key + 9, "_source") == 0)) {
            const ParseError e = parse_coastline_line(line, line_number, plan, coast);
            if (!e.ok()) return e;
            continue;
        }
        if (std::strcmp(key, "restricted_area") == 0 || std::strcmp(key, "restricted") == 0) {
            const ParseError e = parse_restricted_line(line, line_number, plan, areas);
            if (!e.ok()) return e;
            continue;
        }
        double value = 0.0;
        if (line.count != 2 || !decimal_number(line.words[1], value)) return ParseError{line_number, "expected 'key number'"};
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
    constexpr int kKeys = 12, kRequired = 5;
    bool seen[kKeys] = {};
    const char* keys[kKeys] = {"time_utc_s", "lat_deg", "lon_deg", "m_water_vx", "m_water_vy", "prev_time_utc_s",
                               "prev_lat_deg", "prev_lon_deg", "m_dr_time", "climb_to_m", "dive_to_m", "m_gps_mag_var"};
    double* values[kKeys] = {&state.time_utc_s, &state.lat_deg, &state.lon_deg, &state.water_vx_m_s,
                             &state.water_vy_m_s, &state.previous_time_utc_s, &state.previous_lat_deg,
                             &state.previous_lon_deg, &state.dr_time_s, &state.climb_to_m, &state.dive_to_m,
                             &state.gps_mag_var_rad};
    std::size_t pos = 0, line_number = 0;
    while (pos < size) {
        const TextLine line = next_text_line(text, size, pos);
        ++line_number;
        if (line.count == 0) continue;
        double value = 0.0;
        if (line.too_long || line.count != 2 || !decimal_number(line.words[1], value)) {
            return ParseError{line_number, "expected 'key number'"};
        }
        bool known = false;
        for (int k = 0; k < kKeys; ++k) {
            if (std::strcmp(line.words[0], keys[k]) == 0) {
                if (seen[k]) return ParseError{line_number, "key given twice"};
                *values[k] = value;
                seen[k] = known = true;
            }
        }
        if (!known) return ParseError{line_number, "unknown key"};
    }
    for (int k = 0; k < kRequired; ++k) {
        if (!seen[k]) return ParseError{line_number, "missing one of time_utc_s, lat_deg, lon_deg, m_water_vx, m_water_vy"};
    }
    if (std::fabs(state.lat_deg) > 90.0 || std::fabs(state.water_vx_m_s) > 5.0 || std::fabs(state.water_vy_m_s) > 5.0) {
        return ParseError{line_number, "latitude or depth-averaged current out of range"};
    }
    if (!(std::fabs(state.gps_mag_var_rad) <= 1.0)) return ParseError{line_number, "m_gps_mag_var must be radians, within 1"};
    const int previous = static_cast<int>(seen[5]) + static_cast<int>(seen[6]) + static_cast<int>(seen[7]);
    if (previous != 0 && previous != 3) return ParseError{line_number, "prev_time_utc_s, prev_lat_deg, prev_lon_deg: give all three or none"};
    state.has_previous_fix = previous == 3;
    if (state.has_previous_fix && (std::fabs(state.previous_lat_deg) > 90.0 || !(state.previous_time_utc_s < state.time_utc_s))) {
        return ParseError{line_number, "prev_lat_deg out of range, or prev_time_utc_s not before time_utc_s"};
    }
    state.has_dr_time = seen[8];
    if (state.has_dr_time && !(state.dr_time_s > 0.0 && state.dr_time_s < 30 * 86400.0)) {
        return ParseError{line_number, "m_dr_time must be positive seconds (under 30 days)"};
    }
    if (seen[9] != seen[10]) return ParseError{line_number, "climb_to_m and dive_to_m: give both or neither"};
    state.has_profile = seen[9];
    if (state.has_profile && !(state.climb_to_m >= 0.0 && state.dive_to_m > state.climb_to_m && state.dive_to_m < 12000.0)) {
        return ParseError{line_number, "climb_to_m must be at least 0 and shallower than dive_to_m"};
    }
    return ParseError{};
}

}  // namespace glidepath
