#include "common/command_line_values.hpp"

#include <cstdio>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/utc_time.hpp"
#include "common/input_error.hpp"

namespace glidepath {

std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& option) {
    std::vector<double> values;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');) {
        char* end = nullptr;
        const double value = std::strtod(item.c_str(), &end);
        if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(value)) {
            throw InputError(option + ": '" + item + "' is not a number");
        }
        values.push_back(value);
    }
    if (count == 0 && values.empty()) throw InputError(option + ": expected one or more comma-separated numbers");
    if (count != 0 && values.size() != count) {
        throw InputError(option + ": expected " + std::to_string(count) + " comma-separated numbers, got '" + text + "'");
    }
    return values;
}

GeoBox parse_region(const std::string& text, const std::string& option) {
    const std::vector<double> v = parse_number_list(text, 4, option + " (S,W,N,E)");
    GeoBox box{v[0], v[1], v[2], v[3]};
    if (box.south_deg > box.north_deg) throw InputError(option + ": south " + std::to_string(v[0]) + " is north of north " + std::to_string(v[2]));
    if (std::fabs(box.south_deg) > 90.0 || std::fabs(box.north_deg) > 90.0) throw InputError(option + ": latitude beyond 90 degrees");
    return box;
}

std::pair<std::int64_t, std::int64_t> parse_time_window(const std::string& text, const std::string& option) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) throw InputError(option + ": expected START,END (ISO 8601), got '" + text + "'");
    return {parse_iso8601_utc(text.substr(0, comma), option + " start"),
            parse_iso8601_utc(text.substr(comma + 1), option + " end")};
}

void check_in_range(const char* flag, double value, double lo, double hi, const char* unit) {
    if (!(value >= lo && value <= hi)) {
        char text[200];
        std::snprintf(text, sizeof text, "%s %g: must be between %g and %g%s", flag, value, lo, hi, unit);
        throw InputError(text);
    }
}

}  // namespace glidepath
