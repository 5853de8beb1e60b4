// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), the same checksum as
// zlib's crc32(), so host tools can cross-check tile files with zlib.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidepath {

namespace crc32_detail {
struct Table {
    std::uint32_t entry[256];
};

constexpr Table make_table() {
    Table table{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t value = i;
        for (int bit = 0; bit < 8; ++bit) {
            value = (value & 1u) ? (0xEDB88320u ^ (value >> 1)) : (value >> 1);
        }
        table.entry[i] = value;
    }
    return table;
}

inline constexpr Table kTable = make_table();
}  // namespace crc32_detail

// Continues a CRC-32 over `size_bytes` more bytes; start with crc = 0.
inline std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* bytes, std::size_t size_bytes) {
    crc = ~crc;
    for (std::size_t i = 0; i < size_bytes; ++i) {
        crc = crc32_detail::kTable.entry[(crc ^ bytes[i]) & 0xFFu] ^ (crc >> 8);
    }
    return ~crc;
}

// Returns the CRC-32 of `size_bytes` bytes.
inline std::uint32_t crc32(const std::uint8_t* bytes, std::size_t size_bytes) {
    return crc32_update(0u, bytes, size_bytes);
}

}  // namespace glidepath
