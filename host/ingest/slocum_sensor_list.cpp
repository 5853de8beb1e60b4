#include "ingest/slocum_sensor_list.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

#include "common/input_error.hpp"
#include "ingest/lz4_blocks.hpp"
#include "ingest/slocum_text.hpp"

namespace glidepath::slocum {

namespace {

// One "s: T|F INDEX INDEX_IN_FILE BYTES NAME UNITS" line: true for a
// sensor in the file (T), then put into `sensor` (its name, units, bytes and
// place in the cycle); false for the others.
bool parse_sensor_line(const std::string& line, const std::string& where, Sensor& sensor) {
    const auto refuse = [&]() {
        return InputError(where + ": sensor line '" + line + "' is not 's: T|F INDEX INDEX_IN_FILE BYTES NAME UNITS'");
    };
    if (line.size() < 5 || line.compare(0, 3, "s: ") != 0 || (line[3] != 'T' && line[3] != 'F')) throw refuse();
    const bool in_file = line[3] == 'T';
    const char* at = line.c_str() + 4;
    char* end = nullptr;
    std::strtol(at, &end, 10);  // the glider's own index: not needed
    if (end == at) throw refuse();
    at = end;
    const long index_in_file = std::strtol(at, &end, 10);
    if (end == at) throw refuse();
    at = end;
    const long bytes = std::strtol(at, &end, 10);
    if (end == at) throw refuse();
    at = end;
    while (*at == ' ' || *at == '\t') ++at;
    const char* name_end = at;
    while (*name_end != '\0' && *name_end != ' ' && *name_end != '\t') ++name_end;
    if (name_end == at) throw refuse();
    if (!in_file) return false;
    const char* units = name_end;
    while (*units == ' ' || *units == '\t') ++units;
    const char* units_end = line.c_str() + line.size();
    while (units_end > units && (units_end[-1] == ' ' || units_end[-1] == '\t')) --units_end;
    if (name_end - at > 255 || units_end - units > 255) throw refuse();  // (no real sensor's name or units is that long)
    sensor.name = std::string_view(at, static_cast<std::size_t>(name_end - at));
    sensor.units = std::string_view(units, static_cast<std::size_t>(units_end - units));
    if (bytes != 1 && bytes != 2 && bytes != 4 && bytes != 8) {
        throw InputError(where + ": sensor " + std::string(sensor.name) + " has " + std::to_string(bytes) +
                         " bytes, expected 1, 2, 4 or 8");
    }
    if (index_in_file < 0 || index_in_file > 1000000) {
        throw InputError(where + ": sensor " + std::string(sensor.name) + " has the place " + std::to_string(index_in_file) +
                         " in the cycle, expected 0 .. 1000000");
    }
    sensor.bytes = static_cast<std::int32_t>(bytes);
    sensor.position = static_cast<std::int32_t>(index_in_file);
    return true;
}

// Gathers a list's T sensors: their names and units appended to the text
// as they are read (views by offset until the text is whole).
class SensorListBuilder {
public:
    // `expected`: how many sensors the list will give, if known (room is
    // made for them and their text at once).
    explicit SensorListBuilder(std::size_t expected) : list_(std::make_shared<SensorList>()) {
        list_->sensors.reserve(expected);
        list_->text.reserve(expected * kTextPerSensor);
        lengths_.reserve(expected);
    }
    // Keeps `sensor` (its views into a line that is about to go).
    void add(const Sensor& sensor) {
        Sensor kept = sensor;
        kept.name = std::string_view();
        kept.units = std::string_view();
        list_->text.append(sensor.name).append(sensor.units);
        list_->sensors.push_back(kept);
        lengths_.push_back({static_cast<std::uint8_t>(sensor.name.size()), static_cast<std::uint8_t>(sensor.units.size())});
    }
    // The list in cycle order, its views pointing into its text.
    CycleSensors finish() {
        SensorList& list = *list_;
        const char* at = list.text.data();
        for (std::size_t k = 0; k < list.sensors.size(); ++k) {
            list.sensors[k].name = std::string_view(at, lengths_[k].first);
            list.sensors[k].units = std::string_view(at + lengths_[k].first, lengths_[k].second);
            at += lengths_[k].first + lengths_[k].second;
        }
        std::vector<std::pair<std::uint8_t, std::uint8_t>>().swap(lengths_);
        std::sort(list.sensors.begin(), list.sensors.end(), [](const Sensor& a, const Sensor& b) { return a.position < b.position; });
        CycleSensors out;
        for (std::size_t k = 0; k < list.sensors.size() && out.first_gap < 0; ++k) {
            if (list.sensors[k].position != static_cast<long>(k)) out.first_gap = static_cast<long>(k);
        }
        out.sensors = std::move(list_);
        return out;
    }

private:
    static constexpr std::size_t kTextPerSensor = 24;  // a full log's names and units average 22 bytes
    std::shared_ptr<SensorList> list_;
    std::vector<std::pair<std::uint8_t, std::uint8_t>> lengths_;
};

CycleSensors parse_cache(const std::string& cache_path, const std::string& file_path) {
    std::vector<std::uint8_t> bytes = read_bytes(cache_path, "sensor list cache");
    if (extension_of(cache_path) == ".ccc") bytes = decompress_lz4_blocks(bytes, cache_path);
    SensorListBuilder listed(0);
    std::size_t at = 0;
    std::string line;
    Sensor sensor;
    while (next_line(bytes, at, line)) {
        if (line.rfind("s:", 0) != 0) continue;
        if (parse_sensor_line(line, cache_path + " (for " + file_path + ")", sensor)) listed.add(sensor);
    }
    return listed.finish();
}

}  // namespace

std::string find_sensor_cache(const std::string& crc, const std::vector<std::string>& folders) {
    for (const char* suffix : {".cac", ".ccc"}) {
        const std::string wanted = lower(crc) + suffix;
        for (const std::string& folder : folders) {
            std::error_code error;
            if (!std::filesystem::is_directory(folder, error)) continue;
            for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
                if (lower(entry.path().filename().string()) == wanted && entry.is_regular_file(error)) {
                    return entry.path().string();
                }
            }
        }
    }
    return "";
}

CycleSensors read_listed_sensors(const std::vector<std::uint8_t>& bytes, std::size_t& at, long total, long per_cycle,
                                 const std::string& path) {
    SensorListBuilder listed(static_cast<std::size_t>(per_cycle));
    std::string line;
    Sensor sensor;
    for (long k = 0; k < total; ++k) {
        if (!next_line(bytes, at, line)) {
            throw InputError(path + ": cut short in the sensor list (" + std::to_string(k) + " of " + std::to_string(total) +
                             " lines)");
        }
        if (parse_sensor_line(line, path, sensor)) listed.add(sensor);
    }
    return listed.finish();
}

CycleSensors read_sensor_cache(const std::string& cache_path, const std::string& file_path) {
    static std::mutex guard;
    static std::map<std::string, std::pair<std::string, CycleSensors>> parsed;
    std::error_code error;
    const auto stamp = std::to_string(std::filesystem::file_size(cache_path, error)) + "@" +
                       std::to_string(std::filesystem::last_write_time(cache_path, error).time_since_epoch().count());
    {
        const std::lock_guard<std::mutex> lock(guard);
        const auto found = parsed.find(cache_path);
        if (found != parsed.end() && found->second.first == stamp) return found->second.second;
    }
    CycleSensors listed = parse_cache(cache_path, file_path);
    const std::lock_guard<std::mutex> lock(guard);
    parsed[cache_path] = {stamp, listed};
    return listed;
}

}  // namespace glidepath::slocum
