// map.svg of a planned mission: currents at departure (arrows coloured by
// speed), forecast land and the GSHHG coast, a labelled graticule,
// restricted areas, the planned, unsmoothed and straight-line routes, the
// commanded points, the track as flown with its surfacings, subordinate
// targets, a scale bar, a legend, and four small maps of the currents along
// the way.
#pragma once

#include <optional>
#include <string>

#include "ingest/gshhg_coastline.hpp"
#include "plan/mission_planner.hpp"

namespace glidepath {

// The GSHHG coast to draw over the plan's region: the plan's coastline at
// the resolution the region's width calls for (gshhg_resolution_for_extent),
// or the plan's own file where that is not installed; nullopt when the plan
// used none.
std::optional<GshhgCoastline> map_coastline(const PlannedMission& plan, const TransverseMercator& frame);

std::string plan_map_svg(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field);

}  // namespace glidepath
