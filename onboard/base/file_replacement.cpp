#include "base/file_replacement.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "base/text_buffer.hpp"

namespace glidepath {

const char* atomic_write_step_name(AtomicWriteStep step) {
    switch (step) {
        case AtomicWriteStep::none: return "none";
        case AtomicWriteStep::path_too_long: return "path_too_long";
        case AtomicWriteStep::create: return "create";
        case AtomicWriteStep::write: return "write";
        case AtomicWriteStep::flush: return "flush";
        case AtomicWriteStep::rename: return "rename";
    }
    return "unknown";
}

AtomicWriteResult replace_file_atomically(const char* path, const std::uint8_t* data, std::size_t size_bytes) {
    AtomicWriteResult result;
    const auto fail = [&result](AtomicWriteStep step, int error_number) {
        result.failed = step;
        result.error_number = error_number;
        return result;
    };
    char temporary[4096];
    if (!TextBuffer(temporary, sizeof temporary).append("%s.tmp-XXXXXX", path)) {
        return fail(AtomicWriteStep::path_too_long, ENAMETOOLONG);
    }
    const int fd = mkstemp(temporary);  // POSIX, from <cstdlib> (stdlib.h)
    if (fd < 0) return fail(AtomicWriteStep::create, errno);
    std::size_t written = 0;
    while (written < size_bytes) {
        const ssize_t n = ::write(fd, data + written, size_bytes - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int error_number = n < 0 ? errno : ENOSPC;
            ::close(fd);
            ::unlink(temporary);
            return fail(AtomicWriteStep::write, error_number);
        }
        written += static_cast<std::size_t>(n);
    }
    const bool synced = ::fsync(fd) == 0;
    const int sync_error = synced ? 0 : errno;
    (void)::fchmod(fd, 0644);
    if (::close(fd) != 0 || !synced) {
        const int error_number = synced ? errno : sync_error;
        ::unlink(temporary);
        return fail(AtomicWriteStep::flush, error_number);
    }
    if (std::rename(temporary, path) != 0) {
        const int error_number = errno;
        ::unlink(temporary);
        return fail(AtomicWriteStep::rename, error_number);
    }
    return result;
}

}  // namespace glidepath
