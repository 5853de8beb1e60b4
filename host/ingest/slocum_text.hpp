// Text helpers the Slocum readers share (slocum_data_file, slocum_sensor_list).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace glidepath::slocum {

// `text` in lower case (ASCII).
std::string lower(std::string text);
// The path's extension, dot included, in lower case.
std::string extension_of(const std::string& path);
// The whole file; throws InputError "PATH: cannot open/read the WHAT".
std::vector<std::uint8_t> read_bytes(const std::string& path, const std::string& what);
// The next line of `bytes` from `at` (no newline, no carriage return), or
// false at the end (a last line without a newline is not one).
bool next_line(const std::vector<std::uint8_t>& bytes, std::size_t& at, std::string& line);
// `text` without leading and trailing blanks and tabs.
std::string trim(const std::string& text);

}  // namespace glidepath::slocum
