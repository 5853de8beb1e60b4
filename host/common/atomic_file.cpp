#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "common/input_error.hpp"

namespace glidepath {

void write_file_atomically(const std::string& path, const std::uint8_t* bytes, std::size_t size_bytes) {
    std::string temporary = path + ".tmp-XXXXXX";
    const int fd = mkstemp(temporary.data());
    if (fd < 0) throw InputError(path + ": cannot create a file there: " + std::strerror(errno));
    std::size_t written = 0;
    while (written < size_bytes) {
        const ssize_t n = ::write(fd, bytes + written, size_bytes - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string reason = std::strerror(errno);
            ::close(fd);
            ::unlink(temporary.c_str());
            throw InputError(path + ": write failed (" + reason + "); the earlier file, if any, is untouched");
        }
        written += static_cast<std::size_t>(n);
    }
    const bool synced = ::fsync(fd) == 0;
    const std::string sync_reason = synced ? "" : std::strerror(errno);
    ::fchmod(fd, 0644);
    if (::close(fd) != 0 || !synced) {
        ::unlink(temporary.c_str());
        throw InputError(path + ": flushing to disk failed (" + sync_reason + "); the earlier file, if any, is untouched");
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(temporary.c_str());
        throw InputError(path + ": cannot replace the file (" + reason + ")");
    }
}

void write_file_atomically(const std::string& path, const std::string& text) {
    write_file_atomically(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
    std::ifstream stream(path, std::ios::binary);
    if (!stream) throw InputError(path + ": cannot open for reading: " + std::strerror(errno));
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    if (stream.bad()) throw InputError(path + ": read failed");
    return bytes;
}

}  // namespace glidepath
