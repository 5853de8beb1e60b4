// Whole small files on the glider's file system: read into a caller's
// buffer, written into a folder atomically (file_replacement.hpp), and UTC
// times as ISO 8601 text for the replanner's log. POSIX, no heap.
#pragma once

#include <cstddef>

namespace glidepath {

// Reads the file at `path` into buf (capacity bytes); returns its size, or
// -1 when it cannot be read or is larger than capacity.
long read_whole_file(const char* path, char* buf, std::size_t capacity);

// Writes dir/name whole or not at all; false on any failure (the earlier
// file, if any, is left as it was).
bool write_file_in(const char* dir, const char* name, const char* data, std::size_t size);

// UTC seconds as "YYYY-MM-DDTHH:MM:SSZ" into out (empty when it does not fit).
void format_utc_time(double utc_s, char* out, std::size_t capacity);

}  // namespace glidepath
