// Fuzz target: the Slocum data reader (host/ingest/slocum_data_file.hpp).
// The first byte chooses plain or LZ4-compressed; any input either reads
// into a file whose sensors and updates agree with its cycles, or is
// refused with InputError naming the file; anything else escaping (another
// exception, a crash, a leak) is a finding.
#include <cstdint>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "fuzz_check.hpp"
#include "ingest/slocum_data_file.hpp"

using namespace glidepath;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const bool compressed = (data[0] & 1u) != 0;
    std::vector<std::uint8_t> bytes(data + 1, data + size);
    const std::string name = compressed ? "fuzz.dcd" : "fuzz.dbd";
    try {
        const slocum::DataFile file = slocum::parse_data_file(std::move(bytes), name, compressed, {});
        FUZZ_CHECK(file.updates.size() == file.sensors.size());
        for (const slocum::SensorUpdates& u : file.updates) {
            FUZZ_CHECK(u.new_value_count() <= u.cycles.size());
            for (const std::uint32_t c : u.cycles) FUZZ_CHECK((c & ~slocum::SensorUpdates::kSameValue) < file.cycle_count);
        }
        for (const slocum::Sensor& s : file.sensors) {
            FUZZ_CHECK(s.bytes == 1 || s.bytes == 2 || s.bytes == 4 || s.bytes == 8);
            FUZZ_CHECK(file.column(s.name).size() == file.cycle_count);
        }
    } catch (const InputError& error) {
        FUZZ_CHECK(std::string(error.what()).rfind(name + ": ", 0) == 0);
    }
    return 0;
}
