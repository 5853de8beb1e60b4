// The files glidepath-onboard keeps in its output folder DIR besides the
// goto and yo files: DIR/replan.last_state (the fix of the last successful
// replan: a state older than it is refused), DIR/replan.dac_history (the
// mission's recent dives, dac_history.hpp), DIR/replan.log (one status line
// per run), and the goto list the glider is flying. POSIX, no heap.
#pragma once

#include <cstddef>

#include "base/transverse_mercator.hpp"
#include "ocean/dive_history.hpp"

namespace glidepath {

inline constexpr const char* kHistoryFileName = "replan.dac_history";
inline constexpr const char* kLastStateFileName = "replan.last_state";

// True and its fix time when DIR/replan.last_state exists and parses.
bool read_last_fix(const char* dir, double& utc_s);

// DIR/replan.dac_history into `history` (read through `text`, `capacity`
// bytes); `note` says what was wrong with it (empty when it was read or did
// not exist yet). A history that cannot be read is started afresh.
void read_history_file(const char* dir, DacHistory& history, char* text, std::size_t text_capacity, char* note,
                       std::size_t note_capacity);

// The list the glider is flying, DIR/NAME, into `waypoints` (at most
// `capacity`, read through `text`); its count, or 0 when there is none or it
// cannot be read. `radius_m` gets its list_when_wpt_dist (0: none read).
std::size_t read_flown_goto_list(const char* dir, const char* name, char* text, std::size_t text_capacity,
                                 GeoPoint* waypoints, std::size_t capacity, double& radius_m);

// Appends one line to DIR/replan.log (and echoes it on stderr); DIR null:
// stderr only.
void append_log_line(const char* dir, const char* line);

}  // namespace glidepath
