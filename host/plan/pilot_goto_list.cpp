#include "plan/pilot_goto_list.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"

namespace glidepath {

namespace {

// The number after `name(unit)` on a b_arg line, if the line sets it.
std::optional<double> b_arg(const std::string& line, const std::string& name) {
    const std::size_t at = line.find("b_arg:");
    if (at == std::string::npos) return std::nullopt;
    std::istringstream words(line.substr(at + 6));
    std::string key, value;
    if (!(words >> key >> value) || key.compare(0, name.size() + 1, name + "(") != 0) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

double parse_gliderdos_coordinate(const std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
        throw InputError("'" + text + "' is not a GliderDOS coordinate (DDMM.MMMM)");
    }
    const double magnitude = std::fabs(value);
    const double whole = std::floor(magnitude / 100.0);
    if (magnitude - 100.0 * whole >= 60.0) throw InputError("'" + text + "' is not a GliderDOS coordinate: minutes of 60 or more");
    const double degrees = whole + (magnitude - 100.0 * whole) / 60.0;
    return value < 0 ? -degrees : degrees;
}

PilotGotoList read_pilot_goto_list(const std::string& path) {
    std::ifstream stream(path);
    if (!stream) throw InputError(path + ": cannot open the goto list");
    PilotGotoList list;
    list.path = path;
    bool in_waypoints = false, saw_block = false, saw_behaviour = false;
    std::size_t line_number = 0;
    for (std::string raw; std::getline(stream, raw);) {
        ++line_number;
        if (!raw.empty() && raw.back() == '\r') raw.pop_back();
        if (raw.find("behavior_name=goto_list") != std::string::npos) saw_behaviour = true;
        const std::size_t hash = raw.find('#');
        const std::string line = hash == std::string::npos ? raw : raw.substr(0, hash);
        const std::string where = path + " line " + std::to_string(line_number);
        if (line.find("<start:waypoints>") != std::string::npos) {
            in_waypoints = saw_block = true;
            continue;
        }
        if (line.find("<end:waypoints>") != std::string::npos) {
            in_waypoints = false;
            continue;
        }
        if (!in_waypoints) {
            if (const auto v = b_arg(line, "num_waypoints")) list.num_waypoints = std::lround(*v);
            else if (line.find("num_waypoints(") != std::string::npos) throw InputError(where + ": num_waypoints has no number");
            if (const auto v = b_arg(line, "num_legs_to_run")) list.num_legs_to_run = std::lround(*v);
            if (const auto v = b_arg(line, "initial_wpt")) list.initial_wpt = std::lround(*v);
            if (const auto v = b_arg(line, "list_when_wpt_dist")) list.list_when_wpt_dist_m = *v;
            continue;
        }
        std::istringstream fields(line);
        std::string lon, lat, extra;
        if (!(fields >> lon)) {
            // A whole-line comment in the block: was it a waypoint line?
            std::istringstream commented(hash == std::string::npos ? "" : raw.substr(hash + 1));
            std::string a, b;
            char* end = nullptr;
            if (commented >> a >> b && (std::strtod(a.c_str(), &end), end != a.c_str() && *end == '\0')) ++list.commented_waypoints;
            continue;
        }
        if (!(fields >> lat) || (fields >> extra)) throw InputError(where + ": a waypoint line is LON LAT (GliderDOS DDMM.MMMM), got '" + line + "'");
        try {
            list.waypoints.push_back(GeoPosition{parse_gliderdos_coordinate(lat), parse_gliderdos_coordinate(lon)});
        } catch (const InputError& error) {
            throw InputError(where + ": " + error.what());
        }
        if (std::fabs(list.waypoints.back().lat_deg) > 90.0) throw InputError(where + ": latitude " + lat + " beyond 90 degrees");
    }
    if (!saw_behaviour) throw InputError(path + ": not a goto list (no behavior_name=goto_list)");
    if (!saw_block) throw InputError(path + ": no <start:waypoints> ... <end:waypoints> block");
    if (list.waypoints.empty()) throw InputError(path + ": no waypoint lines in its waypoints block");
    if (list.num_waypoints < 0) throw InputError(path + ": no b_arg: num_waypoints(nodim)");
    if (list.num_waypoints != static_cast<long>(list.waypoints.size())) {
        std::string message = path + ": num_waypoints " + std::to_string(list.num_waypoints) + " does not match the " +
                              std::to_string(list.waypoints.size()) + " waypoint lines";
        if (list.commented_waypoints > 0) {
            message += " (" + std::to_string(list.commented_waypoints) +
                       " more commented out): GliderDOS wants them equal (../shared/glider-facts.md), and whether it "
                       "counts commented lines is not established, so the list is not guessed at; set num_waypoints " +
                       std::to_string(list.waypoints.size()) + " or uncomment the lines";
        }
        throw InputError(message);
    }
    return list;
}

std::optional<std::string> traverse_note(const PilotGotoList& list) {
    std::string note;
    if (list.num_legs_to_run == -1 || list.num_legs_to_run > 1) {
        note = "num_legs_to_run " + std::to_string(list.num_legs_to_run) + (list.num_legs_to_run == -1 ? " (loop forever)" : "");
    }
    if (list.initial_wpt != 0) {
        if (!note.empty()) note += " and ";
        note += "initial_wpt " + std::to_string(list.initial_wpt) +
                (list.initial_wpt == -2 ? " (the closest)" : list.initial_wpt == -1 ? " (one after the last achieved)" : "");
    }
    if (note.empty()) return std::nullopt;
    return list.path + ": " + note + " read as one traverse from its first point to its last, the mission's targets in order";
}

}  // namespace glidepath
