// The files a planned mission is delivered as: plan.json, GliderDOS goto and
// yo files, GeoJSON/KML/GPX/CSV routes, the SVG map, and the summary in the
// paper's terms. All writers go into one folder, which the plan command
// swaps into place only when everything was written.
#pragma once

#include <string>
#include <vector>

#include "plan/mission_planner.hpp"

namespace glidepath {

struct PlanContext {
    std::string forecast_name;
    std::string command_line;
    std::int64_t created_utc_s = 0;
};

// "[-]DDDMM.MMMM" (longitude) or "[-]DDMM.MMMM" (latitude), negative west/south.
std::string gliderdos_coordinate(double degrees, bool longitude);
// Reads the waypoints (lat, lon) of a goto_lNN.ma file as a pilot's list is
// read (plan/pilot_goto_list.hpp, which also parses one coordinate);
// throws InputError.
std::vector<GeoPosition> read_goto_file(const std::string& path);

// The surfacing behaviour file written beside the goto lists: the plan's
// surface_interval_h, shaped as the stock mission's every-x-minutes file.
inline constexpr const char* kSurfacingFileName = "surfac06.ma";

// Writes every output file of `plan` into `folder` (which must exist).
void write_plan_outputs(const std::string& folder, const PlannedMission& plan, const LoadedTile& tile,
                        const MissionField& field, const PlanContext& context);
// The summary printed on stdout (the paper's Table V terms).
std::string plan_summary(const PlannedMission& plan);

}  // namespace glidepath
