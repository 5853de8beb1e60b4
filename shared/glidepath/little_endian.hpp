// Byte-exact little-endian loads and stores, independent of host byte order
// and alignment. The tile format is defined in these terms.
#pragma once

#include <cstdint>
#include <cstring>

namespace glidepath::le {

inline std::uint16_t load_u16(const std::uint8_t* p) {
    return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

inline std::uint32_t load_u32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
           (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

inline std::uint64_t load_u64(const std::uint8_t* p) {
    return static_cast<std::uint64_t>(load_u32(p)) | (static_cast<std::uint64_t>(load_u32(p + 4)) << 32);
}

inline std::int64_t load_i64(const std::uint8_t* p) { return static_cast<std::int64_t>(load_u64(p)); }

inline double load_f64(const std::uint8_t* p) {
    const std::uint64_t bits = load_u64(p);
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

inline float load_f32(const std::uint8_t* p) {
    const std::uint32_t bits = load_u32(p);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

inline void store_u16(std::uint8_t* p, std::uint16_t v) {
    p[0] = static_cast<std::uint8_t>(v);
    p[1] = static_cast<std::uint8_t>(v >> 8);
}

inline void store_u32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline void store_u64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline void store_i64(std::uint8_t* p, std::int64_t v) { store_u64(p, static_cast<std::uint64_t>(v)); }

inline void store_f64(std::uint8_t* p, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    store_u64(p, bits);
}

inline void store_f32(std::uint8_t* p, float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    store_u32(p, bits);
}

}  // namespace glidepath::le
