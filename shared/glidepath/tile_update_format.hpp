// The glidepath tile update format, version 1: what the host sends over
// Iridium to turn the tile a glider has (the base, named by its size and
// CRC-32) into a newer one (the result, named the same way) without sending
// the chunks that did not change. docs/tile-format.md explains it; this
// header is normative. Little-endian. An update is, in order:
//
//   header   kUpdateHeaderBytes, fixed layout below, CRC-32 of its first
//            kUpdateHeaderCrcOffset bytes in its last 4
//   prefix   the result file's first prefix_size bytes: its header, axes,
//            levels, basis and directory, exactly
//   sources  chunk_count x uint32: for each entry of the result's
//            directory, the base directory index whose chunk bytes it
//            reuses, or kChunkInUpdate
//   payload  the kChunkInUpdate chunks' bytes, in directory order
//   crc      uint32 CRC-32 of prefix, sources and payload
//
// Applying it: copy the prefix, place each chunk (from the base or the
// payload) at the offset the result's directory gives, and check that the
// result's size and CRC-32 are the ones named here and that it reads as a
// tile, before it replaces the base.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidepath::tile_update {

inline constexpr std::uint8_t kMagic[8] = {'G', 'L', 'I', 'D', 'U', 'P', 'D', 'T'};
inline constexpr std::uint16_t kFormatVersion = 1;
inline constexpr std::size_t kUpdateHeaderBytes = 48;
inline constexpr std::uint32_t kChunkInUpdate = 0xFFFFFFFFu;

namespace offset {
inline constexpr std::size_t magic = 0;           // 8 bytes
inline constexpr std::size_t format_version = 8;  // uint16
inline constexpr std::size_t reserved_10 = 10;    // uint16, 0
inline constexpr std::size_t base_size = 12;      // uint32 bytes of the base tile
inline constexpr std::size_t base_crc = 16;       // uint32 CRC-32 of the whole base tile
inline constexpr std::size_t result_size = 20;    // uint32
inline constexpr std::size_t result_crc = 24;     // uint32 CRC-32 of the whole result tile
inline constexpr std::size_t prefix_size = 28;    // uint32
inline constexpr std::size_t chunk_count = 32;    // uint32 entries of the result's directory
inline constexpr std::size_t payload_size = 36;   // uint32
inline constexpr std::size_t reserved_40 = 40;    // uint32, 0
inline constexpr std::size_t header_crc = 44;     // uint32 CRC-32 of bytes [0, 44)
}  // namespace offset

inline constexpr std::size_t kUpdateHeaderCrcOffset = offset::header_crc;

}  // namespace glidepath::tile_update
