// Parsers for the comma-separated values of command-line options; each
// throws InputError naming the option.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geo_types.hpp"

namespace glidepath {

// A numeric flag's value checked against its inclusive range: InputError
// "FLAG VALUE: must be between LO and HI UNIT" outside it (never ignored).
void check_in_range(const char* flag, double value, double lo, double hi, const char* unit);

// "a,b,c" to numbers; exactly `count` of them (0: one or more).
std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& option);
// "S,W,N,E" in degrees.
GeoBox parse_region(const std::string& text, const std::string& option);
// "START,END" as ISO 8601 times.
std::pair<std::int64_t, std::int64_t> parse_time_window(const std::string& text, const std::string& option);

}  // namespace glidepath
