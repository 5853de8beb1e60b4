#include "base/gliderdos_files.hpp"

#include <cmath>
#include <cstring>

#include "base/text_buffer.hpp"
#include "base/text_lines.hpp"

namespace glidepath {

void format_gliderdos_coordinate(double degrees, char* out, std::size_t capacity) {
    const double magnitude = std::fabs(degrees);
    double whole = std::floor(magnitude), minutes = (magnitude - whole) * 60.0;
    if (std::round(minutes * 10000.0) >= 600000.0) {  // 59.99995' rounds up to the next degree
        whole += 1.0;
        minutes = 0.0;
    }
    TextBuffer text(out, capacity);
    text.append("%s%.0f%07.4f", degrees < 0 ? "-" : "", whole, minutes);
}

double gliderdos_written_degrees(double degrees) {
    const double magnitude = std::fabs(degrees);
    double whole = std::floor(magnitude), minutes = std::round((magnitude - whole) * 60.0 * 10000.0) / 10000.0;
    if (minutes >= 60.0) {
        whole += 1.0;
        minutes = 0.0;
    }
    const double written = whole + minutes / 60.0;
    return degrees < 0 ? -written : written;
}

std::size_t format_goto_list(const GotoWaypoint* waypoints, std::size_t count, double waypoint_radius_m,
                             const char* header_comment, char* out, std::size_t capacity) {
    TextBuffer text(out, capacity);
    text.append("behavior_name=goto_list\n");
    // Each line of the header comment becomes a '#' line.
    const char* line = header_comment != nullptr ? header_comment : "";
    while (*line != '\0') {
        const char* end = line;
        while (*end != '\0' && *end != '\n') ++end;
        text.append("# %.*s\n", static_cast<int>(end - line), line);
        line = *end == '\n' ? end + 1 : end;
    }
    text.append("<start:b_arg>\n"
                "\tb_arg: num_legs_to_run(nodim) -2 # traverse the list once\n"
                "\tb_arg: start_when(enum) 0 # BAW_IMMEDIATELY\n"
                "\tb_arg: list_stop_when(enum) 7 # BAW_WHEN_WPT_DIST\n");
    text.append("\tb_arg: initial_wpt(enum) 0 # first waypoint\n"
                "\tb_arg: list_when_wpt_dist(m) %.0f\n"
                "\tb_arg: end_action(enum) 0 # quit: the behaviour ends; the next list is loaded at a surfacing\n",
                waypoint_radius_m < kMinListWhenWptDistM ? kMinListWhenWptDistM : waypoint_radius_m);
    text.append("\tb_arg: num_waypoints(nodim) %u\n<end:b_arg>\n<start:waypoints>\n", static_cast<unsigned>(count));
    for (std::size_t k = 0; k < count; ++k) {
        char lon[24], lat[24];
        format_gliderdos_coordinate(waypoints[k].position.lon_deg, lon, sizeof lon);
        format_gliderdos_coordinate(waypoints[k].position.lat_deg, lat, sizeof lat);
        if (waypoints[k].comment != nullptr && waypoints[k].comment[0] != '\0') {
            text.append("%s\t%s # %s\n", lon, lat, waypoints[k].comment);
        } else {
            text.append("%s\t%s\n", lon, lat);
        }
    }
    text.append("<end:waypoints>\n");
    return text.overflowed() ? 0 : text.size();
}

std::size_t format_yo(double climb_to_m, double dive_to_m, double altitude_margin_m, const char* comment, char* out,
                      std::size_t capacity) {
    // Masterdata bounds target depths to 3-1000 m.
    const auto clamp = [](double d) { return d < 3.0 ? 3.0 : (d > 1000.0 ? 1000.0 : d); };
    TextBuffer text(out, capacity);
    text.append("behavior_name=yo\n# %s: climb to %.1f m, dive to %.1f m (target depths clamped to 3-1000 m)\n"
                "<start:b_arg>\n"
                "\tb_arg: start_when(enum) 2 # pitch idle\n"
                "\tb_arg: num_half_cycles_to_do(nodim) -1 # until the goto list ends\n"
                "\tb_arg: d_target_depth(m) %.1f\n\tb_arg: d_target_altitude(m) %.1f\n"
                "\tb_arg: d_use_pitch(enum) 3 # servo on pitch\n\tb_arg: d_pitch_value(X) -0.4538 # -26 deg\n"
                "\tb_arg: c_target_depth(m) %.1f\n\tb_arg: c_target_altitude(m) -1\n"
                "\tb_arg: c_use_pitch(enum) 3 # servo on pitch\n\tb_arg: c_pitch_value(X) 0.4538 # 26 deg\n"
                "\tb_arg: end_action(enum) 2 # resume\n<end:b_arg>\n",
                comment, climb_to_m, dive_to_m, clamp(dive_to_m), altitude_margin_m, clamp(climb_to_m));
    return text.overflowed() ? 0 : text.size();
}

namespace {

// GliderDOS [-]DDDMM.MMMM to decimal degrees.
double from_gliderdos(double value) {
    const double magnitude = std::fabs(value);
    const double whole = std::floor(magnitude / 100.0);
    const double degrees = whole + (magnitude - 100.0 * whole) / 60.0;
    return value < 0 ? -degrees : degrees;
}

}  // namespace

long parse_goto_waypoints(const char* text, std::size_t size, GeoPoint* out, std::size_t capacity) {
    std::size_t pos = 0, count = 0;
    bool inside = false, ended = false;
    while (pos < size && !ended) {
        const TextLine line = next_text_line(text, size, pos);
        if (line.count == 0) continue;
        if (!inside) {
            inside = std::strcmp(line.words[0], "<start:waypoints>") == 0;
            continue;
        }
        if (std::strcmp(line.words[0], "<end:waypoints>") == 0) {
            ended = true;
            continue;
        }
        double lon = 0.0, lat = 0.0;
        if (line.count != 2 || !decimal_number(line.words[0], lon) || !decimal_number(line.words[1], lat)) return -1;
        const GeoPoint point{from_gliderdos(lat), from_gliderdos(lon)};
        if (std::fabs(point.lat_deg) > 90.0 || std::fabs(point.lon_deg) > 360.0) return -1;
        if (count < capacity) out[count] = point;
        ++count;
    }
    if (!ended) return -1;
    return static_cast<long>(count < capacity ? count : capacity);
}

double parse_goto_list_when_wpt_dist(const char* text, std::size_t size) {
    std::size_t pos = 0;
    while (pos < size) {
        const TextLine line = next_text_line(text, size, pos);
        if (line.count < 3 || std::strcmp(line.words[0], "b_arg:") != 0) continue;
        if (std::strcmp(line.words[1], "list_when_wpt_dist(m)") != 0) continue;
        double metres = 0.0;
        return decimal_number(line.words[2], metres) && metres >= kMinListWhenWptDistM ? metres : 0.0;
    }
    return 0.0;
}

}  // namespace glidepath
