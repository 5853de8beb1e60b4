// A pilot's own GliderDOS goto list (goto_lNN.ma) read as the targets of a
// mission (`glidepath plan --waypoints-from`, `sim` too), and the reader of
// the lists glidepath writes (they read back the same way).
//
// What GliderDOS itself does with a list whose num_waypoints differs from
// its waypoint lines (electa's stock goto_l10.ma declares 4 over two live
// and two commented-out lines) is not established: ../shared/glider-facts.md
// says only that they must be equal. Such a list is refused, naming the
// mismatch, rather than read one way or the other.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geo_types.hpp"

namespace glidepath {

struct PilotGotoList {
    std::string path;
    std::vector<GeoPosition> waypoints;   // the live lines, in order
    long num_waypoints = -1;              // as declared
    std::size_t commented_waypoints = 0;  // waypoint lines commented out in the block
    long num_legs_to_run = 1;             // N, -1 loop forever, -2 traverse once
    long initial_wpt = 0;                 // N, -1 one after the last achieved, -2 the closest
    std::optional<double> list_when_wpt_dist_m;
};

// "-5230.5000" (DDDMM.MMMM, negative west or south) in decimal degrees;
// throws InputError naming the text.
double parse_gliderdos_coordinate(const std::string& text);

// Reads a goto list; throws InputError naming the file, the line and what is
// wrong (no waypoints block, a bad coordinate, num_waypoints missing or not
// the number of live waypoint lines).
PilotGotoList read_pilot_goto_list(const std::string& path);

// What a list that loops or starts at the closest point means as a
// mission's targets: one traverse from its first point (nullopt when the
// list is one traverse from its first point already).
std::optional<std::string> traverse_note(const PilotGotoList& list);

}  // namespace glidepath
