// The coastline a mission plans against: GSHHG shoreline (ingest/
// gshhg_coastline.hpp) over the forecast tile, in the tile's plane,
// simplified and clipped, as the planner's mask, the mission plan file
// (the onboard replanner) and the harness's truth all use it.
//
// [coastline] source: "auto" (the finest GSHHG installed: full with Debian's
// gmt-gshhg-full; none installed: no coastline, and a note says so), a
// resolution letter f/h/i/l/c (refused if not installed), "none", or the
// path of a binned_GSHHS_?.nc file. clearance_m: how far off the shoreline
// every route stays (default kDefaultCoastlineClearanceM).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "base/transverse_mercator.hpp"
#include "common/geo_types.hpp"
#include "search/coastline_clearance.hpp"

namespace glidepath {

// 1 km: a Slocum's waypoint radius and the hundreds of metres its dead
// reckoning drifts between fixes, with room to turn.
inline constexpr double kDefaultCoastlineClearanceM = 1000.0;
// The most coastline points a mission carries (the onboard replanner's
// capacity, onboard/replan/replanner_main.cpp).
inline constexpr std::size_t kMaxMissionCoastlinePoints = 40000;

struct MissionCoastline {
    bool used = false;
    std::string path;            // the GSHHG file
    std::string version;         // its version attribute
    char resolution = 'f';
    std::string description;     // "GSHHG 2.3.7 full resolution (PATH)", or why none
    std::string source_word;     // "GSHHG-2.3.7-f", for the mission plan file
    double clearance_m = kDefaultCoastlineClearanceM;
    double tolerance_m = 0.0;    // Douglas-Peucker tolerance the lines were simplified with
    std::size_t points_read = 0; // in the tile's bins, before clipping and simplification
    std::vector<GeoPosition> geo_points;     // the lines kept, lat/lon
    std::vector<PlanePoint> plane_points;    // the same in the tile's plane
    std::vector<std::uint32_t> line_starts;  // line k: [line_starts[k], line_starts[k + 1])
    std::size_t line_count() const { return line_starts.empty() ? 0 : line_starts.size() - 1; }
    // The planner's view (points into this object: take it again after a copy or move).
    Coastline view() const {
        return Coastline{plane_points.data(), line_starts.data(), line_count(), clearance_m + tolerance_m};
    }
};

// The coastline for `source` over the plane box [min, max] of `frame`
// (a tile's extent), with `clearance_m`. Throws InputError for a source
// that names a resolution not installed or a file that is not GSHHG.
// Results are cached per source, box and clearance within the process.
MissionCoastline mission_coastline(const std::string& source, double clearance_m, const TransverseMercator& frame,
                                   PlanePoint min, PlanePoint max);

// The latitude and longitude range of the plane box [min, max] (its sides sampled).
GeoBox geo_box_covering(const TransverseMercator& frame, PlanePoint min, PlanePoint max);

// The plan's note on its coastline: which, how many points, the clearance; or why none.
std::string coastline_note(const MissionCoastline& coast);

// Douglas-Peucker: the points of `line` kept so that none removed is
// farther than `tolerance_m` from the simplified line.
std::vector<PlanePoint> simplify_line(const std::vector<PlanePoint>& line, double tolerance_m);

}  // namespace glidepath
