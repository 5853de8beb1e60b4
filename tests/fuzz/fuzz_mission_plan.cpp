// Fuzz target: the onboard mission-plan reader (mission_plan.gpm), and the
// replanner's set-up with whatever it accepts.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "replan/replan_inputs.hpp"
#include "replan/replanner.hpp"

using namespace glidepath;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static MissionPlanFile plan;  // large (64 targets): kept off the stack
    // A small coastline store, so that its capacity limits are met too.
    static GeoPoint points[64];
    static std::uint32_t starts[9];
    GeoPolylines coast{points, 64, starts, 8};
    static GeoPoint area_points[16];
    static std::uint32_t area_starts[3];
    GeoPolylines areas{area_points, 16, area_starts, 2};
    const ParseError error = parse_mission_plan(reinterpret_cast<const char*>(data), size, plan, &coast, &areas);
    if (!error.ok()) {
        FUZZ_CHECK(error.what != nullptr);  // line 0: the file had no line at all
        return 0;
    }
    FUZZ_CHECK(plan.target_count >= 1 && plan.target_count <= kMaxTargets);
    FUZZ_CHECK(plan.speed_m_s > 0.0 && plan.lattice_spacing_m > 0.0);
    FUZZ_CHECK(plan.stencil_radius >= 1 && plan.stencil_radius <= 5);
    for (std::size_t k = 0; k < plan.target_count; ++k) {
        FUZZ_CHECK(std::fabs(plan.targets[k].lat_deg) <= 90.0 && std::isfinite(plan.targets[k].lon_deg));
    }
    FUZZ_CHECK(coast.point_count <= 64 && coast.line_count <= 8 && coast.point_count == plan.coastline_points);
    for (std::size_t line = 0; line < coast.line_count; ++line) {
        FUZZ_CHECK(starts[line] <= starts[line + 1] && starts[line + 1] <= coast.point_count);
    }
    for (std::size_t k = 0; k < coast.point_count; ++k) FUZZ_CHECK(std::fabs(points[k].lat_deg) <= 90.0);
    FUZZ_CHECK(areas.point_count <= 16 && areas.line_count <= 2 && areas.point_count == plan.restricted_points);
    for (std::size_t line = 0; line < areas.line_count; ++line) {
        FUZZ_CHECK(area_starts[line] <= area_starts[line + 1] && area_starts[line + 1] <= areas.point_count);
    }
    const std::size_t bytes = Replanner::required_bytes(plan);
    if (bytes > (std::size_t{64} << 20)) return 0;  // the onboard binary would reserve it; the harness does not
    std::vector<std::uint8_t> memory(bytes);
    static Replanner replanner;
    const Status status = replanner.setup(memory.data(), memory.size(), plan);
    FUZZ_CHECK(status == Status::ok || status == Status::invalid_parameters || status == Status::capacity_too_small);
    return 0;
}
