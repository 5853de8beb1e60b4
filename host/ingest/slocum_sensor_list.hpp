// A Slocum data file's sensor list: the "s: T|F INDEX INDEX_IN_FILE BYTES
// NAME UNITS" lines in its header, or in a cache file SENSOR_LIST_CRC.cac
// (or its compressed .ccc) when the header says sensor_list_factored 1.
// The sensors a file carries (T) are kept in cycle order, their names and
// units in one text, shared by every file of a cache.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glidepath::slocum {

struct Sensor {
    std::string_view name, units;  // in the SensorList's text
    std::int32_t bytes = 0;        // 1, 2, 4 or 8
    std::int32_t position = 0;     // its place in the cycle (the list's INDEX_IN_FILE)
};

// The sensors of a file in cycle order, their names and units in one text
// (a full log lists about 2000: one string each would cost twice the list).
struct SensorList {
    std::string text;
    std::vector<Sensor> sensors;
    SensorList() = default;
    SensorList(const SensorList&) = delete;  // (the views point into `text`)
    SensorList& operator=(const SensorList&) = delete;
};

// The sensors a list marks T, in cycle order (by INDEX_IN_FILE), and
// whether they fill the positions 0 .. count - 1.
struct CycleSensors {
    std::shared_ptr<const SensorList> sensors;
    long first_gap = -1;  // the first position no sensor takes, or -1
};

// The `total` list lines of a header from `at` in `bytes` (leaves `at`
// after them; `per_cycle`: how many T the header expects, room made for
// them). Throws InputError naming `path` for a line cut short or not a
// sensor line.
CycleSensors read_listed_sensors(const std::vector<std::uint8_t>& bytes, std::size_t& at, long total, long per_cycle,
                                 const std::string& path);

// The cache file for `crc` in `folders`: CRC.cac, else CRC.ccc, the name's
// case ignored; "" when none has it.
std::string find_sensor_cache(const std::string& crc, const std::vector<std::string>& folders);

// A cache file's list, parsed once per process while the file keeps its
// size and modification time (`file_path`: the data file, for messages).
CycleSensors read_sensor_cache(const std::string& cache_path, const std::string& file_path);

}  // namespace glidepath::slocum
