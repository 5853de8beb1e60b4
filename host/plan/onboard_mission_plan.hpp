// What a planned mission hands the onboard replanner: the mission plan file
// (mission_plan.gpm, onboard/replan/replan_inputs.hpp) filled from the host plan.
#pragma once

#include <string>

#include "plan/mission_planner.hpp"
#include "replan/replan_inputs.hpp"

namespace glidepath {

// The mission plan file for `plan`; throws InputError if it has more
// subordinate targets than the onboard format holds.
MissionPlanFile onboard_mission_plan(const PlannedMission& plan);

// The same as text, exactly as mission_plan.gpm is written.
std::string onboard_mission_plan_text(const PlannedMission& plan);

}  // namespace glidepath
