// Fuzz target: the onboard surfacing-state reader (the science bay's lines).
#include <cmath>
#include <cstdint>

#include "fuzz_check.hpp"
#include "replan/replan_inputs.hpp"

using namespace glidepath;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    SurfacingState state;
    const ParseError error = parse_surfacing_state(reinterpret_cast<const char*>(data), size, state);
    if (!error.ok()) {
        FUZZ_CHECK(error.what != nullptr);
        return 0;
    }
    FUZZ_CHECK(std::isfinite(state.time_utc_s) && std::isfinite(state.lon_deg));
    FUZZ_CHECK(std::fabs(state.lat_deg) <= 90.0);
    FUZZ_CHECK(std::fabs(state.water_vx_m_s) <= 5.0 && std::fabs(state.water_vy_m_s) <= 5.0);
    return 0;
}
