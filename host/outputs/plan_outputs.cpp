#include "outputs/plan_outputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/utc_time.hpp"
#include "common/input_error.hpp"
#include "outputs/plan_map.hpp"
#include "outputs/plan_page.hpp"
#include "plan/pilot_goto_list.hpp"
#include "base/gliderdos_files.hpp"
#include "plan/onboard_mission_plan.hpp"

namespace glidepath {

namespace {

std::string iso(double utc_s) { return format_iso8601_utc(static_cast<std::int64_t>(std::llround(utc_s))); }

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

const char* choice_name(ProfileChoice choice) {
    return choice == ProfileChoice::fastest ? "fastest" : "deepest";
}

// A route waypoint: where and when the glider will be; `commanded`, where
// its goto list points it to be carried there (only where displaced).
nlohmann::json waypoint_json(const RouteWaypoint& w, double depart_utc_s) {
    nlohmann::json json = {{"lat", w.geo.lat_deg},
            {"lon", w.geo.lon_deg},
            {"x_m", w.plan.position.x_m},
            {"y_m", w.plan.position.y_m},
            {"time", iso(w.plan.arrival_utc_s)},
            {"elapsed_s", w.plan.arrival_utc_s - depart_utc_s},
            {"ideal_elapsed_s", w.ideal_arrival_utc_s - depart_utc_s},
            {"climb_to_m", w.climb_to_m},
            {"dive_to_m", w.dive_to_m}};
    if (w.commanded) {
        json["commanded"] = {{"lat", w.commanded->lat_deg},
                             {"lon", w.commanded->lon_deg},
                             {"offset_m", std::hypot(w.commanded_position.x_m - w.plan.position.x_m,
                                                     w.commanded_position.y_m - w.plan.position.y_m)}};
    }
    return json;
}

// Error flight `e`'s travel time (null: it does not arrive).
nlohmann::json error_travel_time(const PlannedMission& plan, std::size_t e) {
    const double arrival = plan.flight_spread.error_arrival_utc_s[e];
    return arrival > 0.0 ? nlohmann::json(arrival - plan.request.depart_utc_s) : nlohmann::json();
}

// plan.json's "flight": the plan flown by the glider's own rule, exactly and with its estimate errors.
nlohmann::json flight_json(const PlannedMission& plan) {
    const Mission& m = plan.mission;
    const double depart = plan.request.depart_utc_s;
    const double ideal_arrival = plan.route.back().ideal_arrival_utc_s;
    return {
        {"model", "the glider's own rule (onboard/flight/glider_flight.hpp): surfacing every surface_interval_h and at each "
                  "list end for surface_time_min, drifting; steering by the last dive's depth-averaged current"},
        {"arrived", plan.flight.arrived()},
        {"end", flight_end_name(plan.flight.end)},
        {"surfacings", plan.flight.surfacings},
        {"time_under_way_s", plan.flight.under_way_s},
        {"track_over_ground_m", plan.flight.track_length_m},
        {"current_correction", plan.current_correction},
        {"u_use_current_correction", plan.current_correction ? 1 : 0},
        {"list_when_wpt_dist_m", plan.switch_radius_m()},
        {"goal_radius_m", m.waypoint_radius_m},
        {"surface_interval_h", m.surface_interval_h},
        {"surface_time_min", m.surface_time_min},
        {"vertical_speed_m_s", m.vertical_speed_m_s},
        {"speed_m_s", m.speed_m_s},
        {"speed_from", m.speed_source},
        {"with_estimate_errors",
         {{"model", "the same flight with the glider's own estimate errors: dead-reckoning speed +" +
                        fixed(100 * m.estimate_errors.dr_speed_error_fraction, 1) + "% and compass +" +
                        fixed(m.estimate_errors.compass_bias_deg, 1) + " degrees, then -" +
                        fixed(100 * m.estimate_errors.dr_speed_error_fraction, 1) + "% and -" +
                        fixed(m.estimate_errors.compass_bias_deg, 1) + " degrees; " +
                        fixed(100 * m.estimate_errors.surface_drift_in_dac_fraction, 0) +
                        "% of each surfacing's drift in its DAC"},
          {"errors_from", m.estimate_errors_source},
          {"dr_speed_error_fraction", m.estimate_errors.dr_speed_error_fraction},
          {"compass_bias_deg", m.estimate_errors.compass_bias_deg},
          {"surface_drift_in_dac_fraction", m.estimate_errors.surface_drift_in_dac_fraction},
          {"flights_arrived", plan.flight_spread.error_flights_arrived},
          {"flights", 2},
          {"travel_times_s", {error_travel_time(plan, 0), error_travel_time(plan, 1)}},
          {"latest_travel_time_s", plan.flight.arrived() ? nlohmann::json(plan.flight_spread.latest_arrival_utc_s - depart)
                                                         : nlohmann::json()}}},
        {"waypoints_commanded_displaced",
         std::count_if(plan.route.begin(), plan.route.end(), [](const RouteWaypoint& w) { return w.commanded.has_value(); })},
        {"ideal_travel_time_s", ideal_arrival - depart},
        {"ideal_travel_time", format_duration(ideal_arrival - depart)}};
}

// plan.json's "settings": what the plan was asked and planned with.
nlohmann::json settings_json(const PlannedMission& plan) {
    const Mission& m = plan.mission;
    const double depart = plan.request.depart_utc_s;
    nlohmann::json areas = nlohmann::json::array(), profiles = nlohmann::json::array();
    for (const NamedPolygon& area : m.restricted_areas) {
        nlohmann::json vertices = nlohmann::json::array();
        for (const GeoPosition& g : area.vertices) vertices.push_back({g.lat_deg, g.lon_deg});
        areas.push_back({{"name", area.name}, {"polygon", vertices}});
    }
    for (std::size_t k = 0; k < plan.profiles.size(); ++k) {
        profiles.push_back({{"climb_to_m", plan.profiles[k].climb_to_m}, {"dive_to_m", plan.profiles[k].dive_to_m}});
    }
    return {{"start", {m.start->lat_deg, m.start->lon_deg}},
          {"goal", {m.goal->lat_deg, m.goal->lon_deg}},
          {"depart", iso(depart)},
          {"speed_m_s", m.speed_m_s},
          {"dive",
           {{"min_depth_m", m.dive.min_depth_m},
            {"max_depth_m", m.dive.max_depth_m},
            {"max_climb_to_m", m.dive.max_climb_to_m},
            {"min_amplitude_m", m.dive.min_amplitude_m},
            {"climb_to_levels", m.dive.climb_to_levels},
            {"dive_to_levels", m.dive.dive_to_levels},
            {"altitude_margin_m", m.altitude_margin_m},
            {"choice", choice_name(m.profile_choice)},
            {"deep_margin", m.deep_margin_fraction},
            {"min_dive_depth_m", m.min_dive_depth_m},
            {"profiles", profiles}}},
          {"graph",
           {{"spacing_m", plan.request.lattice_spacing_m},
            {"stencil_radius", plan.request.stencil_radius},
            {"directions", fixed_stencil_directions(plan.request.stencil_radius)},
            {"algorithm", m.algorithm == SearchAlgorithm::astar ? "astar" : "dijkstra"},
            {"max_compute_s", m.max_compute_s},
            {"search_weight", plan.request.search_weight}}},
          {"interpolation",
           {{"horizontal", resample_method_name(m.horizontal)},
            {"depth", axis_method_name(m.depth_method)},
            {"time", axis_method_name(m.time_method)},
            {"model", plan.field_description}}},
          {"region",
           {{"min_x_m", plan.request.region_min.x_m},
            {"min_y_m", plan.request.region_min.y_m},
            {"max_x_m", plan.request.region_max.x_m},
            {"max_y_m", plan.request.region_max.y_m},
            {"margin_km", m.region_margin_km},
            {"given", m.region.has_value()}}},
          {"restricted_areas", areas},
          {"travel", {{"step_m", plan.request.travel.step_m}, {"step_s", plan.request.travel.step_s},
                      {"segment_fraction", plan.request.travel.segment_fraction}}},
          {"output",
           {{"waypoint_radius_m", m.waypoint_radius_m},
            {"subordinate_target_spacing_km", m.subordinate_target_spacing_km},
            {"max_waypoints_per_list", m.max_waypoints_per_list},
            {"extra_time_for_fewer_waypoints_s", m.extra_time_for_fewer_waypoints_s}}}};
}

// plan.json's "coastline": which was used and how, or why none was.
nlohmann::json coastline_json(const PlannedMission& plan) {
    return plan.coastline.used
             ? nlohmann::json{{"used", true},
                              {"source", "GSHHG"},
                              {"version", plan.coastline.version},
                              {"resolution", std::string(1, plan.coastline.resolution)},
                              {"file", plan.coastline.path},
                              {"clearance_m", plan.coastline.clearance_m},
                              {"simplified_to_m", plan.coastline.tolerance_m},
                              {"lines", plan.coastline.line_count()},
                              {"points", plan.coastline.plane_points.size()},
                              {"points_read", plan.coastline.points_read}}
             : nlohmann::json{{"used", false}, {"why", plan.coastline.description}};
}

std::string plan_json(const PlannedMission& plan, const PlanContext& context) {
    const double depart = plan.request.depart_utc_s;
    nlohmann::json waypoints = nlohmann::json::array(), targets = nlohmann::json::array(), lists = nlohmann::json::array();
    for (const RouteWaypoint& w : plan.route) waypoints.push_back(waypoint_json(w, depart));
    for (const RouteWaypoint& t : plan.subordinate_targets) {
        targets.push_back({{"lat", t.geo.lat_deg}, {"lon", t.geo.lon_deg}, {"time", iso(t.plan.arrival_utc_s)},
                           {"elapsed_s", t.plan.arrival_utc_s - depart}});
    }
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        lists.push_back({{"file", "goto_l" + std::to_string(10 + k) + ".ma"},
                         {"yo_file", "yo" + std::to_string(10 + k) + ".ma"},
                         {"waypoints", plan.goto_lists[k].waypoints.size()},
                         {"climb_to_m", plan.goto_lists[k].climb_to_m},
                         {"dive_to_m", plan.goto_lists[k].dive_to_m}});
    }
    const double arrival = plan.route.back().plan.arrival_utc_s;
    nlohmann::json straight = {{"travel_time_s", nullptr},
                               {"travel_time_no_current_s", plan.straight_line_no_current_s},
                               {"length_m", plan.straight_line_length_m}};
    if (plan.straight_line_time_s) straight["travel_time_s"] = *plan.straight_line_time_s;
    straight["flown_travel_time_s"] = plan.straight_line_flown_s ? nlohmann::json(*plan.straight_line_flown_s) : nlohmann::json();
    nlohmann::json json = {
        {"status", plan_status_name(plan.search.status)},
        {"departure", iso(depart)},
        {"arrival", iso(arrival)},
        {"travel_time_s", arrival - depart},
        {"travel_time", format_duration(arrival - depart)},
        {"path_length_m", plan.route_length_m},
        {"flight", flight_json(plan)},
        {"notes", plan.notes},
        {"compute_time_s", plan.compute_s},
        {"route_compute_time_s", plan.route_compute_s},
        {"route_at_speed_travel_time_s", plan.route_at_speed_s},
        {"fan_vertices", plan.search.fan_vertices},
        {"waypoints_unsmoothed", plan.unsmoothed.size()},
        {"unsmoothed_travel_time_s", plan.search.arrival_utc_s - depart},
        {"unsmoothed_path_length_m", plan.search.path_length_m},
        {"used_forecast_beyond_its_end", plan.forecast_held_from_waypoint.has_value()},
        {"forecast_one_step", plan.forecast_one_step},
        {"coastline", coastline_json(plan)},
        {"forecast_held_from_waypoint", plan.forecast_held_from_waypoint ? nlohmann::json(*plan.forecast_held_from_waypoint)
                                                                         : nlohmann::json()},
        {"waypoints", waypoints},
        {"straight_line", straight},
        {"subordinate_targets", targets},
        {"goto_lists", lists},
        {"search",
         {{"expansions", plan.search.expansions},
          {"edges_evaluated", plan.search.edges_evaluated},
          // The lattice bound on the time to the goal (strong currents):
          // vertices its backward pass settled, edges it spared costing,
          // and returns to settled vertices for the edges they deferred.
          {"bound_vertices", plan.search.bound_expansions},
          {"edges_bounded_out", plan.search.edges_bounded_out},
          {"deferred_expansions", plan.search.deferred_expansions}}},
        {"projection", {{"proj", plan.projection},
                        {"lat0_deg", plan.frame_lat0_deg},
                        {"lon0_deg", plan.frame_lon0_deg},
                        {"ellipsoid", "WGS84"},
                        {"x_y", "metres east and north of (lat0, lon0) in the transverse Mercator plane"}}},
        {"forecast", context.forecast_name},
        {"created", iso(static_cast<double>(context.created_utc_s))},
        {"command", context.command_line},
        {"settings", settings_json(plan)}};
    return json.dump(2) + "\n";
}

std::string goto_file(const GotoList& list, std::size_t index, std::size_t count, const PlannedMission& plan,
                      const PlanContext& context) {
    const std::string header = "glidepath goto list " + std::to_string(index + 1) + " of " + std::to_string(count) +
                               ", from " + context.forecast_name + ", written " +
                               iso(static_cast<double>(context.created_utc_s)) + "\nends at subordinate target planned for " +
                               iso(list.waypoints.back().plan.arrival_utc_s) +
                               "\nassumes: " + fixed(plan.mission.speed_m_s, 3) + " m/s through the water (from " +
                               plan.mission.speed_source + "), u_use_current_correction " + (plan.current_correction ? "1 (on)" : "0 (off)") +
                               ", surfacing every " + fixed(plan.mission.surface_interval_h, 1) + " h (" + kSurfacingFileName +
                               ", the stock mission's every-x-minutes surface behaviour) and at the list end, " +
                               fixed(plan.mission.surface_time_min, 0) + " min at the surface" +
                               (index + 1 < count ? "\nat the list end the glider surfaces; load goto_l" + std::to_string(11 + index) +
                                                        ".ma then (or let glidepath-onboard replan)"
                                                  : "\nthe last list: it ends at the goal");
    std::vector<std::string> comments;
    for (const RouteWaypoint& w : list.waypoints) {
        if (w.commanded) {
            char lat[24], lon[24];
            format_gliderdos_coordinate(w.geo.lat_deg, lat, sizeof lat);
            format_gliderdos_coordinate(w.geo.lon_deg, lon, sizeof lon);
            comments.push_back(std::string("commanded for planned point ") + lon + " " + lat + " at " +
                               iso(w.plan.arrival_utc_s));
        } else {
            comments.push_back("planned " + iso(w.plan.arrival_utc_s));
        }
    }
    std::vector<GotoWaypoint> lines(list.waypoints.size());
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const GeoPosition& steered = list.waypoints[k].commanded ? *list.waypoints[k].commanded : list.waypoints[k].geo;
        lines[k].position = GeoPoint{steered.lat_deg, steered.lon_deg};
        lines[k].comment = comments[k].c_str();
    }
    std::vector<char> text(4096 + 256 * lines.size());
    const std::size_t size = format_goto_list(lines.data(), lines.size(), plan.switch_radius_m(), header.c_str(),
                                              text.data(), text.size());
    if (size == 0) throw InternalError("the goto file text does not fit its buffer");
    return std::string(text.data(), size);
}

// The surfacing behaviour the plan was flown with (every surface_interval_h),
// shaped as the stock mission's every-x-minutes file (surfac06.ma).
std::string surfacing_file(const PlannedMission& plan) {
    const double interval_s = plan.mission.surface_interval_h * 3600.0;
    const double surface_s = plan.mission.surface_time_min * 60.0;
    constexpr double kGpsWaitS = 300.0;  // the stock files' gps_wait_time
    const double keystroke_s = std::fmax(60.0, surface_s - kGpsWaitS);
    char text[2048];
    std::snprintf(text, sizeof text,
                  "behavior_name=surface\n"
                  "# glidepath: come up every %.1f h, as the plan was flown (surface_interval_h); in the stock\n# mission (stock.mi)"
                  " this is the every-x-minutes surfacing, loaded by\n"
                  "#   behavior: surface\n#     b_arg: args_from_file(enum) 06 # read from mafiles/surfac06.ma\n"
                  "# The plan assumes %.0f min at the surface each time: gps_wait_time plus keystroke_wait_time\n"
                  "# below, and the Iridium call within them.\n"
                  "<start:b_arg>\n"
                  "    b_arg: start_when(enum)         9             # 9-every when_secs\n"
                  "    b_arg: end_action(enum)         1             # 0-quit, 1 wait for ^C quit/resume, 2 resume\n"
                  "    b_arg: when_secs(s)             %.0f          # how long between surfacings\n"
                  "    b_arg: gps_wait_time(s)         %.0f           # how long to wait for gps\n"
                  "    b_arg: keystroke_wait_time(sec) %.0f           # how long to wait for control-C\n"
                  "    b_arg: c_use_pitch(enum)        3             # 3:servo\n"
                  "    b_arg: c_pitch_value(X)         0.4538        # 26 deg\n"
                  "    b_arg: printout_cycle_time(sec) 60.0          # how often to print dialog\n"
                  "<end:b_arg>\n",
                  plan.mission.surface_interval_h, plan.mission.surface_time_min, interval_s, kGpsWaitS, keystroke_s);
    return text;
}

// What a pilot loads and must check on the glider: which mission line loads
// each file, the current correction, the switching distance, the yo depths.
std::string pilot_checklist(const PlannedMission& plan) {
    std::string text = "load on the glider: ";
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        text += (k ? ", " : "") + std::string("goto_l") + std::to_string(10 + k) + ".ma and yo" + std::to_string(10 + k) + ".ma";
    }
    text += std::string(" (behavior goto_list and yo, b_arg args_from_file(enum) 10; the later lists replace goto_l10.ma and "
                        "yo10.ma at the surfacing that ends each list), and ") +
            kSurfacingFileName + " (behavior surface, args_from_file(enum) 06); check in the mission: u_use_current_correction " +
            (plan.current_correction ? "1" : "0") + ", list_when_wpt_dist " + fixed(plan.switch_radius_m(), 0) +
            " m, the yo depths, and a pump and pitch that give " + fixed(plan.mission.speed_m_s, 2) + " m/s through the water";
    return text;
}

std::string yo_file(const GotoList& list, std::size_t index, const PlannedMission& plan) {
    const std::string comment = "glidepath dive profile for goto_l" + std::to_string(10 + index) + ".ma; the plan assumes " +
                                fixed(plan.mission.speed_m_s, 3) + " m/s through the water (from " + plan.mission.speed_source +
                                "): set the pump and pitch for it";
    char text[2048];
    const std::size_t size =
        format_yo(list.climb_to_m, list.dive_to_m, plan.mission.altitude_margin_m, comment.c_str(), text, sizeof text);
    if (size == 0) throw InternalError("the yo file text does not fit its buffer");
    return std::string(text, size);
}

std::string geojson(const PlannedMission& plan) {
    nlohmann::json line = nlohmann::json::array();
    nlohmann::json features = nlohmann::json::array();
    for (const RouteWaypoint& w : plan.route) line.push_back({w.geo.lon_deg, w.geo.lat_deg});
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
                        {"properties", {{"name", "planned route"},
                                        {"departure", iso(plan.request.depart_utc_s)},
                                        {"arrival", iso(plan.route.back().plan.arrival_utc_s)}}}});
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        const RouteWaypoint& w = plan.route[k];
        features.push_back({{"type", "Feature"},
                            {"geometry", {{"type", "Point"}, {"coordinates", {w.geo.lon_deg, w.geo.lat_deg}}}},
                            {"properties", {{"name", "WP" + std::to_string(k)},
                                            {"time", iso(w.plan.arrival_utc_s)},
                                            {"climb_to_m", w.climb_to_m},
                                            {"dive_to_m", w.dive_to_m}}}});
    }
    return nlohmann::json({{"type", "FeatureCollection"}, {"features", features}}).dump(2) + "\n";
}

std::string kml(const PlannedMission& plan) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n";
    out << "<name>glidepath route</name>\n<Placemark><name>planned route</name><LineString><tessellate>1</tessellate><coordinates>\n";
    for (const RouteWaypoint& w : plan.route) out << fixed(w.geo.lon_deg, 6) << "," << fixed(w.geo.lat_deg, 6) << ",0\n";
    out << "</coordinates></LineString></Placemark>\n";
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        const RouteWaypoint& w = plan.route[k];
        out << "<Placemark><name>WP" << k << "</name><TimeStamp><when>" << iso(w.plan.arrival_utc_s)
            << "</when></TimeStamp><Point><coordinates>" << fixed(w.geo.lon_deg, 6) << "," << fixed(w.geo.lat_deg, 6)
            << ",0</coordinates></Point></Placemark>\n";
    }
    out << "</Document>\n</kml>\n";
    return out.str();
}

std::string gpx(const PlannedMission& plan) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<gpx version=\"1.1\" creator=\"glidepath\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n<rte><name>glidepath route</name>\n";
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        const RouteWaypoint& w = plan.route[k];
        out << "<rtept lat=\"" << fixed(w.geo.lat_deg, 6) << "\" lon=\"" << fixed(w.geo.lon_deg, 6) << "\"><time>"
            << iso(w.plan.arrival_utc_s) << "</time><name>WP" << k << "</name></rtept>\n";
    }
    out << "</rte>\n</gpx>\n";
    return out.str();
}

std::string csv(const PlannedMission& plan) {
    std::ostringstream out;
    out << "index,lat,lon,x_m,y_m,time,elapsed_s,climb_to_m,dive_to_m\n";
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        const RouteWaypoint& w = plan.route[k];
        out << k << "," << fixed(w.geo.lat_deg, 6) << "," << fixed(w.geo.lon_deg, 6) << "," << fixed(w.plan.position.x_m, 1)
            << "," << fixed(w.plan.position.y_m, 1) << "," << iso(w.plan.arrival_utc_s) << ","
            << fixed(w.plan.arrival_utc_s - plan.request.depart_utc_s, 0) << "," << fixed(w.climb_to_m, 1) << ","
            << fixed(w.dive_to_m, 1) << "\n";
    }
    return out.str();
}

}  // namespace

std::string gliderdos_coordinate(double degrees, bool longitude) {
    (void)longitude;  // the width of the degrees follows from the value
    char text[32];
    format_gliderdos_coordinate(degrees, text, sizeof text);
    return text;
}

std::vector<GeoPosition> read_goto_file(const std::string& path) { return read_pilot_goto_list(path).waypoints; }


void write_plan_outputs(const std::string& folder, const PlannedMission& plan, const LoadedTile& tile,
                        const MissionField& field, const PlanContext& context) {
    write_file_atomically(folder + "/plan.json", plan_json(plan, context));
    for (std::size_t k = 0; k < plan.goto_lists.size(); ++k) {
        write_file_atomically(folder + "/goto_l" + std::to_string(10 + k) + ".ma",
                              goto_file(plan.goto_lists[k], k, plan.goto_lists.size(), plan, context));
        write_file_atomically(folder + "/yo" + std::to_string(10 + k) + ".ma", yo_file(plan.goto_lists[k], k, plan));
    }
    write_file_atomically(folder + "/" + kSurfacingFileName, surfacing_file(plan));
    write_file_atomically(folder + "/mission_plan.gpm", onboard_mission_plan_text(plan));
    write_file_atomically(folder + "/route.geojson", geojson(plan));
    write_file_atomically(folder + "/route.kml", kml(plan));
    write_file_atomically(folder + "/route.gpx", gpx(plan));
    write_file_atomically(folder + "/route.csv", csv(plan));
    const PlanPicture picture = plan_picture(plan, tile, field);  // the flight and the coast, once for both
    write_file_atomically(folder + "/map.svg", plan_map_svg(plan, tile, field, picture));
    write_file_atomically(folder + "/plan.html", plan_page_html(plan, tile, field, picture));
}

std::string plan_summary(const PlannedMission& plan) {
    std::ostringstream out;
    const double depart = plan.request.depart_utc_s;
    out << "glidepath plan: " << plan_status_name(plan.search.status) << ", departure " << iso(depart) << ", arrival "
        << iso(plan.route.back().plan.arrival_utc_s) << "\n";
    out << "                          travel time     path length   waypoints\n";
    char line[160];
    std::snprintf(line, sizeof line, "planned, as flown         %-15s %8.2f km   %zu   (%zu surfacings, current correction %s)\n",
                  format_duration(plan.route.back().plan.arrival_utc_s - depart).c_str(), plan.route_length_m / 1000.0,
                  plan.route.size(), plan.flight.surfacings, plan.current_correction ? "on" : "off");
    out << line;
    // Whether it survives the glider's own estimate errors (the error flights, both ways).
    const FlightSpread& spread = plan.flight_spread;
    const bool all_arrive = spread.exact.arrived() && spread.error_flights_arrived == 2;
    if (all_arrive) {
        std::snprintf(line, sizeof line, "  with estimate errors    %-15s                  (the later of its 2 error flights; both arrive)\n",
                      format_duration(spread.latest_arrival_utc_s - depart).c_str());
    } else {
        std::snprintf(line, sizeof line, "  with estimate errors    does not arrive                  (%zu of its 2 error flights arrive)\n",
                      spread.error_flights_arrived);
    }
    out << line;
    // Then the straight line as flown: what the plan is for.
    std::snprintf(line, sizeof line, "straight line, as flown   %-15s %8.2f km\n",
                  plan.straight_line_flown_s ? format_duration(*plan.straight_line_flown_s).c_str() : "does not arrive",
                  plan.straight_line_length_m / 1000.0);
    out << line;
    std::snprintf(line, sizeof line, "smoothed, ideal steering  %-15s %8.2f km   %zu\n",
                  format_duration(plan.route.back().ideal_arrival_utc_s - depart).c_str(), plan.route_length_m / 1000.0,
                  plan.route.size());
    out << line;
    std::snprintf(line, sizeof line, "unsmoothed path           %-15s %8.2f km   %zu\n",
                  format_duration(plan.search.arrival_utc_s - depart).c_str(), plan.search.path_length_m / 1000.0,
                  plan.unsmoothed.size());
    out << line;
    std::snprintf(line, sizeof line, "straight line, ideal      %-15s %8.2f km\n",
                  plan.straight_line_time_s ? format_duration(*plan.straight_line_time_s).c_str() : "impassable",
                  plan.straight_line_length_m / 1000.0);
    out << line;
    std::snprintf(line, sizeof line, "straight line, no current %-15s %8.2f km\n",
                  format_duration(plan.straight_line_no_current_s).c_str(), plan.straight_line_length_m / 1000.0);
    out << line;
    // A line of any length: the model's description is long (never cut).
    std::snprintf(line, sizeof line,
                  "computing time %.3f s (route %.3f s: %llu expansions, %llu edges, %llu with the strong-current fan); "
                  "%zu goto lists; model ",
                  plan.compute_s, plan.route_compute_s, static_cast<unsigned long long>(plan.search.expansions),
                  static_cast<unsigned long long>(plan.search.edges_evaluated),
                  static_cast<unsigned long long>(plan.search.fan_vertices), plan.goto_lists.size());
    out << line << plan.field_description << "\n";
    for (const std::string& note : plan.notes) out << "note: " << note << "\n";
    out << "pilot: " << pilot_checklist(plan) << "\n";
    return out.str();
}

}  // namespace glidepath
