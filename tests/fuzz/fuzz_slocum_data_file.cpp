// Fuzz target: the Slocum data reader (host/ingest/slocum_data_file.hpp).
// The first byte chooses plain or LZ4-compressed; any input either reads
// into a file whose sensors, states and values agree with its cycles, or is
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
        const std::size_t n = file.sensors().size();
        FUZZ_CHECK(file.states.size() == file.cycle_count * file.state_bytes_per_cycle);
        FUZZ_CHECK(file.state_bytes_per_cycle == (n + 3) / 4);
        FUZZ_CHECK(file.value_starts.size() == n + 1 && file.value_starts.back() == file.values.size());
        for (std::size_t k = 0; k < n; ++k) {
            const slocum::Sensor& s = file.sensors()[k];
            FUZZ_CHECK(s.bytes == 1 || s.bytes == 2 || s.bytes == 4 || s.bytes == 8);
            FUZZ_CHECK(file.new_value_count(k) * static_cast<std::size_t>(s.bytes) == file.value_starts[k + 1] - file.value_starts[k]);
            FUZZ_CHECK(file.new_value_count(k) <= file.cycle_count);
            FUZZ_CHECK(file.column(s.name).size() == file.cycle_count);
        }
    } catch (const InputError& error) {
        FUZZ_CHECK(std::string(error.what()).rfind(name + ": ", 0) == 0);
    }
    return 0;
}
