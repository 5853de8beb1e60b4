#include "plan/mission_planner.hpp"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/utc_time.hpp"
#include "common/input_error.hpp"
#include "glider_flight.hpp"
#include "tile_frame.hpp"

namespace glidepath {

namespace {

TransverseMercator frame_of(const LoadedTile& tile) {
    return tile_frame(tile.tile.header);
}

// A planner and its planning space with their memory, sized for a
// request's lattice and navigability mask; paths of up to `max_waypoints`
// (0: as many as the lattice has vertices, plus start and goal).
struct SizedPlanner {
    SizedPlanner(const PlanRequest& r, std::uint32_t max_waypoints) {
        const LatticeSize size = lattice_size(r.region_min, r.region_max, r.lattice_spacing_m);
        if (size.vertices() > 4.0e6) {
            throw InputError("the lattice would have " + std::to_string(static_cast<long>(size.vertices())) +
                             " vertices; use a coarser [graph] spacing_m or a smaller region");
        }
        PlannerCapacity capacity;
        capacity.max_vertices = static_cast<std::uint32_t>(size.vertices()) + 1;
        capacity.max_waypoints = max_waypoints > 0 ? max_waypoints : capacity.max_vertices + 2;
        planner_memory.resize(Planner::required_bytes(capacity));
        const auto mask_cells = static_cast<std::uint32_t>(size.mask_cells());
        space_memory.resize(PlanningSpace::required_bytes(mask_cells));
        if (planner.setup(planner_memory.data(), planner_memory.size(), capacity) != Status::ok ||
            space.setup(space_memory.data(), space_memory.size(), mask_cells) != Status::ok) {
            throw InternalError("planner set-up failed");
        }
        path.resize(capacity.max_waypoints);
    }
    std::vector<std::uint8_t> planner_memory, space_memory;
    Planner planner;
    PlanningSpace space;
    std::vector<PlanWaypoint> path;
};

std::string fixed_text(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string describe_position(GeoPosition p) {
    char text[64];
    std::snprintf(text, sizeof text, "%.4f,%.4f", p.lat_deg, p.lon_deg);
    return text;
}

// The request's region: the tile's extent, cut to the mission's region or
// to the start-goal box with a margin.
void set_region(PlannedMission& plan, const TransverseMercator& frame, const tile::TileHeader& h) {
    const Mission& m = plan.mission;
    PlanRequest& r = plan.request;
    const PlanePoint tile_min{h.origin_x_m, h.origin_y_m};
    const PlanePoint tile_max{h.origin_x_m + (h.nx - 1) * h.spacing_m, h.origin_y_m + (h.ny - 1) * h.spacing_m};
    PlanePoint lo{std::min(r.start.x_m, r.goal.x_m), std::min(r.start.y_m, r.goal.y_m)};
    PlanePoint hi{std::max(r.start.x_m, r.goal.x_m), std::max(r.start.y_m, r.goal.y_m)};
    if (m.region) {
        const GeoBox& b = *m.region;
        const double east = b.east_unwrapped_deg();
        lo = PlanePoint{1e300, 1e300};
        hi = PlanePoint{-1e300, -1e300};
        for (int k = 0; k <= 16; ++k) {
            const double f = k / 16.0;
            for (const GeoPoint g : {GeoPoint{b.south_deg, b.west_deg + f * (east - b.west_deg)},
                                     GeoPoint{b.north_deg, b.west_deg + f * (east - b.west_deg)},
                                     GeoPoint{b.south_deg + f * (b.north_deg - b.south_deg), b.west_deg},
                                     GeoPoint{b.south_deg + f * (b.north_deg - b.south_deg), east}}) {
                const PlanePoint p = frame.forward(g);
                lo = PlanePoint{std::min(lo.x_m, p.x_m), std::min(lo.y_m, p.y_m)};
                hi = PlanePoint{std::max(hi.x_m, p.x_m), std::max(hi.y_m, p.y_m)};
            }
        }
    } else {
        const double margin = m.region_margin_km * 1000.0;
        lo = PlanePoint{lo.x_m - margin, lo.y_m - margin};
        hi = PlanePoint{hi.x_m + margin, hi.y_m + margin};
    }
    r.region_min = PlanePoint{std::max(lo.x_m, tile_min.x_m), std::max(lo.y_m, tile_min.y_m)};
    r.region_max = PlanePoint{std::min(hi.x_m, tile_max.x_m), std::min(hi.y_m, tile_max.y_m)};
    if (!(r.region_max.x_m > r.region_min.x_m && r.region_max.y_m > r.region_min.y_m)) {
        throw InputError("the mission region does not overlap the forecast tile");
    }

}

// The smoothed path as the route (geographic, with profiles, the times of
// ideal steering) and the lattice path as `unsmoothed`.
void set_route(PlannedMission& plan, const TransverseMercator& frame, const std::vector<PlanWaypoint>& path,
               const std::vector<PlanWaypoint>& lattice_path) {
    const Mission& m = plan.mission;
    plan.route.clear();
    plan.unsmoothed.clear();
    plan.route_length_m = 0.0;
    const auto to_route = [&](const PlanWaypoint& w) {
        RouteWaypoint out;
        out.plan = w;
        const GeoPoint g = frame.inverse(w.position);
        out.geo = GeoPosition{g.lat_deg, g.lon_deg};
        if (w.profile_index >= 0) {
            out.climb_to_m = plan.profiles[static_cast<std::size_t>(w.profile_index)].climb_to_m;
            out.dive_to_m = plan.profiles[static_cast<std::size_t>(w.profile_index)].dive_to_m;
        }
        return out;
    };
    for (const PlanWaypoint& w : lattice_path) plan.unsmoothed.push_back(to_route(w));
    for (const PlanWaypoint& w : path) plan.route.push_back(to_route(w));
    // Waypoints report the geographic start and goal exactly as given.
    plan.route.front().geo = *m.start;
    plan.route.back().geo = *m.goal;
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        plan.route_length_m += std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                                          plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
    }
    for (RouteWaypoint& w : plan.route) w.ideal_arrival_utc_s = w.plan.arrival_utc_s;
    for (RouteWaypoint& w : plan.unsmoothed) w.ideal_arrival_utc_s = w.plan.arrival_utc_s;
}

// The route's subordinate targets and goto lists (copies of route
// waypoints, with their times).
void split_route(PlannedMission& plan) {
    const Mission& m = plan.mission;
    plan.subordinate_targets.clear();
    plan.goto_lists.clear();
    // Subordinate targets: a route waypoint at least every spacing along the
    // route (the first waypoint past each multiple), and the goal.
    const double spacing_m = std::max(1.0, m.subordinate_target_spacing_km * 1000.0);
    double along = 0.0, next_target = spacing_m;
    std::vector<std::size_t> target_indices;
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        along += std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                            plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
        if (along >= next_target || k + 1 == plan.route.size()) {
            target_indices.push_back(k);
            while (next_target <= along) next_target += spacing_m;
        }
    }
    for (std::size_t index : target_indices) plan.subordinate_targets.push_back(plan.route[index]);

    // Goto lists: the waypoints up to each subordinate target, split so that
    // none holds more than max_waypoints_per_list; never truncated.
    std::size_t first = 1;
    for (std::size_t target : target_indices) {
        for (std::size_t begin = first; begin <= target;) {
            const std::size_t end = std::min(target + 1, begin + static_cast<std::size_t>(m.max_waypoints_per_list));
            GotoList list;
            std::map<std::pair<double, double>, double> distance_by_profile;
            for (std::size_t k = begin; k < end; ++k) {
                list.waypoints.push_back(plan.route[k]);
                const double leg_m = std::hypot(plan.route[k].plan.position.x_m - plan.route[k - 1].plan.position.x_m,
                                                plan.route[k].plan.position.y_m - plan.route[k - 1].plan.position.y_m);
                distance_by_profile[{plan.route[k].climb_to_m, plan.route[k].dive_to_m}] += leg_m;
            }
            double longest = -1.0;
            for (const auto& [profile, metres] : distance_by_profile) {
                if (metres > longest) {
                    longest = metres;
                    list.climb_to_m = profile.first;
                    list.dive_to_m = profile.second;
                }
            }
            plan.goto_lists.push_back(std::move(list));
            begin = end;
        }
        first = target + 1;
    }
}



// The goto lists as the vehicle model flies them (views into `points`).
std::vector<FlightList> flight_lists(const PlannedMission& plan, std::vector<std::vector<PlanePoint>>& points) {
    points.clear();
    for (const GotoList& list : plan.goto_lists) {
        points.emplace_back();
        for (const RouteWaypoint& w : list.waypoints) points.back().push_back(w.plan.position);
    }
    std::vector<FlightList> lists;
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        lists.push_back(FlightList{points[k].data(), points[k].size(), plan.goto_lists[k].climb_to_m,
                                   plan.goto_lists[k].dive_to_m});
    }
    return lists;
}

// The route's lists flown by the vehicle model; `passed` gets each route
// waypoint's passing time after the start.
FlightPrediction fly(const PlannedMission& plan, const CurrentField& field, bool current_correction,
                     std::vector<double>& passed) {
    std::vector<std::vector<PlanePoint>> points;
    const std::vector<FlightList> lists = flight_lists(plan, points);
    passed.assign(plan.route.size() > 0 ? plan.route.size() - 1 : 0, 0.0);
    const double ideal_s = plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s;
    const double max_s = std::max(30.0 * 86400.0, 4.0 * ideal_s);
    return predict_flight(field, vehicle_model(plan.mission, current_correction), plan.request.start,
                          plan.request.depart_utc_s, plan.request.goal, lists.data(), lists.size(), max_s, passed.data());
}

// The plan as the glider will fly it: its goto lists flown by the vehicle
// model through the forecast (surfacings, drift at the surface, steering by
// the last dive's current), with current correction on and off unless the
// mission fixes it; the faster is the plan's. When the straight line flown
// the same way arrives sooner (and crosses no land, shallows or restricted
// area), it becomes the route. Every route time, the
// targets' and the lists', is then the predicted passing time.
void fly_plan(PlannedMission& plan, const PlanningSpace& space, const TransverseMercator& frame) {
    const CurrentField& field = space.field();
    const Mission& m = plan.mission;
    std::vector<bool> modes;
    if (m.current_correction != CurrentCorrection::off) modes.push_back(true);
    if (m.current_correction != CurrentCorrection::on) modes.push_back(false);
    std::vector<double> passed, best_passed;
    const auto better = [](const FlightPrediction& a, const FlightPrediction& b) {
        return a.arrived() && (!b.arrived() || a.arrival_utc_s < b.arrival_utc_s);
    };
    for (bool mode : modes) {
        const FlightPrediction flight = fly(plan, field, mode, passed);
        if (best_passed.empty() || better(flight, plan.flight)) {
            plan.flight = flight;
            plan.current_correction = mode;
            best_passed = passed;
        }
    }
    // The straight line, flown with correction on: what a pilot would do;
    // waypoints on it at the subordinate target spacing, so that a replan
    // on board still has targets.
    PlannedMission straight = plan;
    straight.route = {plan.route.front()};
    const PlanePoint a = plan.request.start, b = plan.request.goal;
    const double spacing_m = std::max(1.0, m.subordinate_target_spacing_km * 1000.0);
    const int pieces = std::max(1, static_cast<int>(std::ceil(plan.straight_line_length_m / spacing_m)));
    const double ideal_s = plan.route.back().ideal_arrival_utc_s - plan.request.depart_utc_s;
    for (int k = 1; k <= pieces; ++k) {
        const double f = static_cast<double>(k) / pieces;
        RouteWaypoint w = plan.route.back();
        w.climb_to_m = plan.goto_lists.front().climb_to_m;
        w.dive_to_m = plan.goto_lists.front().dive_to_m;
        if (k < pieces) {
            w.plan.position = PlanePoint{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
            const GeoPoint g = frame.inverse(w.plan.position);
            w.geo = GeoPosition{g.lat_deg, g.lon_deg};
            w.ideal_arrival_utc_s = plan.request.depart_utc_s + f * ideal_s;
            w.plan.arrival_utc_s = w.ideal_arrival_utc_s;
        }
        straight.route.push_back(w);
    }
    split_route(straight);
    std::vector<double> straight_passed;
    const FlightPrediction straight_flight = fly(straight, field, true, straight_passed);
    if (straight_flight.arrived() && space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none) plan.straight_line_flown_s = straight_flight.arrival_utc_s - plan.request.depart_utc_s;
    // Only a straight line clear of land, shallows and restricted areas.
    const bool straight_clear = space.segment_block(plan.request.start, plan.request.goal) == NavigabilityBlock::none;
    if (straight_clear && better(straight_flight, plan.flight)) {
        plan.notes.push_back("the straight line, flown with current correction, arrives sooner than the planned track "
                             "flown by the glider's own steering: the plan is the straight line");
        plan.route = straight.route;
        plan.route_length_m = plan.straight_line_length_m;
        plan.flight = straight_flight;
        plan.current_correction = true;
        best_passed = straight_passed;
    }
    if (!plan.flight.arrived()) {
        plan.notes.push_back(std::string("the glider's own steering does not reach the goal through the forecast (") +
                             flight_end_name(plan.flight.end) + "): the times are those of ideal steering");
        split_route(plan);
        return;
    }
    for (std::size_t k = 1; k < plan.route.size(); ++k) {
        if (std::isfinite(best_passed[k - 1])) plan.route[k].plan.arrival_utc_s = best_passed[k - 1];
    }
    plan.route.back().plan.arrival_utc_s = plan.flight.arrival_utc_s;
    split_route(plan);
}

// Turns a search that did not reach the goal into the message a user needs.
void throw_unless_reached(const PlannedMission& plan, const PlanningSpace& space) {
    const Mission& m = plan.mission;
    const PlanRequest& r = plan.request;
    const CurrentField& field = space.field();
    switch (plan.search.status) {
        case PlanStatus::reached: break;
        case PlanStatus::invalid_request: {
            const PlanProblem p = plan.search.problem;
            if (p == PlanProblem::start_outside_region) throw InputError("--start " + describe_position(*m.start) + " lies outside the mission region and forecast tile");
            if (p == PlanProblem::goal_outside_region) throw InputError("--goal " + describe_position(*m.goal) + " lies outside the mission region and forecast tile");
            if (p == PlanProblem::start_not_navigable || p == PlanProblem::goal_not_navigable) {
                const bool start = p == PlanProblem::start_not_navigable;
                const NavigabilityBlock block = space.block_at(start ? r.start : r.goal);
                const std::string why = block == NavigabilityBlock::shallow_water
                                            ? "in water shallower than " + std::to_string(m.min_dive_depth_m) + " m"
                                        : block == NavigabilityBlock::restricted_area ? "in a restricted area"
                                        : block == NavigabilityBlock::land            ? "on land"
                                                                                      : "outside the forecast";
                throw InputError(std::string(start ? "--start " : "--goal ") + describe_position(start ? *m.start : *m.goal) +
                                 " is " + why);
            }
            if (p == PlanProblem::departure_outside_forecast) {
                throw InputError("--depart " + format_iso8601_utc(*m.depart_utc_s) + " is outside the forecast, which runs from " +
                                 format_iso8601_utc(static_cast<std::int64_t>(field.first_time_utc_s())) + " to " +
                                 format_iso8601_utc(static_cast<std::int64_t>(field.last_time_utc_s())));
            }
            throw InputError(std::string("the planning request is invalid: ") + plan_problem_name(p));
        }
        case PlanStatus::impassable:
            throw InputError("no route from " + describe_position(*m.start) + " to " + describe_position(*m.goal) +
                             ": every path is blocked by land, restricted areas or currents stronger than the glider");
        case PlanStatus::budget_exhausted:
            throw InputError("the compute budget ([graph] max_compute_s) ran out before the goal was reached");
        case PlanStatus::capacity_exceeded: throw InputError("the route needs more memory than the planner was given");
        case PlanStatus::internal_error: throw InternalError("the planner reported a broken invariant (see the line above)");
    }
}

}  // namespace

MissionField::MissionField(const LoadedTile& tile, const Mission& mission) {
    const bool onboard_methods = mission.horizontal != ResampleMethod::bicubic &&
                                 (mission.depth_method == AxisMethod::nearest || mission.depth_method == AxisMethod::linear) &&
                                 (mission.time_method == AxisMethod::nearest || mission.time_method == AxisMethod::linear);
    description_ = std::string(resample_method_name(mission.horizontal)) + "/" + axis_method_name(mission.depth_method) +
                   "/" + axis_method_name(mission.time_method);
    if (onboard_methods) {
        InterpolationMethods methods;
        methods.horizontal = mission.horizontal == ResampleMethod::nearest ? HorizontalInterpolation::nearest
                                                                           : HorizontalInterpolation::bilinear;
        methods.depth = mission.depth_method == AxisMethod::nearest ? AxisInterpolation::nearest : AxisInterpolation::linear;
        methods.time = mission.time_method == AxisMethod::nearest ? AxisInterpolation::nearest : AxisInterpolation::linear;
        onboard_ = std::make_unique<TileCurrentModel>(tile.tile, methods);
        field_ = onboard_.get();
        description_ += " (the onboard model)";
    } else {
        grid_ = std::make_unique<GriddedCurrents>(gridded_currents_from_tile(tile.tile));
        host_ = std::make_unique<GriddedCurrentModel>(*grid_, HostInterpolation{mission.horizontal, mission.depth_method,
                                                                               mission.time_method});
        field_ = host_.get();
        description_ += " (host model)";
    }
}

PlannedMission plan_mission(const LoadedTile& tile, const MissionField& mission_field, const Mission& input) {
    const auto started = std::chrono::steady_clock::now();
    PlannedMission plan;
    plan.mission = input;
    Mission& m = plan.mission;
    if (!m.start) throw InputError("no start: give --start LAT,LON or [mission] start");
    if (!m.goal) throw InputError("no goal: give --goal LAT,LON or [mission] goal");
    if (!m.depart_utc_s) throw InputError("no departure: give --depart ISO8601 or [mission] depart");
    if (!(m.speed_m_s > 0.05 && m.speed_m_s < 5.0)) throw InputError("glider speed must be between 0.05 and 5 m/s");
    const CurrentField& field = mission_field.field();
    plan.field_description = mission_field.description();
    const tile::TileHeader& h = tile.tile.header;
    const TransverseMercator frame = frame_of(tile);
    char proj[200];
    std::snprintf(proj, sizeof proj, "+proj=tmerc +lat_0=%.12g +lon_0=%.12g +k=%.12g +x_0=0 +y_0=0 +ellps=WGS84 +units=m",
                  h.projection_lat0_deg, h.projection_lon0_deg, h.projection_k0);
    plan.projection = proj;
    plan.frame_lat0_deg = h.projection_lat0_deg;
    plan.frame_lon0_deg = h.projection_lon0_deg;

    PlanRequest& r = plan.request;
    r.start = frame.forward(GeoPoint{m.start->lat_deg, m.start->lon_deg});
    r.goal = frame.forward(GeoPoint{m.goal->lat_deg, m.goal->lon_deg});
    r.depart_utc_s = static_cast<double>(*m.depart_utc_s);

    set_region(plan, frame, h);

    // Lattice: by default the forecast's own spacing (at least 1 km, at most
    // 5 km) and 32 directions; see docs/planning.md for the convergence study.
    if (!m.lattice_spacing_m) m.lattice_spacing_m = std::clamp(h.spacing_m, 1000.0, 5000.0);
    if (!(*m.lattice_spacing_m >= 100.0)) throw InputError("[graph] spacing_m must be at least 100 m");
    r.lattice_spacing_m = *m.lattice_spacing_m;
    r.stencil_radius = static_cast<std::uint8_t>(m.stencil_radius);
    r.min_dive_depth_m = m.min_dive_depth_m;
    r.algorithm = m.algorithm;
    r.max_compute_s = m.max_compute_s;
    if (plan.profiles.build(m.dive) != Status::ok) {
        throw InputError("[dive]: these depths give no valid dive profile (need max_depth_m >= min_depth_m + "
                         "min_amplitude_m, max_climb_to_m >= min_depth_m, at most 64 profiles)");
    }
    r.profiles = &plan.profiles;
    r.travel.speed_m_s = m.speed_m_s;
    r.travel.altitude_margin_m = m.altitude_margin_m;
    r.travel.choice = m.profile_choice;
    r.travel.deep_margin_fraction = m.deep_margin_fraction;

    // Restricted areas into the plane.
    for (const NamedPolygon& polygon : m.restricted_areas) {
        for (const GeoPosition& g : polygon.vertices) plan.area_vertices.push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
    }
    std::size_t offset = 0;
    for (const NamedPolygon& polygon : m.restricted_areas) {
        plan.areas.push_back(RestrictedArea{plan.area_vertices.data() + offset, polygon.vertices.size()});
        offset += polygon.vertices.size();
    }
    r.areas = plan.areas.data();
    r.area_count = plan.areas.size();

    SizedPlanner sized(r, 0);
    Planner& planner = sized.planner;
    const PlanningSpace& space = sized.space;
    std::vector<PlanWaypoint>& path = sized.path;
    if (sized.space.build(field, r) == SpaceStatus::bad_parameters) {
        throw InternalError("the planning region or lattice spacing is invalid");
    }
    plan.search = planner.plan(space, path.data(), path.size());
    throw_unless_reached(plan, space);
    const std::size_t unsmoothed = plan.search.waypoint_count;
    std::vector<PlanWaypoint> lattice_path(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(unsmoothed));
    std::size_t count = planner.smooth(space, path.data(), unsmoothed);
    if (m.extra_time_for_fewer_waypoints_s > 0.0) {
        count = planner.reduce(space, path.data(), count, static_cast<std::size_t>(m.max_waypoints_per_list) + 1,
                               m.extra_time_for_fewer_waypoints_s);
    }
    plan.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    set_route(plan, frame, std::vector<PlanWaypoint>(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(count)),
              lattice_path);
    split_route(plan);
    // Straight line, with and without current.
    plan.straight_line_length_m = std::hypot(r.goal.x_m - r.start.x_m, r.goal.y_m - r.start.y_m);
    plan.straight_line_no_current_s = plan.straight_line_length_m / m.speed_m_s;
    const LegTime straight = space.leg(r.start, r.goal, r.depart_utc_s);
    if (straight.passable()) plan.straight_line_time_s = straight.time_s;

    fly_plan(plan, space, frame);
    // A track the glider cannot fly by its own steering (a strong current
    // and an estimate that lags it): plan again as for a slower glider,
    // which keeps clear of currents close to its speed, and fly that.
    for (const double factor : {0.8, 0.65, 0.5}) {
        if (plan.flight.arrived()) break;
        PlanRequest slower = r;
        slower.travel.speed_m_s = m.speed_m_s * factor;
        if (sized.space.build(field, slower) != SpaceStatus::ready) break;
        const PlanResult found = planner.plan(space, path.data(), path.size());
        if (found.status != PlanStatus::reached) continue;
        const std::size_t found_count = planner.smooth(space, path.data(), found.waypoint_count);
        PlannedMission candidate = plan;
        candidate.notes.clear();
        set_route(candidate, frame, std::vector<PlanWaypoint>(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(found_count)),
                  std::vector<PlanWaypoint>(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(found_count)));
        split_route(candidate);
        fly_plan(candidate, space, frame);
        if (!candidate.flight.arrived()) continue;
        candidate.unsmoothed = plan.unsmoothed;
        candidate.notes.push_back("the track planned for " + fixed_text(m.speed_m_s, 2) +
                                  " m/s cannot be flown by the glider's own steering; planned as for " +
                                  fixed_text(slower.travel.speed_m_s, 2) + " m/s (ideal times are for that speed)");
        plan = std::move(candidate);
    }
    plan.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return plan;
}

// The vehicle the mission describes, with or without current correction.
VehicleModel vehicle_model(const Mission& m, bool current_correction) {
    VehicleModel v;
    v.speed_m_s = m.speed_m_s;
    v.vertical_speed_m_s = m.vertical_speed_m_s;
    v.surface_interval_s = m.surface_interval_h * 3600.0;
    v.surface_time_s = m.surface_time_min * 60.0;
    v.waypoint_radius_m = m.waypoint_radius_m;
    v.altitude_margin_m = m.altitude_margin_m;
    v.current_correction = current_correction;
    return v;
}


}  // namespace glidepath
