#include "sim/mission_simulation.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <sstream>
#include <string>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "plan/onboard_mission_plan.hpp"
#include "replan/replanner.hpp"
#include "sim/coastline_grounding.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

double plan_or_zero(const std::optional<double>& seconds) { return seconds ? *seconds : 0.0; }

std::vector<GotoPlan> goto_plans(const PlannedMission& plan) {
    std::vector<GotoPlan> lists;
    for (const GotoList& list : plan.goto_lists) {
        GotoPlan g;
        for (const RouteWaypoint& w : list.waypoints) g.waypoints.push_back(w.steered_position());
        g.climb_to_m = list.climb_to_m;
        g.dive_to_m = list.dive_to_m;
        g.waypoint_radius_m = plan.switch_radius_m();
        lists.push_back(g);
    }
    return lists;
}

// The glider the mission describes (the plans assume the same), with `model`'s errors and steps.
GliderModel harness_glider(const GliderModel& model, const Mission& mission) {
    GliderModel glider = model;
    glider.speed_m_s = mission.speed_m_s;
    glider.waypoint_radius_m = mission.waypoint_radius_m;
    glider.goal_radius_m = mission.waypoint_radius_m;
    glider.surface_interval_s = mission.surface_interval_h * 3600.0;
    glider.surface_drift_s = mission.surface_time_min * 60.0;
    glider.vertical_speed_m_s = mission.vertical_speed_m_s;
    return glider;
}

// A surfacing as a science computer reports it to glidepath-onboard (state.txt).
SurfacingState surfacing_state(const SurfacingReport& report, const TransverseMercator& frame) {
    const double t = report.t_utc_s;
    SurfacingState state;
    state.time_utc_s = t;
    const GeoPoint g = frame.inverse(report.fix);
    state.lat_deg = g.lat_deg;
    state.lon_deg = g.lon_deg;
    // Plane components back to east/north, then along the glider's own axes
    // as a Slocum reports them (its GPS's magnetic variation 0 here); the
    // replanner turns them back.
    const EastNorth dac = frame.east_north_basis(g).to_east_north(report.dac_u_m_s, report.dac_v_m_s);
    const EastNorth along_axes = east_north_to_glider_axes(g.lat_deg, g.lon_deg, 0.0, dac.east, dac.north);
    state.water_vx_m_s = along_axes.east;
    state.water_vy_m_s = along_axes.north;
    // The dive, as a science computer reports it.
    const GeoPoint previous = frame.inverse(report.previous_fix);
    state.has_previous_fix = report.previous_fix_utc_s < t;
    state.previous_time_utc_s = report.previous_fix_utc_s;
    state.previous_lat_deg = previous.lat_deg;
    state.previous_lon_deg = previous.lon_deg;
    state.has_dr_time = report.underwater_s > 0.0;
    state.dr_time_s = report.underwater_s;
    state.has_profile = report.dive_to_m > report.climb_to_m;
    state.climb_to_m = report.climb_to_m;
    state.dive_to_m = report.dive_to_m;
    return state;
}

// The replan's line in surfacings.csv: its status, ETA and estimate.
std::string replan_note(const ReplanResult& r, double t, const MissionPlanFile& plan_file) {
    const ForecastErrorEstimate& e = r.estimate;
    char line[480];
    std::snprintf(line, sizeof line,
                  "%s target=%d eta_h=%.1f%s eta_latest_h=%.1f displaced=%zu list_when_wpt_dist=%.0f kept_eta_h=%.1f bias=%.3f,%.3f amplitude=%.2f lag_h=%.2f shift_km=%.1f,%.1f residual=%.3f,%.3f tide_m2=%.3f tide_k1=%.3f dives=%zu rejected=%zu%s",
                  replan_status_name(r.status), r.target_index + 1, (r.eta_utc_s - t) / 3600.0, r.eta_flown ? "" : "(ideal)",
                  r.eta_flown ? (r.eta_latest_utc_s - t) / 3600.0 : -1.0, r.displaced_count,
                  r.list_when_wpt_dist_m > 0.0 ? r.list_when_wpt_dist_m : plan_file.waypoint_radius_m,
                  r.kept_eta_utc_s > 0 ? (r.kept_eta_utc_s - t) / 3600.0 : -1.0, e.bias_x_m_s, e.bias_y_m_s, e.amplitude,
                  e.lag_s / 3600.0, e.shift_x_m / 1000.0, e.shift_y_m / 1000.0, e.residual_x_m_s, e.residual_y_m_s,
                  e.tides[0].amplitude_bound_m_s(), e.tides[1].amplitude_bound_m_s(), e.dives_used, e.dives_rejected, e.newest_rejected ? " newest_dac=rejected" : "");
    std::string note = line;
    if (r.region_margin_m > plan_file.region_margin_m) {
        note += " region_grown_km=" + std::to_string(static_cast<int>(std::lround(r.region_margin_m / 1000.0)));
    }
    note += " expansions=" + std::to_string(r.expansions);
    if (r.work_cut) note += " work_cut=yes";
    if (r.progress.held) note += std::string(" held=") + held_action_name(r.held_action);
    // No target: the replan's ETA fields mean nothing (the binary reports
    // only that no reachable target is left); what was searched, and
    // whether the work bound ended it, does.
    if (r.status == ReplanStatus::no_target_left) {
        char searched[96];
        std::snprintf(searched, sizeof searched, " (amplitude=%.2f expansions=%llu%s)", e.amplitude,
                      static_cast<unsigned long long>(r.expansions), r.work_cut ? " work_cut=yes" : "");
        note = std::string("no_target_left: no reachable subordinate target left") + searched;
    }
    return note;
}

// (c)'s replanner, fed what glidepath-onboard is fed: the plan's mission plan
// text (its coastline and restricted areas too), each surfacing's state and
// the dive history it keeps between surfacings.
class HarnessReplanner {
public:
    HarnessReplanner(const LoadedTile& forecast, const PlannedMission& forecast_plan);
    // The new list after `report`'s surfacing (nullopt: keep flying the old one); `note` says why.
    std::optional<GotoPlan> replan(const SurfacingReport& report, PlanePoint goal, std::string& note);

private:
    const LoadedTile& forecast_;
    const TransverseMercator frame_;
    MissionPlanFile plan_file_;
    std::vector<GeoPoint> coast_geo_, area_geo_;
    std::vector<std::uint32_t> coast_starts_, area_starts_;
    std::vector<std::uint8_t> memory_;
    Replanner replanner_;
    std::vector<PlanePoint> coast_plane_, area_plane_;
    Coastline replan_coast_{};
    std::vector<RestrictedArea> replan_areas_;
    DacHistory history_;  // what glidepath-onboard keeps in replan.dac_history between surfacings
};

HarnessReplanner::HarnessReplanner(const LoadedTile& forecast, const PlannedMission& forecast_plan)
    : forecast_(forecast), frame_(tile_frame(forecast.tile.header)) {
    const std::string plan_text = onboard_mission_plan_text(forecast_plan);
    coast_geo_.resize(forecast_plan.coastline.plane_points.size());
    coast_starts_.resize(forecast_plan.coastline.line_count() + 1);
    GeoPolylines coast_lines{coast_geo_.data(), coast_geo_.size(), coast_starts_.data(), forecast_plan.coastline.line_count()};
    area_geo_.resize(plan_text.size() / 8 + 1);
    area_starts_.resize(forecast_plan.mission.restricted_areas.size() + 1);
    GeoPolylines area_lines{area_geo_.data(), area_geo_.size(), area_starts_.data(), forecast_plan.mission.restricted_areas.size()};
    const ParseError parsed = parse_mission_plan(plan_text.data(), plan_text.size(), plan_file_, &coast_lines, &area_lines);
    if (!parsed.ok()) throw InternalError(std::string("the mission plan text does not parse: ") + parsed.what);
    memory_.resize(Replanner::required_bytes(plan_file_));
    if (replanner_.setup(memory_.data(), memory_.size(), plan_file_) != Status::ok) throw InternalError("replanner set-up failed");
    // As glidepath-onboard does: the plan file's coastline into the tile's plane.
    for (std::size_t k = 0; k < coast_lines.point_count; ++k) coast_plane_.push_back(frame_.forward(coast_geo_[k]));
    replan_coast_ = Coastline{coast_plane_.data(), coast_starts_.data(), coast_lines.line_count,
                              plan_file_.coastline_clearance_m + plan_file_.coastline_tolerance_m};
    if (coast_lines.line_count > 0) replanner_.set_coastline(&replan_coast_);
    for (std::size_t k = 0; k < area_lines.point_count; ++k) area_plane_.push_back(frame_.forward(area_geo_[k]));
    for (std::size_t a = 0; a < area_lines.line_count; ++a) {
        replan_areas_.push_back(RestrictedArea{area_plane_.data() + area_starts_[a], area_starts_[a + 1] - area_starts_[a]});
    }
    replanner_.set_restricted_areas(replan_areas_.data(), replan_areas_.size());
}

std::optional<GotoPlan> HarnessReplanner::replan(const SurfacingReport& report, PlanePoint goal, std::string& note) {
    const double t = report.t_utc_s;
    const tile::TileHeader& fh = forecast_.tile.header;
    const SurfacingState state = surfacing_state(report, frame_);
    if (t > static_cast<double>(forecast_.tile.times_utc_s[fh.nt - 1]) + plan_file_.forecast_hold_s) {
        note = "stale tile: not replanned";
        return std::nullopt;  // as the binary refuses it: keep flying the old list
    }
    std::vector<PlanePoint> flying;  // the rest of what the glider would fly without a new list
    for (const PlanePoint& w : report.remaining_waypoints) {
        if (flying.size() < kMaxReplanWaypoints) flying.push_back(w);
    }
    const CurrentGotoList current{flying.data(), flying.size(), report.climb_to_m, report.dive_to_m, report.waypoint_radius_m};
    const ReplanResult r = replanner_.replan(forecast_.tile, plan_file_, state, history_, flying.empty() ? nullptr : &current);
    note = replan_note(r, t, plan_file_);
    if (r.status != ReplanStatus::planned && r.status != ReplanStatus::partial) return std::nullopt;  // kept, or none
    GotoPlan fresh;
    for (std::size_t k = 0; k < r.waypoint_count; ++k) fresh.waypoints.push_back(r.commanded[k]);
    fresh.climb_to_m = r.climb_to_m;
    fresh.dive_to_m = r.dive_to_m;
    fresh.waypoint_radius_m = r.list_when_wpt_dist_m;
    // After the list, head for the goal (the next surfacing replans).
    if (r.target_index + 1 < static_cast<int>(plan_file_.target_count)) fresh.waypoints.push_back(goal);
    return fresh;
}

}  // namespace

MissionSimulation simulate_mission(const LoadedTile& forecast, const LoadedTile& truth, const Mission& mission,
                                   const GliderModel& model, double max_duration_s,
                                   const SimulationProgress& progress) {
    const tile::TileHeader& fh = forecast.tile.header;
    const tile::TileHeader& th = truth.tile.header;
    if (fh.projection_lat0_deg != th.projection_lat0_deg || fh.projection_lon0_deg != th.projection_lon0_deg) {
        throw InputError("the truth and the forecast tiles have different frames (lat0/lon0); make both for the same region");
    }
    MissionSimulation sim;
    const auto started = std::chrono::steady_clock::now();
    const MissionField forecast_field(forecast, mission), truth_field(truth, mission);
    // The two host plans are independent: made side by side. A forecast
    // that admits no route is not launched: (b) and (c) do not arrive.
    std::future<PlannedMission> truth_planning =
        std::async(std::launch::async, [&] { return plan_mission(truth, truth_field, mission); });
    std::optional<PlannedMission> forecast_plan;
    std::string forecast_refusal;
    try {
        forecast_plan = plan_mission(forecast, forecast_field, mission);
    } catch (const NoRouteError& error) {
        forecast_refusal = std::string("not launched: the forecast admits no route (") + error.what() + ")";
    }
    PlannedMission truth_plan = truth_planning.get();  // moved out of the future: its pointers need relinking
    if (forecast_plan) relink(*forecast_plan);
    relink(truth_plan);
    sim.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // The forecast's plan gives the frame, dives and coastline; without one, the truth's (the same mission's).
    const PlannedMission& framing = forecast_plan ? *forecast_plan : truth_plan;
    sim.depart_utc_s = framing.request.depart_utc_s;
    const PlanePoint start = framing.request.start, goal = framing.request.goal;
    // The truth runs aground on the coastline the plans keep clear of.
    const CoastlineGroundedField grounded(truth_field.field(), framing.coastline_view);
    const CurrentField& ocean = framing.coastline.used ? static_cast<const CurrentField&>(grounded) : truth_field.field();

    const GliderModel glider = harness_glider(model, mission);
    const std::vector<GotoPlan> planned = goto_plans(framing);
    // The straight line: to each target in turn (a pilot's list), then the goal.
    GotoPlan straight{{}, planned.front().climb_to_m, planned.front().dive_to_m};
    for (const GeoPosition& g : mission.via) straight.waypoints.push_back(tile_frame(fh).forward(GeoPoint{g.lat_deg, g.lon_deg}));
    straight.waypoints.push_back(goal);
    const double planned_s = forecast_plan ? forecast_plan->route.back().plan.arrival_utc_s - sim.depart_utc_s : 0.0;
    SimulationOutcome not_launched;
    not_launched.stop_reason = forecast_refusal;

    // (c): the onboard replanner, fed what the binary is fed.
    std::optional<HarnessReplanner> harness;
    if (forecast_plan) harness.emplace(forecast, *forecast_plan);
    std::size_t replans_so_far = 0;
    const ReplanCallback replan = [&](const SurfacingReport& report, std::string& note) -> std::optional<GotoPlan> {
        if (progress) progress(report.t_utc_s - sim.depart_utc_s, replans_so_far++);
        return harness->replan(report, goal, note);
    };
    // Each plan is flown with the current correction it says to set; the
    // straight line with correction on, as a pilot would fly it.
    GliderModel straight_glider = glider, forecast_glider = glider, truth_glider = glider;
    straight_glider.current_correction = true;
    forecast_glider.current_correction = framing.current_correction;
    truth_glider.current_correction = truth_plan.current_correction;
    // (c), the long one, flies on its own thread beside (a), (b) and (d).
    std::future<SimulationOutcome> replanned = std::async(std::launch::async, [&] {
        if (!forecast_plan) return not_launched;
        return simulate_glider(ocean, forecast_glider, start, sim.depart_utc_s, goal, planned, replan, max_duration_s);
    });
    sim.scenarios.push_back({"(a) straight line, current correction",
                             simulate_glider(ocean, straight_glider, start, sim.depart_utc_s, goal, {straight}, nullptr,
                                             max_duration_s),
                             forecast_plan ? plan_or_zero(forecast_plan->straight_line_flown_s) : 0.0});
    sim.scenarios.push_back({"(b) host plan, no replanning",
                             forecast_plan ? simulate_glider(ocean, forecast_glider, start, sim.depart_utc_s, goal, planned,
                                                             nullptr, max_duration_s)
                                           : not_launched,
                             planned_s});
    const SimulationOutcome truth_flown = simulate_glider(ocean, truth_glider, start, sim.depart_utc_s, goal,
                                                          goto_plans(truth_plan), nullptr, max_duration_s);
    sim.scenarios.push_back({"(c) host plan, onboard replanning", replanned.get(), planned_s});
    sim.scenarios.push_back({"(d) plan made with the truth", truth_flown,
                             truth_plan.route.back().plan.arrival_utc_s - sim.depart_utc_s});
    sim.scenarios_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() - sim.planning_s;
    return sim;
}

std::string simulation_table(const MissionSimulation& simulation) {
    std::ostringstream out;
    char line[400];
    std::snprintf(line, sizeof line, "%-40s %-13s %-13s %10s %10s %7s %12s %11s %8s\n", "scenario", "travel time", "planned",
                  "track km", "surfacings", "replans", "replan cpu s", "worst s", "held h");
    out << line;
    for (const ScenarioResult& s : simulation.scenarios) {
        const SimulationOutcome& o = s.outcome;
        std::snprintf(line, sizeof line, "%-40s %-13s %-13s %10.2f %10zu %7zu %12.3f %11.3f %8.1f%s\n", s.name.c_str(),
                      o.arrived ? format_duration(o.arrival_utc_s - simulation.depart_utc_s).c_str() : "not arrived",
                      s.planned_travel_s > 0 ? format_duration(s.planned_travel_s).c_str() : "-", o.ground_track_m / 1000.0,
                      o.surfacings, o.replans, o.replan_compute_s, o.max_replan_compute_s, o.longest_held_s / 3600.0,
                      o.arrived ? "" : ("  (" + o.stop_reason + ")").c_str());
        out << line;
    }
    std::snprintf(line, sizeof line, "host planning (both plans, side by side) %.3f s wall; flying the four scenarios %.3f s wall "
                                     "(worst s: the longest replan, wall; held h: the longest stretch every day of which made "
                                     "good under a tenth of the glider's speed toward the goal)\n",
                  simulation.planning_s, simulation.scenarios_s);
    out << line;
    return out.str();
}

}  // namespace glidepath
