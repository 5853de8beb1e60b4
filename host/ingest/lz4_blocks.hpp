// The block-compressed form of Slocum G3 files (.dcd, .ecd, .scd, .tcd,
// .mcd, .ncd and the .ccc sensor-list caches): a sequence of blocks, each a
// 2-byte big-endian length then that many bytes of one raw LZ4 block, which
// decompresses to at most 64 KiB of the plain file. Decompressed by
// Debian's liblz4.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glidepath::slocum {

inline constexpr std::size_t kMaxLz4BlockBytes = 64 * 1024;  // one block's decompressed size at most

// The plain bytes of `compressed` (the whole file `name`); with
// `block_starts`, where each block begins in them. Throws InputError naming
// the file, the block and its offset when a block is cut short or does not
// decompress.
std::vector<std::uint8_t> decompress_lz4_blocks(const std::vector<std::uint8_t>& compressed, const std::string& name,
                                                std::vector<std::size_t>* block_starts = nullptr);

}  // namespace glidepath::slocum
