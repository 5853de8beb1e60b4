// A mission as a pilot writes it (TOML, see fixtures/demo/mission.toml for
// every key with its default and meaning), merged with command-line flags.
// Unknown keys and wrong types are refused, naming the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ingest/axis_interpolation.hpp"
#include "dive_profiles.hpp"
#include "ingest/horizontal_locator.hpp"
#include "planner.hpp"
#include "ingest/tile_builder.hpp"

namespace glidepath {

struct GeoPosition {
    double lat_deg = 0.0, lon_deg = 0.0;
};

struct NamedPolygon {
    std::string name;
    std::vector<GeoPosition> vertices;
};

struct Mission {
    // [mission]
    std::optional<GeoPosition> start, goal;
    std::optional<std::int64_t> depart_utc_s;
    // [glider]
    double speed_m_s = 0.3;
    // [dive]
    DiveProfileParameters dive;
    double altitude_margin_m = 5.0;
    ProfileChoice profile_choice = ProfileChoice::fastest;
    double deep_margin_fraction = 0.05;
    double min_dive_depth_m = 10.0;
    // [graph]
    std::optional<double> lattice_spacing_m;  // default: see choose_defaults
    int stencil_radius = 3;                   // 32 directions
    SearchAlgorithm algorithm = SearchAlgorithm::astar;
    double max_compute_s = 0.0;
    // [interpolation]
    ResampleMethod horizontal = ResampleMethod::bilinear;
    AxisMethod depth_method = AxisMethod::linear;
    AxisMethod time_method = AxisMethod::linear;
    // [region]
    std::optional<GeoBox> region;
    double region_margin_km = 50.0;
    // [[restricted_areas]]
    std::vector<NamedPolygon> restricted_areas;
    // [output]
    double waypoint_radius_m = 500.0;
    double subordinate_target_spacing_km = 50.0;
    int max_waypoints_per_list = 8;
    double extra_time_for_fewer_waypoints_s = 0.0;  // Table II marker V; 0 = off
    // [tiles] (netCDF input)
    double tile_spacing_m = 2000.0;
    double tile_depth_max_m = 1000.0;
};

// Reads a mission file; throws InputError naming the file and key.
Mission read_mission_file(const std::string& path);
// Parses mission text (TOML); `path` names it in messages. Throws InputError.
Mission parse_mission_text(const std::string& text, const std::string& path);
// Parses "LAT,LON" in decimal degrees; throws InputError naming `option`.
GeoPosition parse_position(const std::string& text, const std::string& option);

}  // namespace glidepath
