// The route's alternatives, flown by the glider's own steering, and the one
// that flies sooner kept: the route as smoothed (before refinement), with
// fewer waypoints, and, where the track cannot be flown robustly, the routes
// planned as for slower gliders (and, in strong currents, on the uniform
// 1 km lattice, and unweighted where the search was weighted).
#pragma once

#include <string>
#include <vector>

#include "plan/mission_planner.hpp"

namespace glidepath {

// What the alternatives are searched and flown with: the field, the planner
// and space of the first search (the space is rebuilt for each slower
// glider), its path buffer, the tile's frame, and the notes the plan had
// before any flight's.
struct RouteCandidateSearch {
    const CurrentField& field;
    Planner& planner;
    PlanningSpace& space;
    std::vector<PlanWaypoint>& path;
    const TransverseMercator& frame;
    std::vector<std::string> planning_notes;
};

// `plan` (its first route flown; path[0, count) the refined route and
// `unrefined` the same as smoothed) replaced by whichever alternative flies better.
void fly_route_candidates(PlannedMission& plan, RouteCandidateSearch& search, const std::vector<PlanWaypoint>& unrefined,
                          std::size_t count);

}  // namespace glidepath
