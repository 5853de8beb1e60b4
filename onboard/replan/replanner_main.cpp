// glidepath-onboard: the replanner a glider runs after each surfacing.
//
//   glidepath-onboard --tile FILE --plan mission_plan.gpm --state STATE --out DIR
//                     [--goto goto_l10.ma] [--yo yo10.ma] [--decode window|whole]
//   glidepath-onboard --apply-update UPDATE --tile FILE
//
// The second form applies a forecast update sent to the glider
// (shared/glidepath/tile_update_format.hpp): the new tile is built from FILE
// and UPDATE in memory, checked against the size and CRC-32 the update
// names and read whole, and only then replaces FILE (atomically); on any
// failure FILE is left as it was and one line on stderr says why.
//
// Reads the tile on board, the mission plan written by `glidepath plan`, and
// the surfacing state (replan_inputs.hpp documents both); writes DIR/GOTO
// and, when the first leg's dive profile differs from DIR/YO, DIR/YO, each
// atomically; appends one status line to DIR/replan.log; keeps the accepted
// state as DIR/replan.last_state and refuses (exit 12) a later state whose
// fix time is earlier than it (time going backwards). The mission's recent
// dives are kept in DIR/replan.dac_history (dac_history.hpp) for the
// forecast-error estimate; a history that cannot be read is reported in the
// status line and started afresh, never fatal. When DIR/GOTO exists it is
// the list the glider is flying: a new route replaces it only when predicted
// clearly earlier (status=kept otherwise; the goto and yo files are left as
// they are). All memory is
// reserved once at start-up (one block, its size in the log); planning
// allocates nothing.
//
// Exit codes (the old goto file is untouched on every failure):
//   0 planned (or partial: compute deadline, best route so far; or kept: the list being flown is no later)
//   0 also for --help (usage on stdout)
//   2 usage        10 bad, unreadable or stale tile (forecast ended more than the
//                     plan's forecast_hold_s before the fix; within it, its last
//                     currents are held and the status line says held_h=)
//   11 bad mission plan
//   12 bad state (garbled, or older than the last replan's)   13 no reachable target left   14 cannot write outputs
//   15 bad request or capacity (fix outside the tile or on land, area too large)
//   16 internal error (a broken invariant, GLIDEPATH_ASSERT; the log names where)
// and for --apply-update: 0 applied; 2 usage; 10 the tile cannot be read;
//   20 bad update (not one, truncated, CRC); 21 made for another tile;
//   22 the built tile is not the one named or does not read; 14 cannot write
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "base/gliderdos_files.hpp"
#include "base/memory_carving.hpp"
#include "base/onboard_exit_codes.hpp"
#include "base/text_buffer.hpp"
#include "base/whole_files.hpp"
#include "glidepath/little_endian.hpp"
#include "replan/dac_history.hpp"
#include "replan/replan_window.hpp"
#include "replan/replanner.hpp"
#include "replan/replanner_folder.hpp"
#include "tiles/tile_frame.hpp"
#include "tiles/tile_reader.hpp"
#include "tiles/tile_storage.hpp"
#include "tiles/tile_update_application.hpp"

using namespace glidepath;

namespace {

// The mission plan with its coastline (about 20 bytes a point).
char g_plan_text[1024 * 1024];
constexpr std::size_t kMaxCoastlinePoints = 40000, kMaxCoastlineLines = 4000;
GeoPoint g_coastline_geo[kMaxCoastlinePoints];
PlanePoint g_coastline_plane[kMaxCoastlinePoints];
std::uint32_t g_coastline_starts[kMaxCoastlineLines + 1];
GeoPolylines g_coastline_lines{g_coastline_geo, kMaxCoastlinePoints, g_coastline_starts, kMaxCoastlineLines};
Coastline g_coastline;
// The mission's restricted areas.
constexpr std::size_t kMaxAreaPoints = 4096, kMaxAreas = 64;
GeoPoint g_area_geo[kMaxAreaPoints];
PlanePoint g_area_plane[kMaxAreaPoints];
std::uint32_t g_area_starts[kMaxAreas + 1];
GeoPolylines g_area_lines{g_area_geo, kMaxAreaPoints, g_area_starts, kMaxAreas};
RestrictedArea g_areas[kMaxAreas];
char g_state_text[4 * 1024];
char g_goto_text[8 * 1024];
char g_yo_text[2 * 1024];
char g_existing_yo[4 * 1024];
char g_history_text[16 * 1024];
char g_existing_goto[8 * 1024];
MissionPlanFile g_plan;
// The tile's header CRC: it covers the CRCs of every section and, through
// the directory's, of every chunk, so it names the forecast planned with
// (glidepath info prints it) without reading the whole file.
std::uint32_t g_tile_crc = 0;
SurfacingState g_state;
DacHistory g_history;
Replanner g_replanner;
GeoPoint g_current_geo[kMaxReplanWaypoints];
double g_current_radius_m = 0.0;  // its list_when_wpt_dist (0: none read)
PlanePoint g_current_plane[kMaxReplanWaypoints];

// The start-up memory block, released on every way out of main.
struct Arena {
    std::uint8_t* bytes = nullptr;
    ~Arena() { std::free(bytes); }
};

struct Options {
    const char* tile = nullptr;
    const char* plan = nullptr;
    const char* state = nullptr;
    const char* out = nullptr;
    const char* goto_name = "goto_l10.ma";
    const char* yo_name = "yo10.ma";
    bool whole_tile = false;  // --decode whole: the whole tile, not the replan's window
};

// Logs a failure; `goto_file` says whether the goto file was left as it was.
int fail(const Options& o, int code, const char* reason, const char* goto_file = "unchanged") {
    char line[600];
    TextBuffer(line, sizeof line)
        .append("glidepath-onboard status=failed exit=%d reason=\"%s\" goto=%s", code, reason, goto_file);
    append_log_line(o.out, line);  // a reason too long for the line is cut short, never lost whole
    return code;
}

constexpr const char* kUsageText =
    "usage: glidepath-onboard --tile FILE --plan FILE --state FILE --out DIR [--goto NAME] [--yo NAME]\n"
    "                         [--decode window|whole]\n"
    "       glidepath-onboard --apply-update UPDATE --tile FILE\n";

// The command line into `o`; kOk, or the exit code (usage, help, bad folder).
int parse_options(int argc, char** argv, Options& o) {
    if (argc == 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        (void)std::fputs(kUsageText, stdout);
        return kHelp;
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--tile")) o.tile = argv[i + 1];
        else if (!std::strcmp(argv[i], "--plan")) o.plan = argv[i + 1];
        else if (!std::strcmp(argv[i], "--state")) o.state = argv[i + 1];
        else if (!std::strcmp(argv[i], "--out")) o.out = argv[i + 1];
        else if (!std::strcmp(argv[i], "--goto")) o.goto_name = argv[i + 1];
        else if (!std::strcmp(argv[i], "--yo")) o.yo_name = argv[i + 1];
        else if (!std::strcmp(argv[i], "--decode") && (!std::strcmp(argv[i + 1], "whole") || !std::strcmp(argv[i + 1], "window"))) {
            o.whole_tile = !std::strcmp(argv[i + 1], "whole");
        }
        else {
            (void)std::fprintf(stderr, "glidepath-onboard: unknown option %s\n", argv[i]);
            return kUsage;
        }
    }
    if (!o.tile || !o.plan || !o.state || !o.out || argc % 2 == 0) {
        (void)std::fputs(kUsageText, stderr);
        return kUsage;
    }
    struct stat out_info {};
    if (::stat(o.out, &out_info) != 0 || !S_ISDIR(out_info.st_mode) || ::access(o.out, W_OK) != 0) {
        (void)std::fprintf(stderr, "glidepath-onboard: output folder %s is missing or not writable\n", o.out);
        return kCannotWrite;
    }
    return kOk;
}

// The mission plan and the surfacing state into g_plan and g_state (its
// text kept in g_state_text, `state_size` bytes); kOk or the exit code.
int read_plan_and_state(const Options& o, long& state_size) {
    const long plan_size = read_whole_file(o.plan, g_plan_text, sizeof g_plan_text);
    if (plan_size < 0) return fail(o, kBadPlan, "cannot read the mission plan file");
    const ParseError plan_error =
        parse_mission_plan(g_plan_text, static_cast<std::size_t>(plan_size), g_plan, &g_coastline_lines, &g_area_lines);
    if (!plan_error.ok()) {
        char reason[200];
        TextBuffer(reason, sizeof reason).append("mission plan line %zu: %s", plan_error.line, plan_error.what);
        return fail(o, kBadPlan, reason);
    }
    state_size = read_whole_file(o.state, g_state_text, sizeof g_state_text);
    if (state_size < 0) return fail(o, kBadState, "cannot read the surfacing state file");
    const ParseError state_error = parse_surfacing_state(g_state_text, static_cast<std::size_t>(state_size), g_state);
    if (!state_error.ok()) {
        char reason[200];
        TextBuffer(reason, sizeof reason).append("state line %zu: %s", state_error.line, state_error.what);
        return fail(o, kBadState, reason);
    }
    double last_fix_utc_s = 0.0;
    if (read_last_fix(o.out, last_fix_utc_s) && g_state.time_utc_s < last_fix_utc_s) {
        char reason[200], last[32], now[32];
        format_utc_time(last_fix_utc_s, last, sizeof last);
        format_utc_time(g_state.time_utc_s, now, sizeof now);
        TextBuffer(reason, sizeof reason)
            .append("state time_utc_s %s is earlier than the last replan's fix %s: time going backwards", now, last);
        return fail(o, kBadState, reason);
    }
    return kOk;
}

// The tile file's size and header (section bounds are checked against the
// whole file when it is loaded); kOk or the exit code.
int read_tile_header(const Options& o, std::size_t& tile_bytes, tile::TileHeader& header) {
    struct stat tile_info {};
    if (::stat(o.tile, &tile_info) != 0 || tile_info.st_size < static_cast<off_t>(tile::kHeaderSizeBytes) ||
        tile_info.st_size > (static_cast<off_t>(1) << 30)) {
        return fail(o, kBadTile, "tile file missing, too small or too large");
    }
    tile_bytes = static_cast<std::size_t>(tile_info.st_size);
    std::uint8_t header_bytes[tile::kHeaderSizeBytes];
    const int fd = ::open(o.tile, O_RDONLY);
    const bool read_ok = fd >= 0 && ::read(fd, header_bytes, sizeof header_bytes) == static_cast<ssize_t>(sizeof header_bytes);
    if (fd >= 0) ::close(fd);
    if (!read_ok) return fail(o, kBadTile, "cannot read the tile header");
    const tile::TileError e = tile::parse_tile_header(header_bytes, sizeof header_bytes, header);
    if (!e.ok() && e.status != Status::tile_truncated) {
        char reason[160];
        TextBuffer(reason, sizeof reason).append("tile: %s in %s", status_name(e.status), tile_section_name(e.section));
        return fail(o, kBadTile, reason);
    }
    return kOk;
}

// The tile file, mapped read-only: only the pages a window's chunks (and
// the header, axes, levels, basis and directory) are read from count.
struct MappedFile {
    std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    ~MappedFile() {
        if (bytes != nullptr) (void)::munmap(bytes, size);
    }
};

int map_tile_file(const Options& o, MappedFile& file, std::size_t tile_bytes) {
    const int fd = ::open(o.tile, O_RDONLY);
    if (fd < 0) return fail(o, kBadTile, "cannot read the tile file");
    void* mapped = ::mmap(nullptr, tile_bytes, PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);
    if (mapped == MAP_FAILED) return fail(o, kBadTile, "cannot map the tile file");
    file.bytes = static_cast<std::uint8_t*>(mapped);
    file.size = tile_bytes;
    // Only the window's chunks are read: no read-ahead around them.
    (void)::madvise(mapped, tile_bytes, MADV_RANDOM);
    return kOk;
}

// Decodes `window` of the tile into a new `block` (the storage, then the
// replanner's memory) and sets up the replanner; kOk or the exit code.
int load_window_and_replanner(const Options& o, const MappedFile& file, std::size_t tile_bytes, const tile::TileHeader& header,
                              const tile::TileWindow& window, Arena& block, std::size_t& block_bytes, tile::Tile& tile) {
    std::free(block.bytes);
    block_bytes = window_storage_bytes(header, window) + Replanner::required_bytes(g_plan) + 64;
    block.bytes = static_cast<std::uint8_t*>(std::malloc(block_bytes));  // start-up memory: nothing after it
    if (block.bytes == nullptr) return fail(o, kBadRequest, "cannot reserve memory for the configured capacities");
    std::uint8_t* cursor = block.bytes;
    tile::TileStorage storage;
    if (!carve_window_storage(header, window, cursor, block.bytes + block_bytes, storage)) {
        return fail(o, kInternal, "internal: the start-up block is too small for the tile");
    }
    const tile::TileError tile_error = tile::load_tile_window(file.bytes, tile_bytes, window, storage, tile);
    if (!tile_error.ok()) {
        char reason[160];
        TextBuffer(reason, sizeof reason)
            .append("tile: %s in %s %u", status_name(tile_error.status), tile_section_name(tile_error.section),
                    tile_error.block_index);
        return fail(o, kBadTile, reason);
    }
    if (g_state.time_utc_s < static_cast<double>(tile.times_utc_s[0])) {
        char reason[200], start[32], now[32];
        format_utc_time(static_cast<double>(tile.times_utc_s[0]), start, sizeof start);
        format_utc_time(g_state.time_utc_s, now, sizeof now);
        TextBuffer(reason, sizeof reason)
            .append("state time_utc_s %s is before the forecast's first time %s", now, start);
        return fail(o, kBadState, reason);
    }
    const double forecast_end_utc_s = static_cast<double>(tile.header.forecast_end_utc_s);
    if (g_state.time_utc_s > forecast_end_utc_s + g_plan.forecast_hold_s) {
        char reason[200], end[32];
        format_utc_time(forecast_end_utc_s, end, sizeof end);
        TextBuffer(reason, sizeof reason)
            .append("stale tile: its forecast ended at %s, more than forecast_hold_s %.0f s before the fix", end,
                    g_plan.forecast_hold_s);
        return fail(o, kBadTile, reason);
    }
    if (g_replanner.setup(cursor, static_cast<std::size_t>(block.bytes + block_bytes - cursor), g_plan) != Status::ok) {
        return fail(o, kBadPlan, "the dive profile parameters give no valid profile, or too little memory");
    }
    // The decoded window is all the replan reads: the file's pages can go
    // (they are read again from the file if the window is widened).
    (void)::madvise(file.bytes, file.size, MADV_DONTNEED);
    return kOk;
}

// The window of the file the replan is expected to need (replan_window.hpp).
tile::TileWindow expected_window(const tile::TileHeader& header, const std::uint8_t* file, const CurrentGotoList* current) {
    const std::int64_t end_utc_s = le::load_i64(file + header.axes_offset + std::size_t{8} * (header.nt - 1u));
    const ReplanReach reach =
        replan_reach(tile_frame(header), g_plan, g_state, g_history, current, static_cast<double>(end_utc_s));
    return tile::tile_window_covering(header, file, reach.min.x_m, reach.min.y_m, reach.max.x_m, reach.max.y_m,
                                      reach.start_utc_s, reach.end_utc_s);
}

// Writes the fix record, the goto file and (if changed) the yo file, then
// the status line; kOk or the exit code.
int write_outputs(const Options& o, const ReplanResult& result, const tile::Tile& tile, long state_size,
                  double compute_s, std::size_t arena_bytes, const char* history_note, const char* window_note) {
    const bool kept = result.status == ReplanStatus::kept;
    const TransverseMercator frame = tile_frame(tile.header);
    GotoWaypoint waypoints[kMaxReplanWaypoints];
    char route_point[kMaxReplanWaypoints][96];  // a displaced line names the route point it stands for
    for (std::size_t k = 0; k < result.waypoint_count; ++k) {
        waypoints[k].position = frame.inverse(result.commanded[k]);
        if (distance(result.commanded[k], result.waypoints[k].position) > 0.0) {
            const GeoPoint planned = frame.inverse(result.waypoints[k].position);
            char lat[24], lon[24];
            format_gliderdos_coordinate(planned.lat_deg, lat, sizeof lat);
            format_gliderdos_coordinate(planned.lon_deg, lon, sizeof lon);
            TextBuffer(route_point[k], sizeof route_point[k]).append("commanded for route point %s %s", lon, lat);
            waypoints[k].comment = route_point[k];
        }
    }
    char eta[32], fix_time[32], comment[200];
    format_utc_time(result.eta_utc_s, eta, sizeof eta);
    format_utc_time(g_state.time_utc_s, fix_time, sizeof fix_time);
    TextBuffer(comment, sizeof comment)
        .append("glidepath-onboard replan at %s toward target %d, ETA %s", fix_time, result.target_index + 1, eta);
    const double radius_m = result.list_when_wpt_dist_m > 0.0 ? result.list_when_wpt_dist_m : g_plan.waypoint_radius_m;
    const std::size_t goto_size = format_goto_list(waypoints, result.waypoint_count, radius_m, comment,
                                                   g_goto_text, sizeof g_goto_text);
    char yo_comment[200];
    TextBuffer(yo_comment, sizeof yo_comment).append("glidepath dive profile for %s", o.goto_name);
    const std::size_t yo_size =
        format_yo(result.climb_to_m, result.dive_to_m, g_plan.altitude_margin_m, yo_comment, g_yo_text, sizeof g_yo_text);
    if (goto_size == 0 || yo_size == 0) return fail(o, kCannotWrite, "output text too long");
    const std::size_t history_size = format_dac_history(g_history, g_history_text, sizeof g_history_text);
    if (history_size == 0) return fail(o, kInternal, "internal: the DAC history does not fit its buffer");
    // The fix is recorded first: a replan whose goto file was written is
    // never left unrecorded (a retry of the same surfacing is still accepted).
    if (!write_file_in(o.out, kLastStateFileName, g_state_text, static_cast<std::size_t>(state_size))) {
        return fail(o, kCannotWrite, "cannot record the fix in replan.last_state");
    }
    if (!write_file_in(o.out, kHistoryFileName, g_history_text, history_size)) {
        return fail(o, kCannotWrite, "cannot write replan.dac_history");
    }
    if (!kept && !write_file_in(o.out, o.goto_name, g_goto_text, goto_size)) {
        return fail(o, kCannotWrite, "cannot write the goto file");
    }
    char yo_path[1024];
    const long existing = TextBuffer(yo_path, sizeof yo_path).append("%s/%s", o.out, o.yo_name)
                              ? read_whole_file(yo_path, g_existing_yo, sizeof g_existing_yo)
                              : -1;
    const bool yo_changed =
        !kept && (existing != static_cast<long>(yo_size) || std::memcmp(g_existing_yo, g_yo_text, yo_size) != 0);
    if (yo_changed && !write_file_in(o.out, o.yo_name, g_yo_text, yo_size)) {
        return fail(o, kCannotWrite, "cannot write the yo file", "written");
    }
    struct rusage usage {};
    (void)getrusage(RUSAGE_SELF, &usage);
    const ForecastErrorEstimate& e = result.estimate;
    char line[1200];
    TextBuffer text(line, sizeof line);
    text.append("glidepath-onboard status=%s fix=%s target=%d eta=%s eta_from=%s lateness_s=%.0f waypoints=%zu profile=%.0f-%.0fm "
                "goto=%s yo=%s dac_delta=%.3f,%.3f",
                replan_status_name(result.status), fix_time, result.target_index + 1, eta,
                result.eta_flown ? "flown" : flight_end_name(result.flight_end), result.lateness_s,
                result.waypoint_count, result.climb_to_m, result.dive_to_m, kept ? "kept" : "written",
                yo_changed ? "written" : "unchanged", result.dac_delta_u_m_s, result.dac_delta_v_m_s);
    // The forecast-error estimate and its standard deviations.
    // The tides: each fitted constituent's largest speed, "-" while the dives span too little of its period.
    char m2[16] = "-", k1[16] = "-";
    if (e.tides[0].fitted) (void)std::snprintf(m2, sizeof m2, "%.3f", e.tides[0].amplitude_bound_m_s());
    if (e.tides[1].fitted) (void)std::snprintf(k1, sizeof k1, "%.3f", e.tides[1].amplitude_bound_m_s());
    text.append(" estimate=bias:%.3f,%.3f+-%.3f,amplitude:%.2f+-%.2f,lag_h:%.2f,shift_km:%.1f,%.1f+-%.1f,residual:%.3f,%.3f,"
                "tide_m2:%s,tide_k1:%s dives=%zu rejected=%zu%s dive_track=%s dive_profile=%s",
                e.bias_x_m_s, e.bias_y_m_s, e.sigma[0], e.amplitude, e.sigma[2], e.lag_s / 3600.0, e.shift_x_m / 1000.0,
                e.shift_y_m / 1000.0, e.sigma[4] / 1000.0, e.residual_x_m_s, e.residual_y_m_s, m2, k1, e.dives_used,
                e.dives_rejected,
                e.newest_rejected ? " newest_dac=rejected" : "",
                e.newest_track_known ? "previous_fix" : "fix_only(state lacks prev_time_utc_s/prev_lat_deg/prev_lon_deg)",
                e.newest_profile_known ? "flown" : "mission_range(state lacks climb_to_m/dive_to_m)");
    if (history_note[0] != '\0') text.append(" dac_history=\"%s\"", history_note);
    text.append(" displaced=%zu", result.displaced_count);
    // The watch on progress: km nearer the target over the last day, of what its speed covers; and what a hold made it do.
    if (result.progress.known) text.append(" progress_km=%.1f/%.1f held=%s", result.progress.progress_m / 1000.0, result.progress.expected_m / 1000.0, result.progress.held ? held_action_name(result.held_action) : "no");
    if (g_coastline_lines.line_count > 0) {
        text.append(" coastline=%s:%zu_points,clear_m:%.0f", g_plan.coastline_source, g_coastline_lines.point_count,
                    g_plan.coastline_clearance_m);
    }
    if (result.list_when_wpt_dist_m > 0.0) text.append(" list_when_wpt_dist=%.0f", result.list_when_wpt_dist_m);
    if (result.region_margin_m > g_plan.region_margin_m) {
        // No route within the plan's margin: the area was grown.
        text.append(" region_grown_km=%.0f", result.region_margin_m / 1000.0);
    }
    if (result.work_cut) text.append(" work_cut=yes");  // max_replan_expansions ran out
    if (result.eta_flown) {
        // The same list flown with the glider's own estimate errors both ways.
        char latest_eta[32];
        format_utc_time(result.eta_latest_utc_s, latest_eta, sizeof latest_eta);
        text.append(" error_flights_arrived=%zu/2 eta_latest=%s", result.error_flights_arrived, latest_eta);
    }
    if (result.kept_eta_utc_s > 0) {
        char kept_eta[32];
        format_utc_time(result.kept_eta_utc_s, kept_eta, sizeof kept_eta);
        text.append(" kept_list_eta=%s", kept_eta);
    }
    text.append(" tile=%s tile_id=%08x window=\"%s\"", tile.header.source_label, g_tile_crc, window_note);
    if (g_state.time_utc_s > static_cast<double>(tile.header.forecast_end_utc_s)) {
        // Past the forecast: its last currents were held (persistence).
        text.append(" forecast_held_h=%.1f", (g_state.time_utc_s - static_cast<double>(tile.header.forecast_end_utc_s)) / 3600.0);
    }
    text.append(" expansions=%llu compute_s=%.3f arena_bytes=%zu peak_rss_kib=%ld",
                static_cast<unsigned long long>(result.expansions), compute_s, arena_bytes, static_cast<long>(usage.ru_maxrss));
    append_log_line(o.out, line);
    return kOk;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 5 && !std::strcmp(argv[1], "--apply-update") && !std::strcmp(argv[3], "--tile")) return apply_update_to_tile_file(argv[2], argv[4]);
    if (argc == 5 && !std::strcmp(argv[1], "--tile") && !std::strcmp(argv[3], "--apply-update")) return apply_update_to_tile_file(argv[4], argv[2]);
    Options o;
    int code = parse_options(argc, argv, o);
    if (code == kHelp) return kOk;
    if (code != kOk) return code;
    // Start-up: inputs, then one memory block for the tile and the planner.
    long state_size = 0;
    if ((code = read_plan_and_state(o, state_size)) != kOk) return code;
    std::size_t tile_bytes = 0;
    tile::TileHeader header;
    if ((code = read_tile_header(o, tile_bytes, header)) != kOk) return code;
    MappedFile file;
    if ((code = map_tile_file(o, file, tile_bytes)) != kOk) return code;
    g_tile_crc = le::load_u32(file.bytes + tile::offset::header_crc);
    {
        const tile::TileError e = tile::parse_tile_header(file.bytes, tile_bytes, header);
        if (!e.ok()) {
            char reason[160];
            TextBuffer(reason, sizeof reason).append("tile: %s in %s", status_name(e.status), tile_section_name(e.section));
            return fail(o, kBadTile, reason);
        }
    }

    char history_note[160];
    read_history_file(o.out, g_history, g_history_text, sizeof g_history_text, history_note, sizeof history_note);
    const TransverseMercator frame = tile_frame(header);
    const std::size_t current_count = read_flown_goto_list(o.out, o.goto_name, g_existing_goto, sizeof g_existing_goto,
                                                           g_current_geo, kMaxReplanWaypoints, g_current_radius_m);
    for (std::size_t k = 0; k < current_count; ++k) g_current_plane[k] = frame.forward(g_current_geo[k]);
    // The mission's coastline into the tile's plane: every replan keeps its clearance.
    if (g_coastline_lines.line_count > 0) {
        for (std::size_t k = 0; k < g_coastline_lines.point_count; ++k) g_coastline_plane[k] = frame.forward(g_coastline_geo[k]);
        g_coastline = Coastline{g_coastline_plane, g_coastline_starts, g_coastline_lines.line_count,
                                g_plan.coastline_clearance_m + g_plan.coastline_tolerance_m};
        g_replanner.set_coastline(&g_coastline);
    }
    // And its restricted areas: no replan routes through one.
    for (std::size_t k = 0; k < g_area_lines.point_count; ++k) g_area_plane[k] = frame.forward(g_area_geo[k]);
    for (std::size_t a = 0; a < g_area_lines.line_count; ++a) {
        g_areas[a] = RestrictedArea{g_area_plane + g_area_starts[a], g_area_starts[a + 1] - g_area_starts[a]};
    }
    g_replanner.set_restricted_areas(g_areas, g_area_lines.line_count);
    // The yo being flown: the state's climb-to/dive-to, else the mission's range.
    const CurrentGotoList current{g_current_plane, current_count, g_state.has_profile ? g_state.climb_to_m : g_plan.dive.min_depth_m,
                                  g_state.has_profile ? g_state.dive_to_m : g_plan.dive.max_depth_m, g_current_radius_m};
    const CurrentGotoList* flying = current_count > 0 ? &current : nullptr;

    // Start-up memory: the decoded window (or the whole tile) and the planner.
    tile::TileWindow window = o.whole_tile ? tile::whole_tile_window(header) : expected_window(header, file.bytes, flying);
    Arena block;
    std::size_t arena_bytes = 0;
    tile::Tile tile;
    if ((code = load_window_and_replanner(o, file, tile_bytes, header, window, block, arena_bytes, tile)) != kOk) return code;

    // Planning: no allocation from here on, unless the replan needed more
    // of the tile than the window held: then once more on the whole tile.
    const DacHistory history_before = g_history;
    struct timespec started {}, ended {};
    (void)clock_gettime(CLOCK_MONOTONIC, &started);
    ReplanResult result = g_replanner.replan(tile, g_plan, g_state, g_history, flying);
    bool widened = false;
    if (result.sampled_beyond_window) {
        window = tile::whole_tile_window(header);
        g_history = history_before;
        if ((code = load_window_and_replanner(o, file, tile_bytes, header, window, block, arena_bytes, tile)) != kOk) return code;
        result = g_replanner.replan(tile, g_plan, g_state, g_history, flying);
        widened = true;
    }
    (void)clock_gettime(CLOCK_MONOTONIC, &ended);
    const double compute_s = static_cast<double>(ended.tv_sec - started.tv_sec) + 1e-9 * (ended.tv_nsec - started.tv_nsec);
    if (result.status == ReplanStatus::no_target_left) return fail(o, kNoTarget, "no reachable subordinate target left");
    if (result.status == ReplanStatus::bad_request) return fail(o, kBadRequest, "the fix is outside the tile, on land, in too shallow water or within the coastline clearance");
    if (result.status == ReplanStatus::capacity_exceeded) return fail(o, kBadRequest, "the replanning area exceeds the configured capacity");
    if (result.status == ReplanStatus::internal_error) return fail(o, kInternal, "internal error: a broken invariant (see stderr)");
    char window_note[160];
    TextBuffer(window_note, sizeof window_note)
        .append("%ux%u cells x %u steps of %ux%ux%u%s", window.nx, window.ny, window.nt, header.nx, header.ny, header.nt,
                widened ? " (widened: the replan reached beyond the expected window)" : "");
    return write_outputs(o, result, tile, state_size, compute_s, arena_bytes, history_note, window_note);
}
