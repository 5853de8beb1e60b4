// A planned route as the pilot's files need it: the smoothed path as route
// waypoints (geographic, with dive profiles and times), the subordinate
// targets every spacing along it, and the goto lists up to each target,
// none longer than the glider takes.
#pragma once

#include <vector>

#include "plan/mission_planner.hpp"

namespace glidepath {

// The smoothed path as the route (geographic, with profiles, the times of
// ideal steering) and the lattice path as `unsmoothed`.
void set_route(PlannedMission& plan, const TransverseMercator& frame, const std::vector<PlanWaypoint>& path,
               const std::vector<PlanWaypoint>& lattice_path);

// The route's subordinate targets and goto lists (copies of route
// waypoints, with their times).
void split_route(PlannedMission& plan);

}  // namespace glidepath
