// Plans a whole mission on the host with the shared onboard planner: resolves
// the defaults (region, lattice), builds the current model the mission asks
// for, searches, smooths, optionally reduces waypoints, costs the straight
// line, and splits the route into subordinate targets and goto lists.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "base/current_field.hpp"
#include "flight/glider_flight.hpp"
#include "model/gridded_current_model.hpp"
#include "plan/mission.hpp"
#include "search/planner.hpp"
#include "ocean/tile_current_model.hpp"
#include "ingest/tile_file.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

// The current model a mission plans with, over a loaded tile.
class MissionField {
public:
    MissionField(const LoadedTile& tile, const Mission& mission);
    const CurrentField& field() const { return *field_; }
    // "bilinear/linear/linear (onboard model)" and the like.
    const std::string& description() const { return description_; }

private:
    std::unique_ptr<TileCurrentModel> onboard_;
    std::unique_ptr<GriddedCurrents> grid_;
    std::unique_ptr<GriddedCurrentModel> host_;
    const CurrentField* field_ = nullptr;
    std::string description_;
};

struct RouteWaypoint {
    GeoPosition geo;
    PlanWaypoint plan;  // arrival: when the glider will pass it (the vehicle model's prediction)
    double ideal_arrival_utc_s = 0.0;  // the search's time, with ideal steering and no surfacings
    double climb_to_m = 0.0, dive_to_m = 0.0;  // profile of the leg into this waypoint
    // Where the goto list points the glider so that it passes here: its own
    // steering and dead reckoning, by the forecast, carry it off a point it
    // aims at; nullopt: the list commands this point itself.
    std::optional<GeoPosition> commanded;
    PlanePoint commanded_position;  // the same in plane metres (when commanded)
    // The point the goto list commands (plane metres).
    PlanePoint steered_position() const { return commanded ? commanded_position : plan.position; }
};

struct GotoList {
    std::vector<RouteWaypoint> waypoints;  // in flying order, ending at a subordinate target
    double climb_to_m = 0.0, dive_to_m = 0.0;  // the profile flown longest in this list
};

struct PlannedMission {
    Mission mission;  // with every default resolved
    PlanRequest request;
    DiveProfileSet profiles;
    std::vector<PlanePoint> area_vertices;    // restricted areas in plane metres (request.areas points here)
    std::vector<RestrictedArea> areas;
    MissionCoastline coastline;   // GSHHG shoreline over the tile (coastline.used: any)
    Coastline coastline_view;     // request.coastline points here when used
    PlanResult search;
    std::vector<RouteWaypoint> unsmoothed, route;
    std::vector<RouteWaypoint> subordinate_targets;
    std::vector<GotoList> goto_lists;
    std::optional<double> straight_line_time_s;  // ideal steering, one leg; nullopt: impassable
    std::optional<double> straight_line_flown_s;  // the straight line flown by the vehicle model; nullopt: not arriving
    FlightPrediction flight;                      // the plan flown by the vehicle model through the forecast
    bool current_correction = true;               // the u_use_current_correction the plan is flown with
    // The goto lists' list_when_wpt_dist: the mission's waypoint radius, or
    // wider where the glider's own steering flies the lists more surely so
    // (onboard/flight/glider_flight.hpp kWideListRadiiM). The goal's radius stays the mission's.
    double list_when_wpt_dist_m = 0.0;
    double switch_radius_m() const { return list_when_wpt_dist_m > 0.0 ? list_when_wpt_dist_m : mission.waypoint_radius_m; }
    // The plan also flown with the glider's own estimate errors (its dead
    // reckoning's speed and compass, surface drift in its DAC; both signs);
    // its `exact` is `flight`.
    FlightSpread flight_spread;
    std::vector<std::string> notes;               // decisions the pilot should know of
    std::optional<std::size_t> forecast_held_from_waypoint;  // route index past the forecast's end, if any
    double forecast_end_utc_s = 0.0;                         // the forecast's last time (held after it)
    bool forecast_one_step = false;                          // a single time (a daily or monthly mean): steady, held throughout
    double straight_line_no_current_s = 0.0, straight_line_length_m = 0.0;
    double route_length_m = 0.0;
    double compute_s = 0.0;        // everything: search, smoothing, flights, fallbacks
    double route_compute_s = 0.0;  // the first route: search, smoothing, refinement
    double route_at_speed_s = 0.0;  // that route's travel time with ideal steering at the glider's speed
    std::string projection;  // PROJ string of the tile's frame
    double frame_lat0_deg = 0.0, frame_lon0_deg = 0.0;
    std::string field_description;
};

// No route in the region searched: every path is blocked by land,
// restricted areas or currents stronger than the glider.
class NoRouteError : public InputError {
public:
    using InputError::InputError;
};

// Points `plan.request` at the plan's own dive profiles and restricted areas,
// and each area at the plan's own vertices: a PlannedMission copied or
// moved must be relinked before its request is used (its vectors' pointers
// still refer to the original).
void relink(PlannedMission& plan);

// Plans `mission` through `field` over `tile`; throws InputError for bad
// requests (start on land, departure outside the forecast, ...) and
// NoRouteError when no route exists in the region. With targets before the
// goal (mission.via, from --waypoints-from) it plans one leg to each in
// turn and joins them (plan/mission_legs.cpp).
PlannedMission plan_mission(const LoadedTile& tile, const MissionField& field, const Mission& mission);
// One leg: from mission.start to mission.goal, mission.via ignored.
PlannedMission plan_single_leg(const LoadedTile& tile, const MissionField& field, const Mission& mission);



}  // namespace glidepath
