// Growing a search region where its default one holds no route: the one
// rule the host's mission plan (host/plan/region_growth.hpp) and the onboard
// replan (replanner.hpp) both follow. Crossing a current faster than the
// glider carries it far downstream, outside a box drawn around its ends.
#pragma once

#include <cmath>
#include <cstddef>

namespace glidepath {

// Growth steps tried after the default margin.
inline constexpr std::size_t kRegionGrowthSteps = 2;

// The margin of growth step `step` (0 or 1) for the default `margin` and the
// start-goal `distance` (same units): 4x the margin, at least half the
// distance; then 16x, at least 1.5x the distance.
inline double grown_region_margin(double margin, double distance, std::size_t step) {
    return step == 0 ? std::fmax(4.0 * margin, 0.5 * distance) : std::fmax(16.0 * margin, 1.5 * distance);
}

}  // namespace glidepath
