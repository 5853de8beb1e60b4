#include "replan/replanner.hpp"

#include <cmath>
#include <cstdio>

#include "replan/commanded_displacement.hpp"
#include "glidepath/assert.hpp"
#include "flight/glider_flight.hpp"
#include "search/region_margins.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

const char* replan_status_name(ReplanStatus status) {
    switch (status) {
        case ReplanStatus::planned: return "planned";
        case ReplanStatus::partial: return "partial";
        case ReplanStatus::kept: return "kept";
        case ReplanStatus::no_target_left: return "no_target_left";
        case ReplanStatus::bad_request: return "bad_request";
        case ReplanStatus::capacity_exceeded: return "capacity_exceeded";
        case ReplanStatus::internal_error: return "internal_error";
    }
    return "unknown";
}

namespace {

// The planning speeds tried, as fractions of the glider's, until the
// vehicle model flies the route to the target.
constexpr double kPlanningSpeedFactors[] = {1.0, 0.8, 0.65};
constexpr std::size_t kPlanningSpeedAttempts = sizeof kPlanningSpeedFactors / sizeof kPlanningSpeedFactors[0];

}  // namespace

namespace {

// The vehicle the plan's ETAs are predicted with, carrying `estimate_m_s`.
// A subordinate target short of the last counts as reached within the
// list's switching radius `goal_radius_m` (0: the plan's): the glider passes
// it and goes on; the last target needs the plan's waypoint radius.
VehicleModel plan_vehicle(const MissionPlanFile& plan, PlanePoint estimate_m_s, double goal_radius_m = 0.0) {
    VehicleModel vehicle;
    vehicle.goal_radius_m = goal_radius_m;
    vehicle.speed_m_s = plan.speed_m_s;
    vehicle.vertical_speed_m_s = plan.vertical_speed_m_s;
    vehicle.surface_interval_s = plan.surface_interval_s;
    vehicle.surface_time_s = plan.surface_time_s;
    vehicle.waypoint_radius_m = plan.waypoint_radius_m;
    vehicle.altitude_margin_m = plan.altitude_margin_m;
    vehicle.current_correction = plan.current_correction;
    vehicle.initial_estimate_m_s = estimate_m_s;
    vehicle.step_s = defaults::kPredictionStepS;  // as the host plan predicts
    vehicle.held_window_s = defaults::kPredictionHeldWindowS;
    return vehicle;
}

// The radius a target is reached within (plan_vehicle's `goal_radius_m`)
// by a list switching at `list_radius_m`: 0 (the plan's) for the last.
double passed_target_radius_m(bool final_target, double list_radius_m) {
    return final_target ? 0.0 : std::fmin(list_radius_m, kMaxPassedTargetRadiusM);
}

// The same for `result`'s target and list.
double goal_radius_for(const MissionPlanFile& plan, const ReplanResult& result) {
    const bool final_target = result.target_index + 1 >= static_cast<int>(plan.target_count);
    return passed_target_radius_m(final_target, result.list_when_wpt_dist_m);
}

}  // namespace

FlightSpread Replanner::kept_flight(const CurrentField& field, const MissionPlanFile& plan, const CurrentGotoList& current,
                                    PlanePoint fix, double now, PlanePoint target, PlanePoint estimate_m_s,
                                    double max_duration_s, bool final_target) {
    // Waypoints passed: a later one is nearer the fix than it is to that one.
    std::size_t first = 0;
    for (std::size_t k = 0; k + 1 < current.count; ++k) {
        for (std::size_t j = k + 1; j < current.count; ++j) {
            if (distance(fix, current.waypoints[j]) < distance(current.waypoints[k], current.waypoints[j])) first = k + 1;
        }
    }
    const FlightList list{current.waypoints + first, current.count - first, current.climb_to_m, current.dive_to_m,
                          current.waypoint_radius_m};
    const VehicleModel vehicle = plan_vehicle(plan, estimate_m_s, passed_target_radius_m(final_target, current.waypoint_radius_m));
    return predict_flight_spread(field, vehicle, plan.estimate_errors, fix, now, target, &list, 1, max_duration_s);
}

FlightSpread Replanner::flown_eta(const CurrentField& field, const MissionPlanFile& plan, const ReplanResult& result,
                                  PlanePoint fix, double now, PlanePoint target, PlanePoint estimate_m_s) {
    // The ETA as the glider flies the list (vehicle model), starting
    // with the DAC it measured as its estimate.
    const FlightList list{result.commanded, result.waypoint_count, result.climb_to_m, result.dive_to_m,
                          result.list_when_wpt_dist_m};
    const double ideal_s = result.ideal_eta_utc_s - now;
    return predict_flight_spread(field, plan_vehicle(plan, estimate_m_s, goal_radius_for(plan, result)), plan.estimate_errors,
                                 fix, now, target, &list, 1, 4.0 * ideal_s + 86400.0);
}

namespace {

// `result`'s ETA from `spread` (the ideal one where the exact flight does not arrive).
void take_flight(const FlightSpread& spread, double target_planned_utc_s, ReplanResult& result) {
    const FlightPrediction& flight = spread.exact;
    result.eta_flown = flight.arrived();
    result.flight_end = flight.end;
    result.eta_utc_s = flight.arrived() ? flight.arrival_utc_s : result.ideal_eta_utc_s;
    result.error_flights_arrived = spread.error_flights_arrived;
    result.eta_latest_utc_s = flight.arrived() ? spread.latest_arrival_utc_s : 0.0;
    result.lateness_s = result.eta_utc_s - target_planned_utc_s;
}

}  // namespace

bool Replanner::displace_commanded(const CurrentField& field, const MissionPlanFile& plan, PlanePoint fix, double now,
                                   PlanePoint target, PlanePoint estimate_m_s, ReplanResult& result,
                                   FlightSpread& spread) const {
    const std::size_t count = result.waypoint_count;
    const VehicleModel vehicle = plan_vehicle(plan, estimate_m_s, goal_radius_for(plan, result));
    const double max_s = 2.0 * (spread.exact.arrival_utc_s - now) + 86400.0;
    PlanePoint planned[kMaxReplanWaypoints], trial[kMaxReplanWaypoints], best[kMaxReplanWaypoints], passed_at[kMaxReplanWaypoints];
    for (std::size_t w = 0; w < count; ++w) {
        planned[w] = result.waypoints[w].position;
        trial[w] = result.commanded[w];
    }
    bool improved = false;
    const FlightList first{trial, count, result.climb_to_m, result.dive_to_m, result.list_when_wpt_dist_m};
    FlightPrediction flight = predict_flight(field, vehicle, fix, now, target, &first, 1, max_s, nullptr, passed_at);
    for (int iteration = 0; iteration < kDisplacementIterations; ++iteration) {
        if (displace_step(space_, planned, passed_at, count, flight.arrived(), trial).done()) break;
        const FlightList list{trial, count, result.climb_to_m, result.dive_to_m, result.list_when_wpt_dist_m};
        const FlightSpread candidate = predict_flight_spread(field, vehicle, plan.estimate_errors, fix, now, target, &list, 1,
                                                             max_s, nullptr, passed_at, &spread);
        flight = candidate.exact;
        if (flies_better(candidate, spread)) {
            spread = candidate;
            for (std::size_t w = 0; w < count; ++w) best[w] = trial[w];
            improved = true;
        }
    }
    if (!improved) return false;
    result.displaced_count = 0;
    for (std::size_t w = 0; w < count; ++w) {
        result.commanded[w] = best[w];
        if (distance(best[w], result.waypoints[w].position) > 0.0) ++result.displaced_count;
    }
    take_flight(spread, plan.targets[static_cast<std::size_t>(result.target_index)].planned_utc_s, result);
    return true;
}

void Replanner::take_route(const MissionPlanFile& plan, std::size_t found_count, bool refine, ReplanResult& result) {
    std::size_t count = planner_.smooth(space_, path_, found_count);
    // Off-lattice refinement where the fan was needed: across a current
    // faster than the glider the best track lies between lattice directions.
    if (refine) planner_.refine(space_, path_, count);
    const std::size_t wanted = static_cast<std::size_t>(plan.max_waypoints) + 1;  // plus the fix
    if (count > wanted && plan.extra_time_s > 0) count = planner_.reduce(space_, path_, count, wanted, plan.extra_time_s);
    // A list longer than the glider takes is flown in part: the next
    // surfacing replans the rest.
    result.waypoint_count = count - 1 < static_cast<std::size_t>(plan.max_waypoints) ? count - 1
                                                                                    : static_cast<std::size_t>(plan.max_waypoints);
    for (std::size_t w = 0; w < result.waypoint_count; ++w) {
        result.waypoints[w] = path_[w + 1];
        result.commanded[w] = path_[w + 1].position;
    }
    result.displaced_count = 0;
    result.ideal_eta_utc_s = path_[count - 1].arrival_utc_s;
    if (path_[1].profile_index >= 0) {
        result.climb_to_m = profiles_[static_cast<std::size_t>(path_[1].profile_index)].climb_to_m;
        result.dive_to_m = profiles_[static_cast<std::size_t>(path_[1].profile_index)].dive_to_m;
    }
}

std::size_t first_target_not_passed(PlanePoint fix, const PlanePoint* targets, std::size_t count) {
    std::size_t first = 0;
    for (std::size_t k = 0; k + 1 < count; ++k) {
        for (std::size_t j = k + 1; j < count; ++j) {
            if (distance(fix, targets[j]) < distance(targets[k], targets[j])) first = k + 1;
        }
    }
    return first;
}

ReplanResult Replanner::replan(const tile::Tile& tile, const MissionPlanFile& plan, const SurfacingState& state) {
    DacHistory history;
    return replan(tile, plan, state, history);
}

ReplanResult Replanner::replan(const tile::Tile& tile, const MissionPlanFile& plan, const SurfacingState& state,
                               DacHistory& history, const CurrentGotoList* current) {
    const TileCurrentModel forecast(tile, InterpolationMethods{}, max_current_m_s(tile));
    ReplanResult result = replan_through(tile, forecast, plan, state, history, current);
    result.sampled_beyond_window = forecast.sampled_beyond_window();
    // (The fallbacks' results are copies of earlier tries: the count, which
    // every copy keeps, says whether the bound ran out.)
    result.work_cut = result.work_cut || (plan.max_replan_expansions > 0 && result.expansions >= plan.max_replan_expansions);
    return result;
}

bool Replanner::search_target(const tile::TileHeader& h, const CurrentField& corrected, const MissionPlanFile& plan,
                              PlanePoint fix, double now, PlanePoint target, std::size_t k, bool final_target,
                              PlanePoint measured, ReplanResult& result, TargetSearch& search) {
    // The fix-target box plus the plan's margin; for the mission's last
    // target, where that holds no route, grown (region_margins.hpp)
    // before the target is given up: a current the glider cannot stem
    // may have set it outside the box, the way round lying wider.
    const double to_go_m = distance(fix, target);
    const std::size_t growth_steps = final_target ? kRegionGrowthSteps : 0;
    PlanePoint searched_min{}, searched_max{};  // the last area searched
    for (std::size_t growth = 0; growth <= growth_steps && !search.have_route; ++growth) {
        const double margin_m =
            growth == 0 ? plan.region_margin_m : grown_region_margin(plan.region_margin_m, to_go_m, growth - 1);
        // A decoded window that cuts this search's area short: the caller
        // decodes more of the tile and replans.
        if (window_cuts_area(h, margin_m, fix, target)) {
            result.sampled_beyond_window = true;
            return false;
        }
        const PlanRequest area_request = replan_request(h, plan, fix, target, now, margin_m);
        if (growth > 0 && area_request.region_min.x_m == searched_min.x_m && area_request.region_min.y_m == searched_min.y_m &&
            area_request.region_max.x_m == searched_max.x_m && area_request.region_max.y_m == searched_max.y_m) {
            break;  // the tile's edges: no wider than the last
        }
        searched_min = area_request.region_min;
        searched_max = area_request.region_max;
        // The ideal route first; when the glider's own steering cannot fly it
        // (a current close to its speed and a lagging estimate), the routes
        // of a slower glider, which keep clear of such currents.
        for (std::size_t attempt = 0; attempt < kPlanningSpeedAttempts; ++attempt) {
            PlanRequest request = area_request;
            request.travel.speed_m_s = plan.speed_m_s * kPlanningSpeedFactors[attempt];
            // The replan's work bound: what the searches before left of it.
            if (plan.max_replan_expansions > 0) {
                if (result.expansions >= plan.max_replan_expansions) {
                    result.work_cut = true;
                    return true;
                }
                request.max_expansions = plan.max_replan_expansions - result.expansions;
            }
            const SpaceStatus space_status = space_.build(corrected, request);
            if (space_status == SpaceStatus::capacity_exceeded) {
                result.status = ReplanStatus::capacity_exceeded;
                return false;
            }
            const PlanResult found = planner_.plan(space_, path_, path_capacity_);
            result.expansions += found.expansions;
            result.plan_status = found.status;
            if (found.status == PlanStatus::budget_exhausted && plan.max_replan_expansions > 0 &&
                result.expansions >= plan.max_replan_expansions) {
                result.work_cut = true;
            }
            if (found.status == PlanStatus::invalid_request) {
                result.status = ReplanStatus::bad_request;
                return false;
            }
            if (found.status == PlanStatus::internal_error) {
                result.status = ReplanStatus::internal_error;
                return false;
            }
            if (found.status == PlanStatus::capacity_exceeded) {
                result.status = ReplanStatus::capacity_exceeded;
                return false;
            }
            if (found.status == PlanStatus::impassable || found.waypoint_count < 2) break;  // grow, or the next target
            take_route(plan, found.waypoint_count, found.fan_vertices > 0, result);
            result.target_index = static_cast<int>(k);
            result.region_margin_m = margin_m;
            search.result_spread = flown_eta(corrected, plan, result, fix, now, target, measured);
            take_flight(search.result_spread, plan.targets[k].planned_utc_s, result);
            if (!search.have_route) search.first_spread = search.result_spread;
            result.status = found.status == PlanStatus::budget_exhausted ? ReplanStatus::partial : ReplanStatus::planned;
            const bool first_route = !search.have_route;
            search.have_route = true;
            if (result.eta_flown) break;
            if (first_route) search.first_try = result;
        }
    }
    return true;
}

ReplanResult Replanner::replan_through(const tile::Tile& tile, const TileCurrentModel& forecast, const MissionPlanFile& plan,
                                       const SurfacingState& state, DacHistory& history, const CurrentGotoList* current) {
    ReplanResult result;
    const tile::TileHeader& h = tile.header;
    // The parser guarantees these; a plan built another way must too.
    const auto internal_error = [&result]() {
        result.status = ReplanStatus::internal_error;
        return result;
    };
    GLIDEPATH_ASSERT(plan.target_count > 0 && plan.target_count <= kMaxTargets, return internal_error());
    GLIDEPATH_ASSERT(plan.max_waypoints >= 1 && static_cast<std::size_t>(plan.max_waypoints) <= kMaxReplanWaypoints,
                     return internal_error());
    GLIDEPATH_ASSERT(path_ != nullptr, return internal_error());  // setup() succeeded
    const TransverseMercator frame = tile_frame(h);
    const PlanePoint fix = frame.forward(GeoPoint{state.lat_deg, state.lon_deg});
    const double now = state.time_utc_s;

    if (forecast.seabed_depth_m(fix.x_m, fix.y_m) < 0.0) {  // outside the tile, or land
        result.status = ReplanStatus::bad_request;
        return result;
    }
    // The measured DAC is along the glider's axes; the tile's components are along x/y.
    const EastNorth measured_dac = surfacing_dac_east_north(state);
    const PlanePoint measured =
        frame.east_north_basis(GeoPoint{state.lat_deg, state.lon_deg}).to_plane(measured_dac.east, measured_dac.north);
    history.add(dive_from_state(state, plan), static_cast<std::size_t>(plan.dac_history_dives));
    result.estimate = estimate_forecast_error(forecast, frame, history, estimate_settings(plan), now);
    result.dac_delta_u_m_s = result.estimate.innovation_x_m_s;
    result.dac_delta_v_m_s = result.estimate.innovation_y_m_s;
    // The file's end, not a decoded window's; past it, the last currents held.
    const double forecast_end = usable_forecast_end_utc_s(
        h.forecast_end_utc_s > 0 ? static_cast<double>(h.forecast_end_utc_s) : forecast.last_time_utc_s(), now, plan);
    const DiveResidualField* field = nullptr;
    if (plan.dac_field && residual_field_ != nullptr) {
        residual_field_->build(result.estimate.dive_residuals, result.estimate.dive_residual_count, residual_field_scales(plan), now);
        if (!residual_field_->empty()) field = residual_field_;
    }
    const EstimatedField corrected(forecast, result.estimate, plan.dac_length_scale_m, plan.dac_time_scale_s, forecast_end, field);
    const double bound_speed = plan.speed_m_s + corrected.speed_bound_m_s();

    PlanePoint targets[kMaxTargets];
    for (std::size_t k = 0; k < plan.target_count; ++k) {
        targets[k] = frame.forward(GeoPoint{plan.targets[k].lat_deg, plan.targets[k].lon_deg});
    }
    const std::size_t last = plan.target_count - 1;
    const std::size_t first = first_target_not_passed(fix, targets, plan.target_count);

    for (std::size_t k = first; k <= last; ++k) {
        const double to_go_m = distance(fix, targets[k]);
        if (k < last) {
            const double earliest = now + to_go_m / bound_speed;
            if (to_go_m < plan.target_close_m) continue;                                     // close: aim further
            if (earliest > plan.targets[k].planned_utc_s + plan.lateness_tolerance_s) continue;  // cannot be met
            if (earliest > forecast_end) continue;                                           // beyond the forecast
        }
        TargetSearch search;
        if (!search_target(h, corrected, plan, fix, now, targets[k], k, k == last, measured, result, search)) return result;
        const ReplanResult& first_try = search.first_try;
        FlightSpread& result_spread = search.result_spread;
        const FlightSpread& first_spread = search.first_spread;
        if (!search.have_route) continue;  // impassable: try the next target
        if (!result.eta_flown) {
            fly_fallback_lists(corrected, plan, fix, now, targets[k], plan.targets[k].planned_utc_s, measured, first_try,
                               first_spread, result, result_spread);
        }
        // Re-tasked at every surfacing (as GENIoS was), the commanded points
        // can lead the glider's own steering onto the route.
        if (plan.commanded_waypoints && result.eta_flown) (void)displace_commanded(corrected, plan, fix, now, targets[k], measured, result, result_spread);
        // Held for a day: what else gets there; else, keep the list being
        // flown unless the new route is clearly earlier.
        result.progress = check_progress(history, frame, fix, now, targets[k], plan.speed_m_s);
        if (result.progress.held && respond_to_hold(h, forecast, corrected, forecast_end, plan, fix, now, targets, k, measured, result)) {
            return result;
        }
        keep_current_unless_beaten(corrected, plan, current, fix, now, targets[k], plan.targets[k].planned_utc_s, k == last,
                                   measured, result_spread, result);
        return result;
    }
    result.status = ReplanStatus::no_target_left;
    return result;
}

void Replanner::fly_fallback_lists(const CurrentField& corrected, const MissionPlanFile& plan, PlanePoint fix, double now,
                                   PlanePoint target, double target_planned_utc_s, PlanePoint measured,
                                   const ReplanResult& first_try, const FlightSpread& first_spread, ReplanResult& result,
                                   FlightSpread& result_spread) const {
    const std::uint64_t expansions = result.expansions;  // all attempts count
    result = first_try;
    result_spread = first_spread;
    result.expansions = expansions;
    // No route is flown to the target by the glider's own steering:
    // the target itself as the list (a pilot's goto), if that flight
    // arrives.
    // `candidate` flown; taken as the result if that flight arrives.
    const auto take_if_flown = [&](const ReplanResult& candidate) {
        const FlightSpread spread = flown_eta(corrected, plan, candidate, fix, now, target, measured);
        if (!spread.exact.arrived()) return false;
        result = candidate;
        result_spread = spread;
        take_flight(spread, target_planned_utc_s, result);
        return true;
    };
    ReplanResult direct = result;
    direct.waypoint_count = 1;
    direct.waypoints[0] = PlanWaypoint{target, result.ideal_eta_utc_s, result.waypoints[0].profile_index};
    direct.commanded[0] = target;
    direct.displaced_count = 0;
    (void)take_if_flown(direct);
    // Neither: the route, then the target, with the list switching
    // wider, so that a point missed in the current is passed on
    // rather than steered back to.
    for (const double radius_m : kWideListRadiiM) {
        if (result.eta_flown || radius_m <= plan.waypoint_radius_m) continue;
        const ReplanResult* const lists[] = {&first_try, &direct};
        for (const ReplanResult* candidate : lists) {
            ReplanResult wide = *candidate;
            wide.list_when_wpt_dist_m = radius_m;
            wide.expansions = expansions;
            if (take_if_flown(wide)) break;
        }
    }
    // Still none, where the target lies in a current the glider
    // cannot stem: approach it from upstream, as a pilot aims off, by
    // a point the current then carries it from onto the target.
    const double depth_m = 0.5 * (direct.climb_to_m + direct.dive_to_m);
    const CurrentSample at_target = corrected.sample(target.x_m, target.y_m, depth_m, direct.ideal_eta_utc_s);
    for (const double lead_s : kUpstreamLeadS) {
        if (result.eta_flown || !has_current(at_target.status)) break;
        const PlanePoint aim{target.x_m - lead_s * at_target.u_m_s, target.y_m - lead_s * at_target.v_m_s};
        if (distance(aim, target) <= plan.waypoint_radius_m) break;  // no current to speak of there
        if (space_.segment_block(fix, aim) != NavigabilityBlock::none ||
            space_.segment_block(aim, target) != NavigabilityBlock::none) {
            continue;
        }
        ReplanResult upstream = direct;
        upstream.waypoint_count = 2;
        upstream.waypoints[1] = direct.waypoints[0];
        upstream.waypoints[0] = PlanWaypoint{aim, now + 0.5 * (direct.ideal_eta_utc_s - now), direct.waypoints[0].profile_index};
        upstream.commanded[0] = aim;
        upstream.commanded[1] = target;
        for (const double aim_radius_m : kUpstreamAimRadiiM) {
            upstream.list_when_wpt_dist_m = aim_radius_m;
            if (take_if_flown(upstream)) break;
        }
    }
}

void Replanner::keep_current_unless_beaten(const CurrentField& corrected, const MissionPlanFile& plan, const CurrentGotoList* current,
                                           PlanePoint fix, double now, PlanePoint target, double target_planned_utc_s,
                                           bool final_target, PlanePoint measured, const FlightSpread& result_spread,
                                           ReplanResult& result) {
    if (current != nullptr && current->count > 0) {
        const double horizon_s = result.eta_flown ? 2.0 * (result.eta_utc_s - now) + 86400.0 : 4.0 * (result.ideal_eta_utc_s - now) + 86400.0;
        const FlightSpread kept = kept_flight(corrected, plan, *current, fix, now, target, measured, horizon_s, final_target);
        if (kept.exact.arrived()) {
            result.kept_eta_utc_s = kept.exact.arrival_utc_s;
            // Replaced only by a route that flies better with the glider's
            // estimate errors too, its latest arrival earlier by the margin.
            const double margin_s = std::fmax(kReplaceMarginS, kReplaceMarginFraction * (kept.exact.arrival_utc_s - now));
            if (!result.eta_flown || !flies_better(result_spread, kept, margin_s)) {
                result.status = ReplanStatus::kept;
                take_flight(kept, target_planned_utc_s, result);
            }
        } else if (!result.eta_flown && !result.progress.held) {
            // Neither the list being flown nor a new route is flown to the
            // target by the vehicle model: a new list would only be a
            // different guess, so the glider keeps its list (and the
            // Iridium call is saved). Unless the watch finds it held: the
            // list being flown has not got it nearer in a day, and the new
            // route, through the forecast as the dives corrected it, is
            // the better guess.
            result.status = ReplanStatus::kept;
        }
    }
}

}  // namespace glidepath
