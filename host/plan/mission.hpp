// A mission as a pilot writes it (TOML, see fixtures/demo/mission.toml for
// every key with its default and meaning), merged with command-line flags.
// Unknown keys and wrong types are refused, naming the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/geo_types.hpp"
#include "common/interpolation_methods.hpp"
#include "flight/dive_profiles.hpp"
#include "flight/glider_flight.hpp"
#include "base/mission_defaults.hpp"
#include "ingest/forecast_loading.hpp"
#include "plan/mission_coastline.hpp"
#include "search/planner.hpp"

namespace glidepath {

// u_use_current_correction for the plan: chosen by the planner (whichever
// the glider flies faster through the forecast), or fixed by the pilot.
enum class CurrentCorrection { automatic, on, off };

struct NamedPolygon {
    std::string name;
    std::vector<GeoPosition> vertices;
};

// The largest A* weight a mission may give ([graph] search_weight).
inline constexpr double kMaxSearchWeight = 4.0;

struct Mission {
    // [mission]
    std::optional<GeoPosition> start, goal;
    // Targets to pass in order before the goal (a pilot's goto list,
    // --waypoints-from), and where they came from (for the notes).
    std::vector<GeoPosition> via;
    std::vector<std::string> targets_notes;
    std::optional<std::int64_t> depart_utc_s;
    // [glider]
    double speed_m_s = defaults::kSpeedMS;
    double vertical_speed_m_s = defaults::kVerticalSpeedMS;
    double surface_interval_h = defaults::kSurfaceIntervalS / 3600.0;  // the surfacing timer
    double surface_time_min = defaults::kSurfaceTimeS / 60.0;          // at the surface each time, drifting
    CurrentCorrection current_correction = CurrentCorrection::automatic;
    // Where the glider's speed came from, for the goto and yo comments: the
    // mission file (or the default), a glider file measured from real
    // dives (`glidepath glider`), or --speed.
    std::string speed_source = "the mission file";
    // The glider's own estimate errors its plans are also flown with (the
    // error flights): measured from real dives by `glidepath glider check`
    // (docs/glider-data.md), or these defaults.
    EstimateErrors estimate_errors;
    std::string estimate_errors_source = "glidepath's defaults";
    // [dive]
    DiveProfileParameters dive;
    double altitude_margin_m = defaults::kAltitudeMarginM;
    ProfileChoice profile_choice = ProfileChoice::fastest;
    double deep_margin_fraction = 0.05;
    double min_dive_depth_m = defaults::kMinDiveDepthM;
    // [graph]
    // Defaults (plan_mission): the forecast's spacing and radius 3; in strong
    // currents the search's own lattice (PlanRequest): 0.5 km, radius 2,
    // refined where the current may beat the glider and 2 km elsewhere.
    std::optional<double> lattice_spacing_m;
    std::optional<int> stencil_radius;
    SearchAlgorithm algorithm = SearchAlgorithm::astar;
    double max_compute_s = 0.0;
    // A*'s weight (PlanRequest::search_weight); default 1, or
    // kStrongCurrentSearchWeight on the strong-current default lattice.
    std::optional<double> search_weight;
    // [interpolation]
    ResampleMethod horizontal = ResampleMethod::bilinear;
    AxisMethod depth_method = AxisMethod::linear;
    AxisMethod time_method = AxisMethod::linear;
    // [region]
    std::optional<GeoBox> region;
    double region_margin_km = defaults::kRegionMarginKm;
    // [[restricted_areas]]
    std::vector<NamedPolygon> restricted_areas;
    // [coastline] (plan/mission_coastline.hpp): "auto", f/h/i/l/c, "none" or a GSHHG file
    std::string coastline_source = "auto";
    double coastline_clearance_m = kDefaultCoastlineClearanceM;
    // [output]
    double waypoint_radius_m = defaults::kWaypointRadiusM;
    double subordinate_target_spacing_km = defaults::kSubordinateTargetSpacingKm;
    int max_waypoints_per_list = defaults::kMaxWaypointsPerList;
    double extra_time_for_fewer_waypoints_s = 0.0;  // Table II marker V; 0 = off
    // [tiles] (netCDF input)
    double tile_spacing_m = 2000.0;
    double tile_depth_max_m = 1000.0;
    int onboard_tile_max_bytes = 0;  // > 0: also write DIR/onboard.tile, budgeted to this many bytes
};

// What of the mission the netCDF conversion needs.
ForecastArea forecast_area(const Mission& mission);

// Reads a mission file; throws InputError naming the file and key.
Mission read_mission_file(const std::string& path);
// Parses mission text (TOML); `path` names it in messages. Throws InputError.
Mission parse_mission_text(const std::string& text, const std::string& path);
// A glider's last fix, from a `glidepath glider` output folder's state.txt
// (the onboard replanner's surfacing state). Throws InputError naming the
// file and its line.
struct GliderFix {
    double utc_s = 0.0, lat_deg = 0.0, lon_deg = 0.0;
};
GliderFix last_glider_fix(const std::string& folder);

// Applies a glider file (glider.toml, as `glidepath glider` measures it: a
// [glider] table of mission-file keys) over `m`: its keys override the
// mission file's. Throws InputError naming the file and the key.
void apply_glider_file(const std::string& path, Mission& m);
// Takes a pilot's goto list (plan/pilot_goto_list.hpp) as the mission's
// targets: its last waypoint the goal, the others passed in order before
// it, from the mission's start. Throws InputError naming the file.
void take_targets_from_goto_list(const std::string& path, Mission& m);
// Parses "LAT,LON" in decimal degrees; throws InputError naming `option`.
GeoPosition parse_position(const std::string& text, const std::string& option);

}  // namespace glidepath
