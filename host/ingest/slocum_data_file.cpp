#include "ingest/slocum_data_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "common/input_error.hpp"
#include "ingest/lz4_blocks.hpp"
#include "ingest/slocum_text.hpp"

namespace glidepath::slocum {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kSupportedEncoding = 5;

bool is_compressed_name(const std::string& path) {
    const std::string ext = extension_of(path);
    return ext.size() == 4 && ext[2] == 'c' && ext[3] == 'd';
}

long whole_tag(const DataFile& file, const std::string& key, long least, long most) {
    const std::string text = file.tag(key);
    if (text.empty()) throw InputError(file.path + ": the header has no " + key);
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || value < least || value > most) {
        throw InputError(file.path + ": header " + key + " is '" + text + "', expected a whole number in " +
                         std::to_string(least) + ".." + std::to_string(most));
    }
    return value;
}

template <typename T>
T load(const std::uint8_t* at, bool swap) {
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, at, sizeof(T));
    if (swap) std::reverse(bytes, bytes + sizeof(T));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

double load_value(const std::uint8_t* at, int size, bool swap) {
    switch (size) {
        case 1: return static_cast<std::int8_t>(*at);
        case 2: return load<std::int16_t>(at, swap);
        case 4: return load<float>(at, swap);
        default: return load<double>(at, swap);
    }
}

constexpr bool kHostBigEndian = false;  // x86-64 and the ARM hosts are little-endian
static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE 754 single and double");

// The header tags from `at` on; leaves `at` after the last one.
void read_tags(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t& at) {
    std::string line;
    long wanted = -1;
    for (long k = 0; wanted < 0 || k < wanted; ++k) {
        if (!next_line(bytes, at, line)) {
            throw InputError(file.path + ": cut short in the header (after " + std::to_string(k) + " tags)");
        }
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos) throw InputError(file.path + ": header line '" + line + "' is not 'key: value'");
        const std::string key = trim(line.substr(0, colon));
        file.tags[key] = trim(line.substr(colon + 1));
        if (k == 0 && key != "dbd_label") {
            throw InputError(file.path + ": not a Slocum data file (it does not begin with dbd_label)");
        }
        if (key == "num_ascii_tags") wanted = whole_tag(file, "num_ascii_tags", 2, 1000);
        if (k > 64 && wanted < 0) throw InputError(file.path + ": the header has no num_ascii_tags");
    }
}

// The file's sensors from `listed`, checked against the header.
void choose_sensors(DataFile& file, const CycleSensors& listed, long per_cycle, const std::string& where) {
    if (static_cast<long>(listed.sensors->sensors.size()) != per_cycle) {
        throw InputError(file.path + ": the sensor list (" + where + ") marks " + std::to_string(listed.sensors->sensors.size()) +
                         " sensors T, the header's sensors_per_cycle says " + std::to_string(per_cycle));
    }
    if (listed.first_gap >= 0) {
        throw InputError(file.path + ": the sensor list (" + where + ") has no sensor at position " +
                         std::to_string(listed.first_gap) + " of the cycle");
    }
    file.sensor_list = listed.sensors;
}

// The known-bytes cycle at `at`: sets the byte order.
void read_known_bytes(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t& at) {
    constexpr std::size_t kKnownBytes = 2 + 2 + 4 + 8;
    if (bytes.size() - at < kKnownBytes) throw InputError(file.path + ": cut short before its known-bytes cycle");
    if (bytes[at] != 's' || bytes[at + 1] != 'a') {
        throw InputError(file.path + ": no known-bytes cycle ('s' 'a') after the sensor list, at byte " + std::to_string(at));
    }
    const std::uint8_t* known = bytes.data() + at + 2;
    if (known[0] == 0x12 && known[1] == 0x34) {
        file.big_endian = true;
    } else if (known[0] == 0x34 && known[1] == 0x12) {
        file.big_endian = false;
    } else {
        throw InputError(file.path + ": the known-bytes cycle's integer is not 0x1234 in either byte order");
    }
    const bool swap = file.big_endian != kHostBigEndian;
    const float f = load<float>(known + 2, swap);
    const double d = load<double>(known + 6, swap);
    if (f != 123.456f || d != 123456789.12345) {
        throw InputError(file.path + ": the known-bytes cycle's float and double are not 123.456 and 123456789.12345");
    }
    at += kKnownBytes;
}

// "byte B" of the plain data, and for a compressed file the block it is in.
std::string where_in(const std::vector<std::size_t>& block_starts, std::size_t at) {
    std::string text = "byte " + std::to_string(at);
    if (block_starts.empty()) return text;
    const auto block = std::upper_bound(block_starts.begin(), block_starts.end(), at) - block_starts.begin() - 1;
    return text + " of the decompressed data (compressed block " + std::to_string(block) + ", " +
           std::to_string(at - block_starts[static_cast<std::size_t>(block)]) + " bytes into it)";
}

// Each sensor's bytes per value, packed for the cycle loops.
std::vector<std::uint8_t> value_widths(const std::vector<Sensor>& sensors) {
    std::vector<std::uint8_t> widths(sensors.size());
    for (std::size_t k = 0; k < sensors.size(); ++k) widths[k] = static_cast<std::uint8_t>(sensors[k].bytes);
    return widths;
}

// The data cycles from `at`, checked, each sensor's new values counted
// into `new_values`; sets has_end_tag; returns the number of cycles.
std::size_t count_cycles(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t at,
                         const std::vector<std::size_t>& block_starts, std::vector<std::size_t>& new_values) {
    const std::vector<Sensor>& sensors = file.sensors();
    const std::size_t n = sensors.size(), state_bytes = file.state_bytes_per_cycle;
    const std::vector<std::uint8_t> widths = value_widths(sensors);
    std::size_t* const counts = new_values.data();
    const std::uint8_t* const width_of = widths.data();
    const std::uint8_t* const data = bytes.data();
    std::size_t cycle = 0;
    const std::size_t size = bytes.size();
    for (;;) {
        if (at >= size) break;  // many gliders' files end after a whole cycle, without 'X'
        const std::uint8_t tag = data[at++];
        if (tag == 'X') {
            file.has_end_tag = true;
            break;
        }
        if (tag != 'd') {
            throw InputError(file.path + ": cycle " + std::to_string(cycle) + " at " + where_in(block_starts, at - 1) +
                             " begins with byte " + std::to_string(tag) + ", expected 'd' or the end tag 'X'");
        }
        const std::size_t cycle_start = at - 1;
        if (size - at < state_bytes) throw InputError(file.path + ": cut short in cycle " + std::to_string(cycle) + "'s states");
        const std::uint8_t* states = data + at;
        at += state_bytes;
        for (std::size_t byte = 0; byte < state_bytes; ++byte) {
            const unsigned packed = states[byte];
            if (packed == 0) continue;
            for (unsigned q = 0; q < 4; ++q) {
                const unsigned state = (packed >> (6 - 2 * q)) & 3u;
                if (state == 0) continue;
                const std::size_t k = 4 * byte + q;
                if (k >= n || state == 3) {
                    throw InputError(file.path + ": cycle " + std::to_string(cycle) + " (at " +
                                     where_in(block_starts, cycle_start) + ") gives " +
                                     (k >= n ? "a state to sensor position " + std::to_string(k) + " beyond the " +
                                                   std::to_string(n) + " in the file"
                                             : "sensor " + std::string(sensors[k].name) + " the reserved state 3"));
                }
                if (state != 2) continue;  // (a re-report: its state says all)
                const std::size_t width = width_of[k];
                if (size - at < width) {
                    throw InputError(file.path + ": cut short in cycle " + std::to_string(cycle) + "'s value of " +
                                     std::string(sensors[k].name));
                }
                ++counts[k];
                at += width;
            }
        }
        ++cycle;
    }
    return cycle;
}

// The same cycles again, as count_cycles found them good: each cycle's
// states into file.states, each new value to its sensor's next place in
// file.values (`next_value`), in host byte order.
void fill_cycles(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t at, std::vector<std::size_t>& next_value) {
    const std::size_t state_bytes = file.state_bytes_per_cycle;
    const std::vector<std::uint8_t> widths = value_widths(file.sensors());
    // (Locals: the byte stores below may alias anything the compiler cannot see is apart.)
    const bool swap = file.big_endian != kHostBigEndian;
    const std::uint8_t* const data = bytes.data();
    const std::uint8_t* const width_of = widths.data();
    std::uint8_t* const values = file.values.data();
    std::uint8_t* states_out = file.states.data();
    std::size_t* const next = next_value.data();
    const std::size_t cycles = file.cycle_count;
    for (std::size_t cycle = 0; cycle < cycles; ++cycle, states_out += state_bytes) {
        ++at;  // 'd'
        const std::uint8_t* states = data + at;
        std::memcpy(states_out, states, state_bytes);
        at += state_bytes;
        for (std::size_t byte = 0; byte < state_bytes; ++byte) {
            const unsigned packed = states[byte];
            if ((packed & 0xAAu) == 0) continue;  // (no state 2 in this byte)
            for (unsigned q = 0; q < 4; ++q) {
                if (((packed >> (6 - 2 * q)) & 3u) != 2u) continue;
                const std::size_t k = 4 * byte + q;
                const std::size_t width = width_of[k];
                std::uint8_t* into = values + next[k];
                std::memcpy(into, data + at, width);
                if (swap) std::reverse(into, into + width);
                next[k] += width;
                at += width;
            }
        }
    }
}

// The data cycles from `at`: counted and checked first, then stored into
// arrays of exactly their size (peak memory near twice the file's size:
// the file's bytes and the copy).
void read_cycles(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t at,
                 const std::vector<std::size_t>& block_starts) {
    const std::vector<Sensor>& sensors = file.sensors();
    const std::size_t n = sensors.size();
    std::vector<std::size_t> new_values(n, 0), next_value;
    file.cycle_count = count_cycles(file, bytes, at, block_starts, new_values);
    file.value_starts.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        file.value_starts[k + 1] = file.value_starts[k] + new_values[k] * static_cast<std::size_t>(sensors[k].bytes);
    }
    std::vector<std::size_t>().swap(new_values);
    next_value.assign(file.value_starts.begin(), file.value_starts.end() - 1);
    file.values.resize(file.value_starts[n]);
    file.states.resize(file.cycle_count * file.state_bytes_per_cycle);
    fill_cycles(file, bytes, at, next_value);
}

}  // namespace

int DataFile::find(std::string_view name) const {
    const std::vector<Sensor>& list = sensors();
    for (std::size_t k = 0; k < list.size(); ++k) {
        if (list[k].name == name) return static_cast<int>(k);
    }
    return -1;
}

std::string DataFile::tag(const std::string& key) const {
    const auto found = tags.find(key);
    return found == tags.end() ? std::string() : found->second;
}

std::vector<double> DataFile::values_of(std::string_view name, bool with_re_reports) const {
    std::vector<double> column_values(cycle_count, kNaN);
    const int found = find(name);
    if (found < 0) return column_values;
    const auto k = static_cast<std::size_t>(found);
    const int width = sensors()[k].bytes;
    const std::uint8_t* state = states.data() + k / 4;
    const unsigned shift = 6 - 2 * static_cast<unsigned>(k % 4);
    const std::uint8_t* next = values.data() + value_starts[k];
    double last = kNaN;  // (a re-report before any new value re-reports nothing known)
    for (std::size_t c = 0; c < cycle_count; ++c, state += state_bytes_per_cycle) {
        const unsigned s = (*state >> shift) & 3u;
        if (s == 2) {
            last = load_value(next, width, false);
            next += width;
            column_values[c] = last;
        } else if (s == 1 && with_re_reports) {
            column_values[c] = last;
        }
    }
    return column_values;
}

bool is_data_file_name(const std::string& path) {
    static const char* const kExtensions[] = {".dbd", ".ebd", ".sbd", ".tbd", ".mbd", ".nbd",
                                              ".dcd", ".ecd", ".scd", ".tcd", ".mcd", ".ncd"};
    const std::string ext = extension_of(path);
    return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

double nmea_to_degrees(double nmea) {
    if (!std::isfinite(nmea) || std::fabs(nmea) > 18000.0) return kNaN;  // 69696969: no fix
    const double magnitude = std::fabs(nmea);
    const double whole_degrees = std::floor(magnitude / 100.0);
    const double degrees = whole_degrees + (magnitude - 100.0 * whole_degrees) / 60.0;
    return nmea < 0 ? -degrees : degrees;
}

DataFile read_data_file(const std::string& path, const std::vector<std::string>& cache_folders) {
    return parse_data_file(read_bytes(path, "Slocum data file"), path, is_compressed_name(path), cache_folders);
}

DataFile parse_data_file(std::vector<std::uint8_t> bytes, const std::string& path, bool compressed,
                         const std::vector<std::string>& cache_folders) {
    DataFile file;
    file.path = path;
    file.compressed = compressed;
    if (bytes.empty()) throw InputError(path + ": empty file (0 bytes), not a Slocum data file");
    std::vector<std::size_t> block_starts;
    if (file.compressed) bytes = decompress_lz4_blocks(bytes, path, &block_starts);
    file.plain_bytes = bytes.size();
    static const char kLabel[] = "dbd_label:";
    if (bytes.size() < sizeof kLabel - 1 || std::memcmp(bytes.data(), kLabel, sizeof kLabel - 1) != 0) {
        throw InputError(path + ": not a Slocum data file (it does not begin with 'dbd_label:'" +
                         (file.compressed ? std::string(" once decompressed)") : std::string(")")));
    }
    std::size_t at = 0;
    read_tags(file, bytes, at);
    if (file.tag("dbd_label").find("dinkum_binary_data") == std::string::npos) {
        throw InputError(path + ": not a Slocum data file (dbd_label is '" + file.tag("dbd_label") + "')");
    }
    const long encoding = whole_tag(file, "encoding_ver", 0, 1000);
    if (encoding != kSupportedEncoding) {
        throw InputError(path + ": unknown encoding version " + std::to_string(encoding) + " (encoding_ver; " +
                         std::to_string(kSupportedEncoding) + " is read)");
    }
    const long total = whole_tag(file, "total_num_sensors", 1, 100000);
    const long per_cycle = whole_tag(file, "sensors_per_cycle", 0, total);
    const long state_bytes = whole_tag(file, "state_bytes_per_cycle", 0, 100000);
    if (state_bytes != (per_cycle + 3) / 4) {
        throw InputError(path + ": header state_bytes_per_cycle " + std::to_string(state_bytes) + " does not fit " +
                         std::to_string(per_cycle) + " sensors per cycle (2 bits each)");
    }
    const long factored = whole_tag(file, "sensor_list_factored", 0, 1);
    const std::string crc = file.tag("sensor_list_crc");
    if (factored == 1) {
        const std::string cache = find_sensor_cache(crc, cache_folders);
        if (cache.empty()) {
            std::string searched;
            for (const std::string& folder : cache_folders) searched += (searched.empty() ? "" : ", ") + folder;
            throw InputError(path + ": its sensor list is in the cache " + lower(crc) +
                             ".cac, found in none of the folders searched (" + (searched.empty() ? "none given" : searched) +
                             "; add one with --cache DIR)");
        }
        file.sensor_list_from = cache;
        choose_sensors(file, read_sensor_cache(cache, path), per_cycle, cache);
    } else {
        file.sensor_list_from = "file";
        choose_sensors(file, read_listed_sensors(bytes, at, total, per_cycle, path), per_cycle, "in the file");
    }
    read_known_bytes(file, bytes, at);
    file.state_bytes_per_cycle = static_cast<std::size_t>(state_bytes);
    read_cycles(file, bytes, at, block_starts);
    return file;
}

}  // namespace glidepath::slocum
