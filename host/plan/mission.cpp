#include "plan/mission.hpp"

#include "plan/pilot_goto_list.hpp"

#include "replan/replan_inputs.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/utc_time.hpp"
#include "common/command_line_values.hpp"
#include "common/input_error.hpp"
#include "plan/toml_table_reader.hpp"
#include "replan/replan_inputs.hpp"

namespace glidepath {

namespace {

// Where a closed polygon's edges cross or touch, other than neighbours at
// their shared corner ("edges 1 and 3"), in latitude/longitude; none: nullopt.
std::optional<std::string> self_intersection(const std::vector<GeoPosition>& p) {
    const std::size_t n = p.size();
    const auto cross = [](const GeoPosition& o, const GeoPosition& a, const GeoPosition& b) {
        return (a.lon_deg - o.lon_deg) * (b.lat_deg - o.lat_deg) - (a.lat_deg - o.lat_deg) * (b.lon_deg - o.lon_deg);
    };
    const auto on_segment = [](const GeoPosition& a, const GeoPosition& b, const GeoPosition& q) {
        return std::fmin(a.lon_deg, b.lon_deg) <= q.lon_deg && q.lon_deg <= std::fmax(a.lon_deg, b.lon_deg) &&
               std::fmin(a.lat_deg, b.lat_deg) <= q.lat_deg && q.lat_deg <= std::fmax(a.lat_deg, b.lat_deg);
    };
    const auto sign = [](double v) { return (v > 0.0) - (v < 0.0); };
    for (std::size_t i = 0; i < n; ++i) {
        const GeoPosition &a = p[i], &b = p[(i + 1) % n];
        if (a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg) {
            return "points " + std::to_string(i + 1) + " and " + std::to_string((i + 1) % n + 1) + " are the same";
        }
        for (std::size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a corner
            const GeoPosition &c = p[j], &d = p[(j + 1) % n];
            const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b)), d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
            const bool proper = d1 * d2 < 0 && d3 * d4 < 0;
            const bool touching = (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
                                  (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
            if (proper || touching) {
                return "edges " + std::to_string(i + 1) + " (points " + std::to_string(i + 1) + "-" +
                       std::to_string((i + 1) % n + 1) + ") and " + std::to_string(j + 1) + " (points " +
                       std::to_string(j + 1) + "-" + std::to_string((j + 1) % n + 1) + ")";
            }
        }
    }
    return std::nullopt;
}

// [glider]: speed, vertical speed, surfacing, current correction.
void read_glider(const toml::table& root, const std::string& path, Mission& m) {
    const TableReader glider(subtable(root, "glider", path), path, "glider.");
    glider.only({"speed_m_s", "vertical_speed_m_s", "surface_interval_h", "surface_time_min", "current_correction",
                 "dr_speed_error_fraction", "compass_bias_deg", "surface_drift_in_dac_fraction"});
    glider.number("speed_m_s", m.speed_m_s);
    glider.number("vertical_speed_m_s", m.vertical_speed_m_s);
    glider.number("surface_interval_h", m.surface_interval_h);
    glider.number("surface_time_min", m.surface_time_min);
    if (!(m.vertical_speed_m_s > 0.0 && m.vertical_speed_m_s <= 1.0)) {
        throw InputError(glider.name("vertical_speed_m_s") + " must be above 0 and at most 1 m/s");
    }
    if (!(m.surface_interval_h > 0.0 && m.surface_interval_h <= 48.0)) {
        throw InputError(glider.name("surface_interval_h") + " must be above 0 and at most 48 hours");
    }
    if (!(m.surface_time_min >= 0.0 && m.surface_time_min <= 240.0)) {
        throw InputError(glider.name("surface_time_min") + " must be between 0 and 240 minutes");
    }
    EstimateErrors& e = m.estimate_errors;
    const EstimateErrors before = e;
    glider.number("dr_speed_error_fraction", e.dr_speed_error_fraction);
    glider.number("compass_bias_deg", e.compass_bias_deg);
    glider.number("surface_drift_in_dac_fraction", e.surface_drift_in_dac_fraction);
    if (!(e.dr_speed_error_fraction >= 0.0 && e.dr_speed_error_fraction <= 0.5)) {
        throw InputError(glider.name("dr_speed_error_fraction") + " must be between 0 and 0.5");
    }
    if (!(e.compass_bias_deg >= 0.0 && e.compass_bias_deg <= 30.0)) {
        throw InputError(glider.name("compass_bias_deg") + " must be between 0 and 30 degrees");
    }
    if (!(e.surface_drift_in_dac_fraction >= 0.0 && e.surface_drift_in_dac_fraction <= 1.0)) {
        throw InputError(glider.name("surface_drift_in_dac_fraction") + " must be between 0 and 1");
    }
    if (e.dr_speed_error_fraction != before.dr_speed_error_fraction || e.compass_bias_deg != before.compass_bias_deg ||
        e.surface_drift_in_dac_fraction != before.surface_drift_in_dac_fraction) {
        m.estimate_errors_source = path;
    }
    if (auto correction = glider.text("current_correction")) {
        if (*correction == "auto") m.current_correction = CurrentCorrection::automatic;
        else if (*correction == "on") m.current_correction = CurrentCorrection::on;
        else if (*correction == "off") m.current_correction = CurrentCorrection::off;
        else throw InputError(glider.name("current_correction") + " must be \"auto\", \"on\" or \"off\"");
    }
}

// [dive]: the dive profile set and its margins.
void read_dive(const toml::table& root, const std::string& path, Mission& m) {
    const TableReader dive(subtable(root, "dive", path), path, "dive.");
    dive.only({"min_depth_m", "max_depth_m", "max_climb_to_m", "min_amplitude_m", "climb_to_levels", "dive_to_levels",
               "altitude_margin_m", "choice", "deep_margin", "min_dive_depth_m"});
    dive.number("min_depth_m", m.dive.min_depth_m);
    dive.number("max_depth_m", m.dive.max_depth_m);
    dive.number("max_climb_to_m", m.dive.max_climb_to_m);
    dive.number("min_amplitude_m", m.dive.min_amplitude_m);
    int climb_levels = m.dive.climb_to_levels, dive_levels = m.dive.dive_to_levels;
    dive.integer("climb_to_levels", climb_levels, 1, 16);
    dive.integer("dive_to_levels", dive_levels, 1, 16);
    m.dive.climb_to_levels = static_cast<std::uint8_t>(climb_levels);
    m.dive.dive_to_levels = static_cast<std::uint8_t>(dive_levels);
    dive.number("altitude_margin_m", m.altitude_margin_m);
    dive.number("deep_margin", m.deep_margin_fraction);
    dive.number("min_dive_depth_m", m.min_dive_depth_m);
    if (auto choice = dive.text("choice")) {
        if (*choice == "fastest") m.profile_choice = ProfileChoice::fastest;
        else if (*choice == "deepest") m.profile_choice = ProfileChoice::deepest_within_margin;
        else throw InputError(dive.name("choice") + " must be \"fastest\" or \"deepest\"");
    }
}

// [graph] and [interpolation]: the search and the current model.
void read_graph_and_interpolation(const toml::table& root, const std::string& path, Mission& m) {
    const TableReader graph(subtable(root, "graph", path), path, "graph.");
    graph.only({"spacing_m", "stencil_radius", "algorithm", "max_compute_s", "search_weight"});
    graph.optional_number("spacing_m", m.lattice_spacing_m);
    if (graph.get("stencil_radius")) {
        int radius = 0;
        graph.integer("stencil_radius", radius, 1, 5);
        m.stencil_radius = radius;
    }
    graph.number("max_compute_s", m.max_compute_s);
    graph.optional_number("search_weight", m.search_weight);
    if (m.search_weight && !(*m.search_weight >= 1.0 && *m.search_weight <= kMaxSearchWeight)) {
        throw InputError(graph.name("search_weight") + " must be between 1 and " + std::to_string(static_cast<int>(kMaxSearchWeight)) +
                         " (1: the lattice's best path)");
    }
    if (auto algorithm = graph.text("algorithm")) {
        if (*algorithm == "astar") m.algorithm = SearchAlgorithm::astar;
        else if (*algorithm == "dijkstra") m.algorithm = SearchAlgorithm::dijkstra;
        else throw InputError(graph.name("algorithm") + " must be \"astar\" or \"dijkstra\"");
    }

    const TableReader interpolation(subtable(root, "interpolation", path), path, "interpolation.");
    interpolation.only({"horizontal", "depth", "time"});
    if (auto h = interpolation.text("horizontal")) m.horizontal = parse_resample_method(*h, interpolation.name("horizontal"));
    if (auto d = interpolation.text("depth")) m.depth_method = parse_axis_method(*d, interpolation.name("depth"));
    if (auto t = interpolation.text("time")) m.time_method = parse_axis_method(*t, interpolation.name("time"));
}

// [region] and [[restricted_areas]].
void read_region_and_areas(const toml::table& root, const std::string& path, Mission& m) {
    const TableReader region(subtable(root, "region", path), path, "region.");
    region.only({"south", "west", "north", "east", "margin_km"});
    region.number("margin_km", m.region_margin_km);
    if (region.get("south") || region.get("west") || region.get("north") || region.get("east")) {
        GeoBox box;
        for (const char* key : {"south", "west", "north", "east"}) {
            if (!region.get(key)) throw InputError(region.name(key) + " is missing (give all of south, west, north, east)");
        }
        region.number("south", box.south_deg);
        region.number("west", box.west_deg);
        region.number("north", box.north_deg);
        region.number("east", box.east_deg);
        if (box.south_deg >= box.north_deg) throw InputError(region.name("south") + " must be south of north");
        m.region = box;
    }

    if (const toml::node* areas = root.get("restricted_areas")) {
        const toml::array* list = areas->as_array();
        if (!list) throw InputError(path + ": 'restricted_areas' must be an array of tables ([[restricted_areas]])");
        for (std::size_t k = 0; k < list->size(); ++k) {
            const toml::table* table = list->get(k)->as_table();
            const std::string where = "restricted_areas[" + std::to_string(k) + "].";
            if (!table) throw InputError(path + ": '" + where + "' must be a table");
            const TableReader area(*table, path, where);
            area.only({"name", "polygon"});
            NamedPolygon polygon;
            polygon.name = area.text("name").value_or("area " + std::to_string(k + 1));
            const toml::node* vertices = area.get("polygon");
            const toml::array* array = vertices ? vertices->as_array() : nullptr;
            if (!array || array->size() < 3) {
                throw InputError(area.name("polygon") + " must be a list of at least 3 [latitude, longitude] points");
            }
            for (std::size_t v = 0; v < array->size(); ++v) {
                const toml::array* point = array->get(v)->as_array();
                const std::string what = area.name("polygon") + " point " + std::to_string(v + 1);
                if (!point || point->size() != 2) throw InputError(what + " must be [latitude, longitude]");
                polygon.vertices.push_back(TableReader::to_position(*point, what));
            }
            // An explicitly closed ring (last point = first) is the same polygon.
            const GeoPosition &first = polygon.vertices.front(), &last = polygon.vertices.back();
            if (polygon.vertices.size() > 3 && first.lat_deg == last.lat_deg && first.lon_deg == last.lon_deg) {
                polygon.vertices.pop_back();
            }
            if (const std::optional<std::string> crossing = self_intersection(polygon.vertices)) {
                throw InputError(area.name("polygon") + " ('" + polygon.name + "') crosses itself: " + *crossing);
            }
            m.restricted_areas.push_back(std::move(polygon));
        }
    }
}

// [output] and [tiles]: goto lists and netCDF conversion.
void read_output_and_tiles(const toml::table& root, const std::string& path, Mission& m) {
    const TableReader output(subtable(root, "output", path), path, "output.");
    output.only({"waypoint_radius_m", "subordinate_target_spacing_km", "max_waypoints_per_list",
                 "extra_time_for_fewer_waypoints_s"});
    output.number("waypoint_radius_m", m.waypoint_radius_m);
    output.number("subordinate_target_spacing_km", m.subordinate_target_spacing_km);
    output.integer("max_waypoints_per_list", m.max_waypoints_per_list, 1, 64);
    output.number("extra_time_for_fewer_waypoints_s", m.extra_time_for_fewer_waypoints_s);

    const TableReader tiles(subtable(root, "tiles", path), path, "tiles.");
    tiles.only({"spacing_m", "depth_max_m", "onboard_max_bytes"});
    tiles.number("spacing_m", m.tile_spacing_m);
    tiles.number("depth_max_m", m.tile_depth_max_m);
    tiles.integer("onboard_max_bytes", m.onboard_tile_max_bytes, 1024, 1 << 30);
}

// TOML text parsed, a syntax error as FILE:LINE:COLUMN: what.
toml::table parse_toml(const std::string& text, const std::string& path) {
    try {
        return toml::parse(text, path);
    } catch (const toml::parse_error& error) {
        std::ostringstream message;
        message << path << ":" << error.source().begin.line << ":" << error.source().begin.column << ": "
                << error.description();
        throw InputError(message.str());
    }
}

}  // namespace

GeoPosition parse_position(const std::string& text, const std::string& option) {
    const std::vector<double> v = parse_number_list(text, 2, option + " (LAT,LON)");
    if (std::fabs(v[0]) > 90.0) throw InputError(option + ": latitude " + std::to_string(v[0]) + " beyond 90 degrees");
    return GeoPosition{v[0], v[1]};
}

Mission read_mission_file(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot open the mission file");
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) throw InputError(path + ": cannot read the mission file");
    return parse_mission_text(text.str(), path);
}

Mission parse_mission_text(const std::string& text, const std::string& path) {
    const toml::table root = parse_toml(text, path);
    Mission m;
    const TableReader top(root, path, "");
    top.only({"mission", "glider", "dive", "graph", "interpolation", "region", "restricted_areas", "coastline", "output", "tiles"});

    const TableReader mission(subtable(root, "mission", path), path, "mission.");
    mission.only({"start", "goal", "depart"});
    m.start = mission.position("start");
    m.goal = mission.position("goal");
    if (auto depart = mission.text("depart")) m.depart_utc_s = parse_iso8601_utc(*depart, mission.name("depart"));

    read_glider(root, path, m);
    read_dive(root, path, m);
    read_graph_and_interpolation(root, path, m);
    read_region_and_areas(root, path, m);
    const TableReader coastline(subtable(root, "coastline", path), path, "coastline.");
    coastline.only({"source", "clearance_m"});
    if (auto source = coastline.text("source")) {
        if (source->empty()) throw InputError(coastline.name("source") + " is empty (give \"auto\", f, h, i, l, c, \"none\" or a file)");
        m.coastline_source = *source;
    }
    coastline.number("clearance_m", m.coastline_clearance_m);
    if (!(m.coastline_clearance_m >= 0.0 && m.coastline_clearance_m <= 50000.0)) {
        throw InputError(coastline.name("clearance_m") + " must be between 0 and 50000 m");
    }
    read_output_and_tiles(root, path, m);
    return m;
}

GliderFix last_glider_fix(const std::string& folder) {
    const std::string path = folder + "/state.txt";
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot open the glider's surfacing state (write it with glidepath glider FILES --out " + folder + ")");
    std::ostringstream text;
    text << file.rdbuf();
    const std::string content = text.str();
    SurfacingState state;
    const ParseError error = parse_surfacing_state(content.data(), content.size(), state);
    if (!error.ok()) throw InputError(path + " line " + std::to_string(error.line) + ": " + error.what);
    return GliderFix{state.time_utc_s, state.lat_deg, state.lon_deg};
}

void apply_glider_file(const std::string& path, Mission& m) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot open the glider file");
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) throw InputError(path + ": cannot read the glider file");
    const toml::table root = parse_toml(text.str(), path);
    const TableReader top(root, path, "");
    top.only({"glider"});
    if (!root.contains("glider")) throw InputError(path + ": a glider file holds a [glider] table; this one has none");
    read_glider(root, path, m);
    const auto* glider = root["glider"].as_table();
    if (glider != nullptr && glider->contains("speed_m_s")) m.speed_source = "the glider file " + path;
}

void take_targets_from_goto_list(const std::string& path, Mission& m) {
    const PilotGotoList list = read_pilot_goto_list(path);
    m.goal = list.waypoints.back();
    m.via.assign(list.waypoints.begin(), list.waypoints.end() - 1);
    m.targets_notes.push_back("targets: the " + std::to_string(list.waypoints.size()) + " waypoints of " + path +
                              " in order, the last the goal");
    if (const auto note = traverse_note(list)) m.targets_notes.push_back(*note);
}

ForecastArea forecast_area(const Mission& mission) {
    ForecastArea area;
    area.region = mission.region;
    if (!area.region && !mission.via.empty() && mission.start && mission.goal) {
        // Every target inside, with the margin (as load_forecast grows a start-goal box).
        GeoBox box{mission.start->lat_deg, mission.start->lon_deg, mission.start->lat_deg, mission.start->lon_deg};
        std::vector<GeoPosition> points = mission.via;
        points.push_back(*mission.goal);
        for (const GeoPosition& p : points) {
            box = GeoBox{std::min(box.south_deg, p.lat_deg), std::min(box.west_deg, p.lon_deg), std::max(box.north_deg, p.lat_deg),
                         std::max(box.east_deg, p.lon_deg)};
        }
        const double lat_margin = mission.region_margin_km / 111.2;
        const double lon_margin = mission.region_margin_km / (111.2 * std::cos(box.centre_lat_deg() * M_PI / 180.0));
        area.region = GeoBox{box.south_deg - lat_margin, box.west_deg - lon_margin, box.north_deg + lat_margin, box.east_deg + lon_margin};
    }
    area.start = mission.start;
    area.goal = mission.goal;
    area.margin_km = mission.region_margin_km;
    area.tile_spacing_m = mission.tile_spacing_m;
    area.depth_max_m = mission.tile_depth_max_m;
    return area;
}

}  // namespace glidepath
