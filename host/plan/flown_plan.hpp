// The plan as the glider will fly it: its goto lists flown through the
// forecast by the vehicle model (onboard/flight/glider_flight.hpp), the current
// correction (or the straight line) chosen by what arrives sooner, and the
// route's times set to the predicted passing times (docs/planning.md,
// "Plans the glider can fly").
#pragma once

#include <vector>

#include "flight/glider_flight.hpp"
#include "plan/mission_planner.hpp"
#include "search/planning_space.hpp"

namespace glidepath {

// The vehicle a mission describes (speed, surfacing, radius), flown with or
// without current correction: what the plan predicts the glider with.
VehicleModel vehicle_model(const Mission& mission, bool current_correction);
// vehicle_model as the plan's own predictions fly it (and a study's
// cross-evaluation, so that a plan through its own member arrives when the
// plan says): 20 s steps, and a flight held two days ends (flown_plan.cpp).
VehicleModel plan_flight_vehicle(const Mission& mission, bool current_correction);

// Flies `plan` through `space`'s field and rewrites its times, targets and
// lists as flown; notes what it decided in plan.notes.
void fly_plan(PlannedMission& plan, const PlanningSpace& space, const TransverseMercator& frame);

// The plan's own flight once more (its goto lists, the plan's vehicle,
// through `field`), as points in time order: the start, every waypoint
// passed and every surfacing, and the arrival. What the map and plan.html
// show of where the glider will be when.
struct FlownTrackPoint {
    enum class Kind { start, waypoint, surfacing, arrival };
    double t_utc_s = 0.0;
    PlanePoint position;
    Kind kind = Kind::start;
};
std::vector<FlownTrackPoint> flown_track(const PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame);

// The plan's goto lists (as they stand) flown from its start by the plan's
// vehicle, with its estimate errors both ways: plan.flight and
// plan.flight_spread (a plan joined from legs, plan/mission_legs.cpp).
void refly_whole_plan(PlannedMission& plan, const CurrentField& field, const TransverseMercator& frame);

// Whether flown plan `a` is the better one to fly: it arrives with exact
// estimates, then more of its flights with estimate errors arrive, then its
// latest arrival is sooner, then its exact one.
bool flies_better(const PlannedMission& a, const PlannedMission& b);

// Whether `plan` arrives with exact estimates and with each set of errors.
bool flies_robustly(const PlannedMission& plan);

}  // namespace glidepath
