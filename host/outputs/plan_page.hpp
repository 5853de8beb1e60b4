// plan.html: the plan on one self-contained page (no network, no library):
// a map to pan (drag) and zoom (wheel, or the buttons), a time slider that
// moves the glider along its track as flown with the currents of that time
// under it, the waypoint and surfacing tables, and the plan's notes. The
// URL fragment #t=HOURS (after departure) sets the slider, so a browser can
// be pointed at any time of the plan. When drawn the page sets
// data-ready="1" on <body>, and data-glider-px="X,Y" (the glider's place on
// the canvas, CSS pixels); a script error sets data-error and shows it.
#pragma once

#include <string>

#include "outputs/plan_map.hpp"
#include "plan/mission_planner.hpp"

namespace glidepath {

std::string plan_page_html(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field, const PlanPicture& picture);

}  // namespace glidepath
