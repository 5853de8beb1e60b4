// A Slocum glider's own data file (Teledyne Webb's "Dinkum binary" format)
// read whole: the full flight and science logs (.dbd, .ebd), the Iridium
// subsets a glider sends at each surfacing (.sbd, .tbd), the medium
// subsets (.mbd, .nbd), and their LZ4-compressed G3 twins (.dcd, .ecd,
// .scd, .tcd, .mcd, .ncd). docs/glider-data.md describes the format as read
// here and what is refused.
//
// The file: ASCII header tags ("key: value", num_ascii_tags of them); the
// sensor list ("s: T|F INDEX INDEX_IN_FILE BYTES NAME UNITS" for every
// sensor of the glider, T for those in this file), or none when the header
// says sensor_list_factored 1 and the list is the cache file
// SENSOR_LIST_CRC.cac (or its compressed .ccc) in a cache folder; the
// known-bytes cycle ('s' 'a', int16 0x1234, float 123.456, double
// 123456789.12345), which tells the byte order; then data cycles, each 'd',
// 2 bits of state per sensor (0 not updated, 1 updated with its previous
// value, 2 a new value follows; the first sensor in the high bits of the
// first byte), the new values in sensor order (1-byte and 2-byte signed
// integers, 4-byte floats, 8-byte doubles); 'X' ends the file, or the
// file ends after a whole cycle.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ingest/slocum_sensor_list.hpp"

namespace glidepath::slocum {

// A file read whole. Its cycles are kept as the file holds them, 2 bits of
// state per sensor per cycle (0 not updated, 1 the previous value again, 2
// a new value), with each sensor's new values gathered after each other:
// about the file's own size, whatever the mix of states.
class DataFile {
public:
    std::string path;                         // as given
    std::map<std::string, std::string> tags;  // the ASCII header
    std::size_t cycle_count = 0;              // the first one repeats stale values
    bool big_endian = false;
    bool compressed = false;
    bool has_end_tag = false;      // 'X' closed it (many files end after their last cycle without it)
    std::size_t plain_bytes = 0;   // the file's size, decompressed when it is compressed
    std::string sensor_list_from;  // "file", or the cache file's path

    // The sensors in the file, in cycle order (one list shared by the files
    // whose sensor list is the same cache).
    const std::vector<Sensor>& sensors() const { return sensor_list->sensors; }
    // The sensor's position in sensors(), or -1.
    int find(std::string_view name) const;
    // How many new values (state 2) sensor k has.
    std::size_t new_value_count(std::size_t k) const {
        return (value_starts[k + 1] - value_starts[k]) / static_cast<std::size_t>(sensors()[k].bytes);
    }
    // The value in each cycle: the new value (state 2) or the value
    // re-reported (state 1); NaN where the sensor was not updated, or is
    // not in the file.
    std::vector<double> column(std::string_view name) const { return values_of(name, true); }
    // The same with only new values (state 2); NaN elsewhere.
    std::vector<double> new_value_column(std::string_view name) const { return values_of(name, false); }
    // The header tag, or "" when the header lacks it.
    std::string tag(const std::string& key) const;

    // What the reader fills in.
    std::shared_ptr<const SensorList> sensor_list;
    std::size_t state_bytes_per_cycle = 0;
    std::vector<std::uint8_t> states;       // cycle_count x state_bytes_per_cycle, the first sensor in the high bits
    std::vector<std::uint8_t> values;       // each sensor's new values in order, sensor after sensor, host byte order
    std::vector<std::size_t> value_starts;  // sensor k's: values[value_starts[k] .. value_starts[k + 1])

private:
    std::vector<double> values_of(std::string_view name, bool with_re_reports) const;
};

// Reads the file at `path` (plain or compressed, by its extension), with a
// factored sensor list looked up in `cache_folders` (in order; the cache's
// name matched without regard to case). Throws InputError naming the file
// and what is wrong: empty, cut short, not a Slocum data file, an unknown
// encoding version, a damaged compressed block, a missing cache (naming
// its CRC and the folders searched), a sensor list or cycle that does not
// agree with the header.
DataFile read_data_file(const std::string& path, const std::vector<std::string>& cache_folders);

// The same from the file's bytes in memory (`path` names it in messages;
// `compressed`: LZ4 blocks, as the extensions .?cd are).
DataFile parse_data_file(std::vector<std::uint8_t> bytes, const std::string& path, bool compressed,
                         const std::vector<std::string>& cache_folders);

// Whether `path` names a Slocum data file by its extension (either case).
bool is_data_file_name(const std::string& path);

// A position sensor's NMEA [-]DDMM.MMMM value in decimal degrees; NaN for
// the invalid mark 69696969 (and anything beyond 180 degrees) or NaN.
double nmea_to_degrees(double nmea);

}  // namespace glidepath::slocum
