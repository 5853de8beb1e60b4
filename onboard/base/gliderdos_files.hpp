// The GliderDOS files glidepath writes, host and glider alike: goto lists
// (goto_lNN.ma) and yo behaviours (yoNN.ma), formatted into caller storage
// without heap. The host's plan outputs and the onboard replanner both call
// these, so a list means the same wherever it was written.
//
// A list is traversed once (num_legs_to_run -2) from its first waypoint and
// ends with end_action 0 ("quit"): as far as public pilot material shows,
// that ends the goto behaviour, and a stock mission then surfaces; GliderDOS
// does not chain list files by itself. Later lists are swapped in at a
// surfacing by the pilot or by the onboard replanner (docs/planning.md).
#pragma once

#include <cstddef>

#include "base/transverse_mercator.hpp"

namespace glidepath {

// GliderDOS refuses a list_when_wpt_dist below 10 m.
inline constexpr double kMinListWhenWptDistM = 10.0;

// One goto line: where, and an optional trailing comment (nullptr: none).
struct GotoWaypoint {
    GeoPoint position;
    const char* comment = nullptr;
};

// Formats degrees as GliderDOS "[-]DDDMM.MMMM" (longitude) or "[-]DDMM.MMMM"
// (latitude), negative west/south; out holds at least 24 chars.
void format_gliderdos_coordinate(double degrees, char* out, std::size_t capacity);

// The degrees a goto file carries for `degrees`: rounded as
// format_gliderdos_coordinate writes them (to 0.0001 minute), so a flight
// predicted from the plan flies exactly the waypoints uploaded.
double gliderdos_written_degrees(double degrees);

// Writes a GliderDOS goto list of `count` waypoints into `out`, each line of
// `header_comment` as a '#' line after the behaviour name; returns the
// length, or 0 if it does not fit.
std::size_t format_goto_list(const GotoWaypoint* waypoints, std::size_t count, double waypoint_radius_m,
                             const char* header_comment, char* out, std::size_t capacity);

// Reads the waypoints of a goto list as format_goto_list writes it (the
// lines between <start:waypoints> and <end:waypoints>, "LON LAT" in
// GliderDOS degrees-minutes); returns how many were read into `out`
// (at most `capacity`), or -1 if the text is not such a list.
long parse_goto_waypoints(const char* text, std::size_t size, GeoPoint* out, std::size_t capacity);

// The list_when_wpt_dist (m) of a goto list's text, or 0 when it has none
// (or not a valid one).
double parse_goto_list_when_wpt_dist(const char* text, std::size_t size);

// Writes a GliderDOS yo behaviour for a dive profile, `comment` on its
// second line (the host and the replanner write the same text for the same
// profile and goto file); returns the length or 0 if it does not fit.
std::size_t format_yo(double climb_to_m, double dive_to_m, double altitude_margin_m, const char* comment, char* out,
                      std::size_t capacity);

}  // namespace glidepath
