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
#include "plan/flown_plan.hpp"
#include "plan/mission_planner.hpp"

namespace glidepath {

// The latitude and longitude range of the request's region (its sides sampled).
GeoBox region_geo_box(const PlanRequest& r, const TransverseMercator& frame);
// A round graticule step (degrees) giving about four to eight lines over `span_deg`.
double graticule_step_deg(double span_deg);
// "48°30'N", "52°W": degrees and whole minutes, the hemisphere after.
std::string degrees_label(double value_deg, bool latitude);

// The GSHHG coast to draw over the plan's region: the plan's coastline at
// the resolution the region's width calls for (gshhg_resolution_for_extent),
// or the plan's own file where that is not installed; nullopt when the plan
// used none.
std::optional<GshhgCoastline> map_coastline(const PlannedMission& plan, const TransverseMercator& frame);

// What both pictures of a plan draw (map.svg and plan.html), made once: the
// plan's flight as flown (flown_track) and the coast at the map's scale.
struct PlanPicture {
    std::vector<FlownTrackPoint> track;
    std::optional<GshhgCoastline> coast;
};
PlanPicture plan_picture(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field);

std::string plan_map_svg(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field, const PlanPicture& picture);

}  // namespace glidepath
