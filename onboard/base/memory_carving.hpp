// Carving typed arrays out of one caller-provided byte block, aligned, so
// that onboard code allocates nothing after set-up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

namespace glidepath {

// Returns `count` objects of T from [cursor, end), aligned for T, and moves
// cursor past them; nullptr (cursor unchanged) if they do not fit.
template <class T>
T* carve(std::uint8_t*& cursor, const std::uint8_t* end, std::size_t count) {
    if (cursor == nullptr || end < cursor) return nullptr;
    void* start = cursor;
    std::size_t space = static_cast<std::size_t>(end - cursor);
    if (count > space / sizeof(T)) return nullptr;
    if (std::align(alignof(T), sizeof(T) * count, start, space) == nullptr) return nullptr;
    cursor = static_cast<std::uint8_t*>(start) + sizeof(T) * count;
    return static_cast<T*>(start);
}

}  // namespace glidepath
