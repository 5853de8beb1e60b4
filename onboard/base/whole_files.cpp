#include "base/whole_files.hpp"

#include <fcntl.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>

#include "base/file_replacement.hpp"
#include "base/text_buffer.hpp"

namespace glidepath {

long read_whole_file(const char* path, char* buf, std::size_t capacity) {
    const int fd = ::open(path, O_RDONLY);
    if (fd < 0) return -1;
    std::size_t used = 0;
    for (;;) {
        if (used == capacity) {
            char probe = 0;
            const ssize_t more = ::read(fd, &probe, 1);
            ::close(fd);
            return more == 0 ? static_cast<long>(used) : -1;  // exactly full, or larger than we accept
        }
        const ssize_t n = ::read(fd, buf + used, capacity - used);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            ::close(fd);
            return -1;
        }
        if (n == 0) break;
        used += static_cast<std::size_t>(n);
    }
    ::close(fd);
    return static_cast<long>(used);
}

bool write_file_in(const char* dir, const char* name, const char* data, std::size_t size) {
    char path[1024];
    if (!TextBuffer(path, sizeof path).append("%s/%s", dir, name)) return false;
    return replace_file_atomically(path, reinterpret_cast<const std::uint8_t*>(data), size).ok();
}

void format_utc_time(double utc_s, char* out, std::size_t capacity) {
    const time_t t = static_cast<time_t>(utc_s);
    struct tm parts {};
    if (capacity > 0) out[0] = '\0';
    if (gmtime_r(&t, &parts) != nullptr && strftime(out, capacity, "%Y-%m-%dT%H:%M:%SZ", &parts) == 0 && capacity > 0) {
        out[0] = '\0';
    }
}

}  // namespace glidepath
