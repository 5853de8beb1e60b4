// The names of a plan's statuses and problems, as logs and plan.json print
// them (planner.hpp).
#include "search/planner.hpp"

namespace glidepath {

const char* plan_status_name(PlanStatus status) {
    switch (status) {
        case PlanStatus::reached: return "reached";
        case PlanStatus::impassable: return "impassable";
        case PlanStatus::budget_exhausted: return "budget_exhausted";
        case PlanStatus::capacity_exceeded: return "capacity_exceeded";
        case PlanStatus::invalid_request: return "invalid_request";
        case PlanStatus::internal_error: return "internal_error";
    }
    return "unknown";
}

const char* plan_problem_name(PlanProblem problem) {
    switch (problem) {
        case PlanProblem::none: return "none";
        case PlanProblem::start_outside_region: return "start_outside_region";
        case PlanProblem::goal_outside_region: return "goal_outside_region";
        case PlanProblem::start_not_navigable: return "start_not_navigable";
        case PlanProblem::goal_not_navigable: return "goal_not_navigable";
        case PlanProblem::departure_outside_forecast: return "departure_outside_forecast";
        case PlanProblem::bad_parameters: return "bad_parameters";
    }
    return "unknown";
}

}  // namespace glidepath
