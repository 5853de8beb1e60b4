#include "ingest/lz4_blocks.hpp"

#include <lz4.h>

#include <algorithm>

#include "common/input_error.hpp"

namespace glidepath::slocum {

namespace {

// Each block of `compressed` in turn, checked: calls block(at, length) with
// the offset and length of its LZ4 data, which decompresses it and returns
// how many bytes it gave (negative: damaged).
template <typename Block>
void for_each_block(const std::vector<std::uint8_t>& compressed, const std::string& name, Block block) {
    std::size_t at = 0, index = 0;
    while (at < compressed.size()) {
        if (compressed.size() - at < 2) {
            throw InputError(name + ": compressed block " + std::to_string(index) + " at byte " + std::to_string(at) +
                             " is cut short (no room for its 2-byte length)");
        }
        const std::size_t length = (std::size_t{compressed[at]} << 8) | compressed[at + 1];
        if (length == 0 || compressed.size() - at - 2 < length) {
            throw InputError(name + ": compressed block " + std::to_string(index) + " at byte " + std::to_string(at) +
                             (length == 0 ? " has length 0" : " is cut short: it says " + std::to_string(length) +
                                                                 " bytes, the file has " +
                                                                 std::to_string(compressed.size() - at - 2)));
        }
        if (block(at + 2, length) < 0) {
            throw InputError(name + ": compressed block " + std::to_string(index) + " at byte " + std::to_string(at) +
                             " is damaged (LZ4 cannot decompress its " + std::to_string(length) + " bytes)");
        }
        at += 2 + length;
        ++index;
    }
}

}  // namespace

std::vector<std::uint8_t> decompress_lz4_blocks(const std::vector<std::uint8_t>& compressed, const std::string& name,
                                                std::vector<std::size_t>* block_starts) {
    // Twice: once into a block's scratch for the plain size, then into
    // exactly that much (no room held beyond the plain bytes themselves).
    std::vector<std::uint8_t> scratch(kMaxLz4BlockBytes);
    std::size_t total = 0;
    for_each_block(compressed, name, [&](std::size_t at, std::size_t length) {
        const int produced = LZ4_decompress_safe(reinterpret_cast<const char*>(compressed.data() + at),
                                                 reinterpret_cast<char*>(scratch.data()), static_cast<int>(length),
                                                 static_cast<int>(kMaxLz4BlockBytes));
        if (produced > 0) total += static_cast<std::size_t>(produced);
        return produced;
    });
    std::vector<std::uint8_t>().swap(scratch);
    std::vector<std::uint8_t> plain(total);
    std::size_t filled = 0;
    for_each_block(compressed, name, [&](std::size_t at, std::size_t length) {
        if (block_starts != nullptr) block_starts->push_back(filled);
        const std::size_t room = std::min(kMaxLz4BlockBytes, total - filled);
        const int produced = LZ4_decompress_safe(reinterpret_cast<const char*>(compressed.data() + at),
                                                 reinterpret_cast<char*>(plain.data() + filled), static_cast<int>(length),
                                                 static_cast<int>(room));
        if (produced > 0) filled += static_cast<std::size_t>(produced);
        return produced;
    });
    return plain;
}

}  // namespace glidepath::slocum
