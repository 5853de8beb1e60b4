// Small index helpers shared by every grid interpolation.
#pragma once

#include <cstddef>

namespace glidepath {

// `value` clamped to a valid index of an axis of `count` (>= 1) entries.
inline std::size_t clamp_index(long value, std::size_t count) {
    if (value < 0) return 0;
    if (static_cast<std::size_t>(value) >= count) return count - 1;
    return static_cast<std::size_t>(value);
}

}  // namespace glidepath
