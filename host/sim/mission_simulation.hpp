// The simulation harness: one mission flown by the modelled glider through
// a "true" ocean four ways, in the paper's terms:
//   (a) straight line to the goal with the glider's own current correction,
//   (b) the host plan (made with the forecast) flown without replanning,
//   (c) the host plan with the onboard replanner at every surfacing (the same
//       library code and the same mission_plan.gpm input the binary uses),
//   (d) a plan made with the truth, flown without replanning (the best case).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/glider_simulator.hpp"
#include "plan/mission_planner.hpp"

namespace glidepath {

struct ScenarioResult {
    std::string name;
    SimulationOutcome outcome;
    double planned_travel_s = 0.0;  // the plan's own prediction (b, c, d), 0 for (a)
};

struct MissionSimulation {
    double depart_utc_s = 0.0;
    std::vector<ScenarioResult> scenarios;  // a, b, c, d
    double planning_s = 0.0;                // host planning, both plans (wall time, made side by side)
    double scenarios_s = 0.0;               // flying a-d (wall time; c on its own thread)
};

// Told how far the longest scenario, (c), has flown: simulated seconds since
// departure and replans so far; called from (c)'s thread at each surfacing.
using SimulationProgress = std::function<void(double flown_s, std::size_t replans)>;

// Runs the four scenarios; `forecast` and `truth` must share the tile frame.
MissionSimulation simulate_mission(const LoadedTile& forecast, const LoadedTile& truth, const Mission& mission,
                                   const GliderModel& model, double max_duration_s,
                                   const SimulationProgress& progress = nullptr);

// The summary table printed by `glidepath sim`.
std::string simulation_table(const MissionSimulation& simulation);

}  // namespace glidepath
