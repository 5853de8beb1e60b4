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
#include <string>
#include <vector>

namespace glidepath::slocum {

struct Sensor {
    std::string name, units;
    int bytes = 0;  // 1, 2, 4 or 8
};

// One sensor's updates in cycle order. A cycle where the sensor was updated
// with its previous value (state 1) is listed with kSameValue set and takes
// the value of the new value before it.
struct SensorUpdates {
    static constexpr std::uint32_t kSameValue = 0x80000000u;
    int width = 0;                             // the sensor's bytes per value
    std::vector<std::uint32_t> cycles;         // cycle index, | kSameValue for state 1
    std::vector<std::uint8_t> new_value_bytes; // one value per state-2 update, in order, host byte order
    std::size_t new_value_count() const { return width == 0 ? 0 : new_value_bytes.size() / static_cast<std::size_t>(width); }
    double new_value(std::size_t i) const;     // the i-th new value
};

class DataFile {
public:
    std::string path;                         // as given
    std::map<std::string, std::string> tags;  // the ASCII header
    std::vector<Sensor> sensors;              // those in the file, in cycle order
    std::vector<SensorUpdates> updates;       // per sensor
    std::size_t cycle_count = 0;              // the first one repeats stale values
    bool big_endian = false;
    bool compressed = false;
    bool has_end_tag = false;
    std::size_t plain_bytes = 0;  // the file's size, decompressed when it is compressed  // 'X' closed it (many files end after their last cycle without it)
    std::string sensor_list_from;  // "file", or the cache file's path

    // The sensor's position in `sensors`, or -1.
    int find(const std::string& name) const;
    // The value in each cycle: the new value (state 2) or the value
    // re-reported (state 1); NaN where the sensor was not updated, or is
    // not in the file.
    std::vector<double> column(const std::string& name) const { return values_of(name, true); }
    // The same with only new values (state 2); NaN elsewhere.
    std::vector<double> new_value_column(const std::string& name) const { return values_of(name, false); }
    // The header tag, or "" when the header lacks it.
    std::string tag(const std::string& key) const;

private:
    std::vector<double> values_of(const std::string& name, bool with_re_reports) const;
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
