#include "outputs/sim_report.hpp"

#include <nlohmann/json.hpp>

#include "common/utc_time.hpp"

namespace glidepath {

std::string simulation_json(const MissionSimulation& simulation, const std::string& truth_name,
                            const std::string& forecast_name) {
    nlohmann::json scenarios = nlohmann::json::array();
    const char* keys[] = {"a", "b", "c", "d"};
    for (std::size_t k = 0; k < simulation.scenarios.size(); ++k) {
        const ScenarioResult& s = simulation.scenarios[k];
        const SimulationOutcome& o = s.outcome;
        nlohmann::json entry = {
            {"scenario", k < 4 ? keys[k] : std::to_string(k)},
            {"name", s.name},
            {"arrived", o.arrived},
            {"stop_reason", o.arrived ? "arrived" : o.stop_reason},
            {"travel_time_s", o.arrived ? nlohmann::json(o.arrival_utc_s - simulation.depart_utc_s) : nlohmann::json()},
            {"arrival", o.arrived ? nlohmann::json(format_iso8601_utc(static_cast<std::int64_t>(o.arrival_utc_s)))
                                  : nlohmann::json()},
            {"planned_travel_time_s", s.planned_travel_s > 0 ? nlohmann::json(s.planned_travel_s) : nlohmann::json()},
            {"track_over_ground_m", o.ground_track_m},
            {"surfacings", o.surfacings},
            {"replans", o.replans},
            {"replan_compute_s", o.replan_compute_s},
            {"max_replan_compute_s", o.max_replan_compute_s},
            {"longest_held_s", o.longest_held_s},
            {"integration_s", o.integration_s}};
        if (o.arrived && s.planned_travel_s > 0) {
            entry["flown_over_planned"] = (o.arrival_utc_s - simulation.depart_utc_s) / s.planned_travel_s;
        }
        scenarios.push_back(entry);
    }
    const nlohmann::json json = {{"departure", format_iso8601_utc(static_cast<std::int64_t>(simulation.depart_utc_s))},
                                 {"truth", truth_name},
                                 {"forecast", forecast_name},
                                 {"planning_s", simulation.planning_s},
                                 {"scenarios_s", simulation.scenarios_s},
                                 {"scenarios", scenarios}};
    return json.dump(2) + "\n";
}

}  // namespace glidepath
