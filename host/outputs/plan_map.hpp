// map.svg of a planned mission: currents at departure (arrows coloured by
// speed), land, restricted areas, the planned, unsmoothed and straight-line
// routes, subordinate targets, a scale bar and a legend.
#pragma once

#include <string>

#include "plan/mission_planner.hpp"

namespace glidepath {

std::string plan_map_svg(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field);

}  // namespace glidepath
