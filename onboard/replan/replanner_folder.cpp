#include "replan/replanner_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "base/gliderdos_files.hpp"
#include "base/text_buffer.hpp"
#include "base/whole_files.hpp"
#include "replan/dac_history.hpp"
#include "replan/replan_inputs.hpp"

namespace glidepath {

namespace {

char g_last_state_text[4 * 1024];

}  // namespace

bool read_last_fix(const char* dir, double& utc_s) {
    char path[1024];
    if (!TextBuffer(path, sizeof path).append("%s/%s", dir, kLastStateFileName)) return false;
    const long size = read_whole_file(path, g_last_state_text, sizeof g_last_state_text);
    SurfacingState last;
    if (size <= 0 || !parse_surfacing_state(g_last_state_text, static_cast<std::size_t>(size), last).ok()) return false;
    utc_s = last.time_utc_s;
    return true;
}

void read_history_file(const char* dir, DacHistory& history, char* text, std::size_t text_capacity, char* note,
                       std::size_t note_capacity) {
    note[0] = '\0';
    history.count = 0;
    char path[1024];
    if (!TextBuffer(path, sizeof path).append("%s/%s", dir, kHistoryFileName)) return;
    if (::access(path, F_OK) != 0) return;
    const long size = read_whole_file(path, text, text_capacity);
    if (size < 0) {
        TextBuffer(note, note_capacity).append("unreadable or too large, started afresh");
        return;
    }
    const ParseError e = parse_dac_history(text, static_cast<std::size_t>(size), history);
    if (!e.ok()) {
        history.count = 0;
        TextBuffer(note, note_capacity).append("corrupt (line %zu: %s), started afresh", e.line, e.what);
    }
}

std::size_t read_flown_goto_list(const char* dir, const char* name, char* text, std::size_t text_capacity,
                                 GeoPoint* waypoints, std::size_t capacity, double& radius_m) {
    char path[1024];
    if (!TextBuffer(path, sizeof path).append("%s/%s", dir, name)) return 0;
    const long size = read_whole_file(path, text, text_capacity);
    if (size <= 0) return 0;
    const long count = parse_goto_waypoints(text, static_cast<std::size_t>(size), waypoints, capacity);
    radius_m = parse_goto_list_when_wpt_dist(text, static_cast<std::size_t>(size));
    return count > 0 ? static_cast<std::size_t>(count) : 0;
}

void append_log_line(const char* dir, const char* line) {
    (void)std::fprintf(stderr, "%s\n", line);
    if (dir == nullptr) return;
    char path[1024];
    if (!TextBuffer(path, sizeof path).append("%s/replan.log", dir)) return;
    const int fd = ::open(path, O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) return;
    const std::size_t length = std::strlen(line);
    if (::write(fd, line, length) == static_cast<ssize_t>(length)) (void)::write(fd, "\n", 1);
    ::close(fd);
}

}  // namespace glidepath
