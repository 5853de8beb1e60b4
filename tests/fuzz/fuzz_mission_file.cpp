// Fuzz target: the host mission-file reader (TOML). Any input either parses
// into a mission whose numbers are finite, or is refused with InputError;
// anything else escaping (another exception, a crash) is a finding.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "common/input_error.hpp"
#include "plan/mission.hpp"

using namespace glidepath;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const Mission m = parse_mission_text(text, "fuzz.toml");
        FUZZ_CHECK(std::isfinite(m.speed_m_s) && std::isfinite(m.waypoint_radius_m));
        if (m.start) FUZZ_CHECK(std::fabs(m.start->lat_deg) <= 90.0 && std::isfinite(m.start->lon_deg));
        if (m.goal) FUZZ_CHECK(std::fabs(m.goal->lat_deg) <= 90.0 && std::isfinite(m.goal->lon_deg));
        if (m.stencil_radius) FUZZ_CHECK(*m.stencil_radius >= 1 && *m.stencil_radius <= 5);
        for (const NamedPolygon& area : m.restricted_areas) FUZZ_CHECK(area.vertices.size() >= 3);
    } catch (const InputError& error) {
        FUZZ_CHECK(error.what()[0] != '\0');
    }
    return 0;
}
