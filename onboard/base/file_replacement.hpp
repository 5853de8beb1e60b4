// Replacing a file whole or not at all, host and glider alike: the data go
// to a temporary file beside the destination (PATH.tmp-XXXXXX), are flushed
// to disk, then renamed over it. An earlier file of that name survives any
// failure, and the temporary file is removed. No heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidepath {

// Which step failed, if any.
enum class AtomicWriteStep : std::uint8_t { none = 0, path_too_long, create, write, flush, rename };
const char* atomic_write_step_name(AtomicWriteStep step);

struct AtomicWriteResult {
    AtomicWriteStep failed = AtomicWriteStep::none;
    int error_number = 0;  // errno of the failed call
    bool ok() const { return failed == AtomicWriteStep::none; }
};

// Replaces `path` by `size_bytes` of `data` (mode 0644).
[[nodiscard]] AtomicWriteResult replace_file_atomically(const char* path, const std::uint8_t* data,
                                                        std::size_t size_bytes);

}  // namespace glidepath
