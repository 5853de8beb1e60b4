// sim.json: every scenario of a `glidepath sim` run, for scripts and the
// study runner: arrival, planned arrival, track length, surfacings,
// replans, compute time and why a scenario stopped.
#pragma once

#include <string>

#include "sim/mission_simulation.hpp"

namespace glidepath {

// The JSON text; `truth_name` and `forecast_name` say what was flown.
std::string simulation_json(const MissionSimulation& simulation, const std::string& truth_name,
                            const std::string& forecast_name);

}  // namespace glidepath
