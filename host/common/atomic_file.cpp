#include "common/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "base/file_replacement.hpp"
#include "common/input_error.hpp"

namespace glidepath {

void write_file_atomically(const std::string& path, const std::uint8_t* bytes, std::size_t size_bytes) {
    const AtomicWriteResult result = replace_file_atomically(path.c_str(), bytes, size_bytes);
    const std::string reason = std::strerror(result.error_number);
    switch (result.failed) {
        case AtomicWriteStep::none: return;
        case AtomicWriteStep::path_too_long:
        case AtomicWriteStep::create: throw InputError(path + ": cannot create a file there: " + reason);
        case AtomicWriteStep::write:
            throw InputError(path + ": write failed (" + reason + "); the earlier file, if any, is untouched");
        case AtomicWriteStep::flush:
            throw InputError(path + ": flushing to disk failed (" + reason + "); the earlier file, if any, is untouched");
        case AtomicWriteStep::rename: throw InputError(path + ": cannot replace the file (" + reason + ")");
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
