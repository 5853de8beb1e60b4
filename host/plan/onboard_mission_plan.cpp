#include "plan/onboard_mission_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "common/input_error.hpp"

namespace glidepath {

namespace {
constexpr double kMaxForecastHoldS = 365 * 86400.0;  // the plan file key's upper bound (onboard/replan/replan_inputs.cpp)
}  // namespace

MissionPlanFile onboard_mission_plan(const PlannedMission& plan) {
    const Mission& m = plan.mission;
    MissionPlanFile file;
    file.speed_m_s = m.speed_m_s;
    file.dive = m.dive;
    file.altitude_margin_m = m.altitude_margin_m;
    file.min_dive_depth_m = m.min_dive_depth_m;
    file.lattice_spacing_m = *m.lattice_spacing_m;
    file.stencil_radius = m.stencil_radius.value_or(defaults::kStencilRadius);
    file.max_waypoints = m.max_waypoints_per_list;
    file.waypoint_radius_m = m.waypoint_radius_m;
    file.vertical_speed_m_s = m.vertical_speed_m_s;
    file.surface_interval_s = m.surface_interval_h * 3600.0;
    file.surface_time_s = m.surface_time_min * 60.0;
    file.current_correction = plan.current_correction;
    file.estimate_errors = m.estimate_errors;  // the error flights on board fly what the plan's did
    if (plan.forecast_one_step) {
        // A steady forecast (one time step) is as good, or as bad, at any
        // time: held for the whole mission.
        file.forecast_hold_s = kMaxForecastHoldS;
    } else if (plan.forecast_held_from_waypoint && !plan.route.empty()) {
        // The plan held the forecast's last currents past its end: the
        // replanner may hold them as long, and as long again (a glider late
        // on its plan), plus a day.
        const double held_s = std::max(0.0, plan.route.back().plan.arrival_utc_s - plan.forecast_end_utc_s);
        file.forecast_hold_s = std::min(kMaxForecastHoldS, 2.0 * held_s + 86400.0);
    }
    if (plan.subordinate_targets.size() > kMaxTargets) {
        throw InputError("the mission has " + std::to_string(plan.subordinate_targets.size()) +
                         " subordinate targets; the onboard mission plan holds at most " + std::to_string(kMaxTargets) +
                         " (raise subordinate_target_spacing_km)");
    }
    for (const RouteWaypoint& t : plan.subordinate_targets) {
        file.targets[file.target_count++] = MissionTarget{t.geo.lat_deg, t.geo.lon_deg, t.plan.arrival_utc_s};
    }
    if (plan.coastline.used) {
        file.coastline_clearance_m = plan.coastline.clearance_m;
        file.coastline_tolerance_m = plan.coastline.tolerance_m;
        std::snprintf(file.coastline_source, sizeof file.coastline_source, "%s", plan.coastline.source_word.c_str());
        file.coastline_points = plan.coastline.plane_points.size();
        file.coastline_lines = plan.coastline.line_count();
    }
    return file;
}

std::string onboard_mission_plan_text(const PlannedMission& plan) {
    // The coastline goes with the plan: the replanner keeps the same clearance.
    std::vector<GeoPoint> points;
    for (const GeoPosition& g : plan.coastline.geo_points) points.push_back(GeoPoint{g.lat_deg, g.lon_deg});
    std::vector<std::uint32_t> starts = plan.coastline.line_starts;
    GeoPolylines coast{points.data(), points.size(), starts.data(), plan.coastline.line_count(), points.size(),
                         plan.coastline.line_count()};
    // So do the restricted areas: no replan routes through one.
    std::vector<GeoPoint> area_points;
    std::vector<std::uint32_t> area_starts{0};
    for (const NamedPolygon& polygon : plan.mission.restricted_areas) {
        for (const GeoPosition& g : polygon.vertices) area_points.push_back(GeoPoint{g.lat_deg, g.lon_deg});
        area_starts.push_back(static_cast<std::uint32_t>(area_points.size()));
    }
    const GeoPolylines areas{area_points.data(), area_points.size(), area_starts.data(), area_starts.size() - 1,
                             area_points.size(), area_starts.size() - 1};
    std::vector<char> text(4096 + 64 * kMaxTargets + 40 * (points.size() + area_points.size()) + 32 * (coast.line_count + areas.line_count));
    const std::size_t size = format_mission_plan(onboard_mission_plan(plan), text.data(), text.size(),
                                                 plan.coastline.used ? &coast : nullptr, &areas);
    if (size == 0) throw InternalError("the mission plan text does not fit its buffer");
    return std::string(text.data(), size);
}

}  // namespace glidepath
