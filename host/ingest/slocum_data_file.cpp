#include "ingest/slocum_data_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>

#include "common/input_error.hpp"
#include "ingest/lz4_blocks.hpp"

namespace glidepath::slocum {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kSupportedEncoding = 5;

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::string extension_of(const std::string& path) { return lower(fs::path(path).extension().string()); }

bool is_compressed_name(const std::string& path) {
    const std::string ext = extension_of(path);
    return ext.size() == 4 && ext[2] == 'c' && ext[3] == 'd';
}

std::vector<std::uint8_t> read_bytes(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the " + what);
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size < 0 ? 0 : size));
    if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
        throw InputError(path + ": cannot read the " + what);
    }
    return bytes;
}

// The next line of `bytes` from `at` (no newline), or false at the end.
bool next_line(const std::vector<std::uint8_t>& bytes, std::size_t& at, std::string& line) {
    if (at >= bytes.size()) return false;
    const auto* begin = bytes.data() + at;
    const auto* end = static_cast<const std::uint8_t*>(std::memchr(begin, '\n', bytes.size() - at));
    if (end == nullptr) return false;
    line.assign(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(end - begin));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at += static_cast<std::size_t>(end - begin) + 1;
    return true;
}

std::string trim(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t") + 1 - first);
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

struct ListedSensor {
    bool in_file = false;
    long index_in_file = -1;
    Sensor sensor;
};

// One "s: T|F INDEX INDEX_IN_FILE BYTES NAME UNITS" line; its name and
// units are kept only for a sensor in the file (T).
ListedSensor parse_sensor_line(const std::string& line, const std::string& where) {
    const auto refuse = [&]() {
        return InputError(where + ": sensor line '" + line + "' is not 's: T|F INDEX INDEX_IN_FILE BYTES NAME UNITS'");
    };
    if (line.size() < 5 || line.compare(0, 3, "s: ") != 0 || (line[3] != 'T' && line[3] != 'F')) throw refuse();
    ListedSensor s;
    s.in_file = line[3] == 'T';
    const char* at = line.c_str() + 4;
    char* end = nullptr;
    std::strtol(at, &end, 10);  // the glider's own index: not needed
    if (end == at) throw refuse();
    at = end;
    s.index_in_file = std::strtol(at, &end, 10);
    if (end == at) throw refuse();
    at = end;
    const long bytes = std::strtol(at, &end, 10);
    if (end == at) throw refuse();
    at = end;
    while (*at == ' ' || *at == '\t') ++at;
    const char* name_end = at;
    while (*name_end != '\0' && *name_end != ' ' && *name_end != '\t') ++name_end;
    if (name_end == at) throw refuse();
    if (!s.in_file) return s;
    s.sensor.name.assign(at, name_end);
    s.sensor.units = trim(name_end);
    s.sensor.bytes = static_cast<int>(bytes);
    if (bytes != 1 && bytes != 2 && bytes != 4 && bytes != 8) {
        throw InputError(where + ": sensor " + s.sensor.name + " has " + std::to_string(bytes) + " bytes, expected 1, 2, 4 or 8");
    }
    return s;
}

// The cache file for `crc` in `folders`: SENSOR_LIST_CRC.cac, else .ccc
// (compressed), the name's case ignored; "" when none has it.
std::string find_cache(const std::string& crc, const std::vector<std::string>& folders) {
    for (const char* suffix : {".cac", ".ccc"}) {
        const std::string wanted = lower(crc) + suffix;
        for (const std::string& folder : folders) {
            std::error_code error;
            if (!fs::is_directory(folder, error)) continue;
            for (const auto& entry : fs::directory_iterator(folder, error)) {
                if (lower(entry.path().filename().string()) == wanted && entry.is_regular_file(error)) {
                    return entry.path().string();
                }
            }
        }
    }
    return "";
}

std::vector<ListedSensor> parse_cache(const std::string& cache_path, const std::string& file_path) {
    std::vector<std::uint8_t> bytes = read_bytes(cache_path, "sensor list cache");
    if (extension_of(cache_path) == ".ccc") bytes = decompress_lz4_blocks(bytes, cache_path);
    std::vector<ListedSensor> listed;
    std::size_t at = 0;
    std::string line;
    while (next_line(bytes, at, line)) {
        if (line.rfind("s:", 0) != 0) continue;
        ListedSensor s = parse_sensor_line(line, cache_path + " (for " + file_path + ")");
        if (s.in_file) listed.push_back(std::move(s));
    }
    return listed;
}

// A cache file's sensor list, parsed once per process while the file keeps
// its size and modification time (a deployment's files share one or two).
using SensorList = std::shared_ptr<const std::vector<ListedSensor>>;
SensorList read_cache(const std::string& cache_path, const std::string& file_path) {
    static std::mutex guard;
    static std::map<std::string, std::pair<std::string, SensorList>> parsed;
    std::error_code error;
    const auto stamp = std::to_string(fs::file_size(cache_path, error)) + "@" +
                       std::to_string(fs::last_write_time(cache_path, error).time_since_epoch().count());
    {
        const std::lock_guard<std::mutex> lock(guard);
        const auto found = parsed.find(cache_path);
        if (found != parsed.end() && found->second.first == stamp) return found->second.second;
    }
    SensorList listed = std::make_shared<const std::vector<ListedSensor>>(parse_cache(cache_path, file_path));
    const std::lock_guard<std::mutex> lock(guard);
    parsed[cache_path] = {stamp, listed};
    return listed;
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

// The sensors in the file, in cycle order, from `listed` (every sensor of
// the glider).
void choose_sensors(DataFile& file, const std::vector<ListedSensor>& listed, long per_cycle, const std::string& where) {
    file.sensors.reserve(static_cast<std::size_t>(per_cycle));
    std::vector<const ListedSensor*> in_file;
    for (const ListedSensor& s : listed) {
        if (s.in_file) in_file.push_back(&s);
    }
    std::sort(in_file.begin(), in_file.end(),
              [](const ListedSensor* a, const ListedSensor* b) { return a->index_in_file < b->index_in_file; });
    if (static_cast<long>(in_file.size()) != per_cycle) {
        throw InputError(file.path + ": the sensor list (" + where + ") marks " + std::to_string(in_file.size()) +
                         " sensors T, the header's sensors_per_cycle says " + std::to_string(per_cycle));
    }
    for (std::size_t k = 0; k < in_file.size(); ++k) {
        if (in_file[k]->index_in_file != static_cast<long>(k)) {
            throw InputError(file.path + ": the sensor list (" + where + ") has no sensor at position " +
                             std::to_string(k) + " of the cycle");
        }
        file.sensors.push_back(in_file[k]->sensor);
    }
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

// One pass over the data cycles from `at`. Counting (kFill false), it
// checks every cycle and counts each sensor's updates into `counts` (new
// values, re-reports); filling, it stores them into `file.updates`,
// reserved to those counts. Returns the number of cycles.
template <bool kFill>
std::uint32_t scan_cycles(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t at, std::size_t state_bytes,
                          const std::vector<std::size_t>& block_starts, std::vector<std::pair<std::size_t, std::size_t>>& counts) {
    const std::size_t n = file.sensors.size();
    std::vector<std::uint8_t> widths(n);
    for (std::size_t k = 0; k < n; ++k) widths[k] = static_cast<std::uint8_t>(file.sensors[k].bytes);
    const bool swap = file.big_endian != kHostBigEndian;
    std::vector<bool> has_value(n, false);
    std::uint32_t cycle = 0;
    const std::size_t size = bytes.size();
    for (;;) {
        if (at >= size) break;  // many gliders' files end after a whole cycle, without 'X'
        const std::uint8_t tag = bytes[at++];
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
        const std::uint8_t* states = bytes.data() + at;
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
                                             : "sensor " + file.sensors[k].name + " the reserved state 3"));
                }
                if (state == 2) {
                    const std::size_t width = widths[k];
                    if (size - at < width) {
                        throw InputError(file.path + ": cut short in cycle " + std::to_string(cycle) + "'s value of " +
                                         file.sensors[k].name);
                    }
                    if constexpr (kFill) {
                        SensorUpdates& u = file.updates[k];
                        const std::size_t end = u.new_value_bytes.size();
                        u.new_value_bytes.resize(end + width);
                        std::memcpy(u.new_value_bytes.data() + end, bytes.data() + at, width);
                        if (swap) std::reverse(u.new_value_bytes.begin() + static_cast<std::ptrdiff_t>(end), u.new_value_bytes.end());
                        u.cycles.push_back(cycle);
                    } else {
                        ++counts[k].first;
                    }
                    at += width;
                    has_value[k] = true;
                } else if (has_value[k]) {
                    if constexpr (kFill) {
                        file.updates[k].cycles.push_back(cycle | SensorUpdates::kSameValue);
                    } else {
                        ++counts[k].second;
                    }
                }
                // (A state 1 before any new value re-reports nothing known: dropped.)
            }
        }
        ++cycle;
        if (cycle >= SensorUpdates::kSameValue) throw InputError(file.path + ": more than 2^31 cycles");
    }
    return cycle;
}

// The data cycles from `at`: counted and checked first, then stored into
// vectors of exactly their size (peak memory near the file's size).
void read_cycles(DataFile& file, const std::vector<std::uint8_t>& bytes, std::size_t at, std::size_t state_bytes,
                 const std::vector<std::size_t>& block_starts) {
    const std::size_t n = file.sensors.size();
    std::vector<std::pair<std::size_t, std::size_t>> counts(n, {0, 0});
    file.cycle_count = scan_cycles<false>(file, bytes, at, state_bytes, block_starts, counts);
    file.updates.assign(n, SensorUpdates{});
    for (std::size_t k = 0; k < n; ++k) {
        SensorUpdates& u = file.updates[k];
        u.width = file.sensors[k].bytes;
        u.cycles.reserve(counts[k].first + counts[k].second);
        u.new_value_bytes.reserve(counts[k].first * static_cast<std::size_t>(u.width));
    }
    scan_cycles<true>(file, bytes, at, state_bytes, block_starts, counts);
}

}  // namespace

double SensorUpdates::new_value(std::size_t i) const {
    return load_value(new_value_bytes.data() + i * static_cast<std::size_t>(width), width, false);
}

int DataFile::find(const std::string& name) const {
    for (std::size_t k = 0; k < sensors.size(); ++k) {
        if (sensors[k].name == name) return static_cast<int>(k);
    }
    return -1;
}

std::string DataFile::tag(const std::string& key) const {
    const auto found = tags.find(key);
    return found == tags.end() ? std::string() : found->second;
}

std::vector<double> DataFile::values_of(const std::string& name, bool with_re_reports) const {
    std::vector<double> values(cycle_count, kNaN);
    const int k = find(name);
    if (k < 0) return values;
    const SensorUpdates& u = updates[static_cast<std::size_t>(k)];
    std::size_t next_new = 0;
    double last = kNaN;
    for (const std::uint32_t entry : u.cycles) {
        const bool re_report = (entry & SensorUpdates::kSameValue) != 0;
        if (!re_report) last = u.new_value(next_new++);
        if (!re_report || with_re_reports) values[entry & ~SensorUpdates::kSameValue] = last;
    }
    return values;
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
        const std::string cache = find_cache(crc, cache_folders);
        if (cache.empty()) {
            std::string searched;
            for (const std::string& folder : cache_folders) searched += (searched.empty() ? "" : ", ") + folder;
            throw InputError(path + ": its sensor list is in the cache " + lower(crc) +
                             ".cac, found in none of the folders searched (" + (searched.empty() ? "none given" : searched) +
                             "; add one with --cache DIR)");
        }
        file.sensor_list_from = cache;
        choose_sensors(file, *read_cache(cache, path), per_cycle, cache);
    } else {
        file.sensor_list_from = "file";
        std::vector<ListedSensor> listed;
        std::string line;
        for (long k = 0; k < total; ++k) {
            if (!next_line(bytes, at, line)) {
                throw InputError(path + ": cut short in the sensor list (" + std::to_string(k) + " of " +
                                 std::to_string(total) + " lines)");
            }
            ListedSensor s = parse_sensor_line(line, path);
            if (s.in_file) listed.push_back(std::move(s));
        }
        choose_sensors(file, listed, per_cycle, "in the file");
    }
    read_known_bytes(file, bytes, at);
    read_cycles(file, bytes, at, static_cast<std::size_t>(state_bytes), block_starts);
    return file;
}

}  // namespace glidepath::slocum
